//! `aec grid` on the local backend, as a user runs it: a grid stopped by a
//! signal and started again ends with the metrics of a grid never stopped;
//! a failing run is reported with its log and counted in the exit status
//! while the others finish; oversubscribed threads and changed configs are
//! refused before anything runs.

use crate::common::{aec, grid_status, metrics_without_timing, text};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn configs() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/configs")
}

/// Two small SAC runs on point_run (two seeds) of `steps` steps.
fn small_grid(dir: &Path, steps: usize, extra: &str) -> PathBuf {
    let path = dir.join("small.yaml");
    std::fs::write(
        &path,
        format!(
            "configs: {}\ntasks: [point_run]\nalgorithms: [sac]\nseeds: [0, 1]\nset:\n  train.steps: {steps}\n  \
             train.warmup_steps: 200\n  train.eval_every: 500\n  train.eval_episodes: 2\n  train.log_every: 100\n  \
             train.checkpoint_every: 500\n  train.threads: 1\n  env.max_episode_steps: 200\n  agent.batch_size: 32\n  \
             agent.actor.hidden: [32, 32]\n  agent.reward_critic.ensemble.hidden: [32, 32]\n{extra}",
            configs().display()
        ),
    )
    .unwrap();
    path
}

fn grid(file: &Path, out: &Path, extra: &[&str]) -> Output {
    aec()
        .arg("grid")
        .arg(file)
        .arg("--out")
        .arg(out)
        .args(extra)
        .output()
        .unwrap()
}

#[test]
fn a_grid_stopped_by_a_signal_and_run_again_ends_as_one_never_stopped() {
    let tmp = tempfile::tempdir().unwrap();
    let file = small_grid(tmp.path(), 3000, "");
    let whole = tmp.path().join("whole");
    let out = grid(&file, &whole, &["--workers", "1"]);
    assert!(out.status.success(), "{}", text(&out));

    let stopped = tmp.path().join("stopped");
    // Stop it once the first run is past its first checkpoint.
    let (mut child, first) = pool_past_step(&file, &stopped, 1200, Stdio::piped);
    // A second pool on the same folder would run the same runs into it.
    let second = grid(&file, &stopped, &[]);
    assert_eq!(second.status.code(), Some(1), "{}", text(&second));
    assert!(
        text(&second).contains("another `aec grid`"),
        "{}",
        text(&second)
    );
    let kill = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let deadline = Instant::now() + Duration::from_secs(120);
    while child.try_wait().unwrap().is_none() {
        assert!(Instant::now() < deadline, "the grid did not stop");
        std::thread::sleep(Duration::from_millis(50));
    }
    let output = child.wait_with_output().unwrap();
    let said = text(&output);
    assert!(output.status.success(), "{said}");
    assert!(said.contains("Continue with the same command"), "{said}");
    // The step reported is the checkpoint's, where the run continues, not
    // its last logged row's.
    let checkpoint = *aec_train::checkpoint::steps(&first)
        .unwrap()
        .iter()
        .max()
        .unwrap();
    assert!(
        said.contains(&format!("stopped point_run/sac/seed0 at step {checkpoint}")),
        "{said}"
    );
    let status = grid_status(&stopped);
    assert_eq!(status["runs"][0]["step"], checkpoint, "{status}");
    assert_eq!(status["runs"][0]["state"], "interrupted", "{status}");
    assert_eq!(status["runs"][1]["state"], "pending", "{status}");
    assert!(!first.join("summary.json").exists());

    let again = grid(&file, &stopped, &["--workers", "1"]);
    let said = text(&again);
    assert!(again.status.success(), "{said}");
    assert!(said.contains("resume point_run/sac/seed0"), "{said}");
    for run in ["point_run/sac/seed0", "point_run/sac/seed1"] {
        assert_eq!(
            metrics_without_timing(&whole.join(run)),
            metrics_without_timing(&stopped.join(run)),
            "{run}"
        );
    }
    let log = std::fs::read_to_string(first.join("train.log")).unwrap();
    assert!(
        log.contains("resuming") && log.contains("interrupted"),
        "{log}"
    );
    assert_eq!(grid_status(&stopped)["counts"]["done"], 2);

    // A third time there is nothing to do.
    let third = grid(&file, &stopped, &[]);
    assert!(
        text(&third).contains("all runs of the grid are done: 2 runs"),
        "{}",
        text(&third)
    );
}

/// A one-worker pool of `file` into `out`, returned once its first run has
/// logged `step`, with that run's folder; `output` makes its stdout and
/// stderr.
fn pool_past_step(
    file: &Path,
    out: &Path,
    step: u64,
    output: fn() -> Stdio,
) -> (std::process::Child, PathBuf) {
    let pool = aec()
        .arg("grid")
        .arg(file)
        .arg("--out")
        .arg(out)
        .args(["--workers", "1"])
        .stdout(output())
        .stderr(output())
        .spawn()
        .unwrap();
    let first = out.join("point_run/sac/seed0");
    let deadline = Instant::now() + Duration::from_secs(300);
    while aec_cli_last_step(&first) < step {
        assert!(Instant::now() < deadline, "the first run never got going");
        std::thread::sleep(Duration::from_millis(20));
    }
    (pool, first)
}

/// The last step in a run's metrics.csv (0 before any).
fn aec_cli_last_step(run: &Path) -> u64 {
    std::fs::read_to_string(run.join("metrics.csv"))
        .ok()
        .and_then(|t| {
            let complete = t.rsplit_once('\n')?.0.to_string();
            complete.lines().last()?.split(',').next()?.parse().ok()
        })
        .unwrap_or(0)
}

#[test]
fn a_failing_run_is_reported_with_its_log_and_counted_while_the_others_finish() {
    let tmp = tempfile::tempdir().unwrap();
    let broken = tmp.path().join("broken.yaml");
    // Valid as a config; the environment fails when the run builds it.
    std::fs::write(&broken, "env: {type: gymnasium, id: NoSuchTask-v0}\n").unwrap();
    let file = small_grid(
        tmp.path(),
        600,
        &format!(
            "include:\n  - {{task: elsewhere, algorithm: broken, config: {}, seeds: [0]}}\n",
            broken.display()
        ),
    );
    let dir = tmp.path().join("g");
    let out = grid(&file, &dir, &[]);
    let said = text(&out);
    assert_eq!(out.status.code(), Some(1), "{said}");
    assert!(said.contains("FAILED elsewhere/broken/seed0"), "{said}");
    assert!(
        said.contains("NoSuchTask"),
        "the log's tail is shown: {said}"
    );
    assert!(said.contains("1 run(s) of the grid failed"), "{said}");
    let status = grid_status(&dir);
    assert_eq!(status["counts"]["done"], 2, "{status}");
    assert_eq!(status["counts"]["failed"], 1, "{status}");
    let failed = &status["runs"][2];
    assert_eq!(failed["id"], "elsewhere/broken/seed0");
    assert!(
        failed["detail"].as_str().unwrap().contains("NoSuchTask"),
        "{status}"
    );
    // Human-readable status names it too.
    let out = aec().args(["grid", "status"]).arg(&dir).output().unwrap();
    let said = text(&out);
    assert!(
        said.contains("2 done, 1 failed") && said.contains("elsewhere/broken/seed0"),
        "{said}"
    );
}

#[test]
fn no_submit_writes_the_job_array_script_for_the_unfinished_runs() {
    let tmp = tempfile::tempdir().unwrap();
    let file = small_grid(tmp.path(), 300, "");
    let dir = tmp.path().join("g");
    let out = grid(
        &file,
        &dir,
        &[
            "--backend",
            "slurm",
            "--no-submit",
            "--partition",
            "cpu",
            "--time",
            "2:00:00",
            "--cpus-per-run",
            "2",
            "--throttle",
            "1",
        ],
    );
    let said = text(&out);
    assert!(out.status.success(), "{said}");
    let script = std::fs::read_to_string(dir.join("slurm/submit-1.sbatch")).unwrap();
    for line in [
        "#SBATCH --array=0-1%1",
        "#SBATCH --cpus-per-task=2",
        "#SBATCH --partition=cpu",
        "#SBATCH --time=2:00:00",
        "    'point_run/sac/seed0'",
        "    'point_run/sac/seed1'",
        "exec \"${worker[@]}\" \"$grid\" \"$run\" >>\"$grid/$run/train.log\" 2>&1",
    ] {
        assert!(
            script.lines().any(|l| l == line),
            "no line `{line}` in\n{script}"
        );
    }
    assert!(said.contains("sbatch"), "{said}");
    // Fewer CPUs than a run's threads is refused.
    let out = grid(
        &file,
        &dir,
        &["--backend", "slurm", "--no-submit", "--cpus-per-run", "0"],
    );
    assert!(
        text(&out).contains("cpus_per_run 0 is fewer than the runs' train.threads (1)"),
        "{}",
        text(&out)
    );
}

#[test]
fn oversubscribed_threads_and_changed_configs_are_refused_before_anything_runs() {
    let cores = std::thread::available_parallelism().unwrap().get();
    let tmp = tempfile::tempdir().unwrap();
    let file = small_grid(tmp.path(), 300, "");
    let dir = tmp.path().join("g");
    let workers = (cores + 1).to_string();
    let out = grid(&file, &dir, &["--workers", &workers]);
    let said = text(&out);
    assert_eq!(out.status.code(), Some(1), "{said}");
    assert!(
        said.contains(&format!(
            "workers {workers} × train.threads 1 = {workers} threads"
        )) && said.contains(&format!("{cores} cores"))
            && said.contains("oversubscribe"),
        "{said}"
    );
    assert!(!dir.join("point_run").exists(), "nothing ran");

    // A finished grid whose preset then changes: the run is not overwritten.
    let out = grid(&file, &dir, &[]);
    assert!(out.status.success(), "{}", text(&out));
    let before = std::fs::read_to_string(dir.join("point_run/sac/seed0/metrics.csv")).unwrap();
    let changed = std::fs::read_to_string(&file)
        .unwrap()
        .replace("agent.batch_size: 32", "agent.batch_size: 16");
    std::fs::write(&file, changed).unwrap();
    let out = grid(&file, &dir, &[]);
    let said = text(&out);
    assert_eq!(out.status.code(), Some(1), "{said}");
    assert!(
        said.contains("point_run/sac/seed0") && said.contains("nothing is overwritten"),
        "{said}"
    );
    let after = std::fs::read_to_string(dir.join("point_run/sac/seed0/metrics.csv")).unwrap();
    assert_eq!(before, after);
}

#[test]
fn a_run_folder_another_live_process_trains_is_left_alone() {
    let tmp = tempfile::tempdir().unwrap();
    let file = small_grid(tmp.path(), 300, "");
    let dir = tmp.path().join("g");
    // As if a worker of a killed pool still trained seed1: this test holds
    // the run's lock, and the file names it.
    let busy = dir.join("point_run/sac/seed1");
    std::fs::create_dir_all(&busy).unwrap();
    let host = std::fs::read_to_string("/proc/sys/kernel/hostname").unwrap();
    let lock = busy.join("run.lock");
    std::fs::write(&lock, format!("{} {}", host.trim(), std::process::id())).unwrap();
    let held = std::fs::File::open(&lock).unwrap();
    held.lock().unwrap();
    let out = grid(&file, &dir, &[]);
    let said = text(&out);
    assert_eq!(out.status.code(), Some(1), "{said}");
    assert!(
        said.contains("point_run/sac/seed1 is being trained by another process")
            && said.contains(&format!("process {}", std::process::id())),
        "{said}"
    );
    assert!(dir.join("point_run/sac/seed0/summary.json").exists());
    assert!(
        !busy.join("metrics.csv").exists(),
        "nothing was written into it"
    );
    // Released (as the kernel does when its holder dies), it is taken at
    // once, though the file still names the old holder.
    drop(held);
    let out = grid(&file, &dir, &[]);
    assert!(out.status.success(), "{}", text(&out));
    assert!(busy.join("summary.json").exists());
}

#[test]
fn a_grid_killed_with_sigkill_is_taken_over_at_once_by_the_next() {
    let tmp = tempfile::tempdir().unwrap();
    let file = small_grid(tmp.path(), 3000, "");
    let dir = tmp.path().join("g");
    let (mut pool, _) = pool_past_step(&file, &dir, 600, Stdio::null);
    // The pool and its worker die at once, without a word.
    let killed = Command::new("pkill")
        .args(["-KILL", "-P", &pool.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success(), "the pool had a worker");
    pool.kill().unwrap();
    pool.wait().unwrap();
    let out = grid(&file, &dir, &["--workers", "1"]);
    let said = text(&out);
    assert!(out.status.success(), "{said}");
    assert!(!said.contains("another process"), "{said}");
    assert_eq!(grid_status(&dir)["counts"]["done"], 2);
}

#[test]
fn workers_the_stop_signal_reaches_too_are_stopped_not_failed() {
    let tmp = tempfile::tempdir().unwrap();
    let file = small_grid(tmp.path(), 3000, "");
    let dir = tmp.path().join("g");
    let (pool, _) = pool_past_step(&file, &dir, 1200, Stdio::piped);
    // A signal to every process, as `scancel` sends: the pool's forwarded
    // SIGTERM is then the worker's second, which ends it at once, and its
    // exit is no success. Here the worker ends at once (SIGKILL) while the
    // pool stops, frozen meanwhile so that it sees both in that order.
    let pid = pool.id().to_string();
    let signal = |args: &[&str]| {
        let sent = Command::new(args[0]).args(&args[1..]).status().unwrap();
        assert!(sent.success(), "{args:?}");
    };
    signal(&["kill", "-STOP", &pid]);
    signal(&["pkill", "-KILL", "-P", &pid]);
    signal(&["kill", "-TERM", &pid]);
    signal(&["kill", "-CONT", &pid]);
    let output = pool.wait_with_output().unwrap();
    let said = text(&output);
    assert!(output.status.success(), "{said}");
    assert!(!said.contains("FAILED"), "{said}");
    assert!(said.contains("stopped point_run/sac/seed0"), "{said}");
    let status = grid_status(&dir);
    assert_ne!(status["runs"][0]["state"], "failed", "{status}");
    // The next pool finishes both from where they stopped.
    let again = grid(&file, &dir, &["--workers", "1"]);
    assert!(again.status.success(), "{}", text(&again));
    assert_eq!(grid_status(&dir)["counts"]["done"], 2);
}

/// The rows of a metrics.csv whose step holds an evaluation, computed
/// here from the cells rather than by the export's code.
fn rows_at_evaluation_steps(metrics: &str) -> Vec<String> {
    let header: Vec<&str> = metrics.lines().next().unwrap().split(',').collect();
    let mark = header.iter().position(|c| *c == "eval/return").unwrap();
    let rows: Vec<&str> = metrics.lines().skip(1).collect();
    let steps: Vec<&str> = rows
        .iter()
        .filter(|r| !r.split(',').nth(mark).unwrap().is_empty())
        .map(|r| r.split(',').next().unwrap())
        .collect();
    rows.iter()
        .filter(|r| steps.contains(&r.split(',').next().unwrap()))
        .map(|r| r.to_string())
        .collect()
}

fn export(grid_dir: &Path, to: &Path) -> Output {
    aec()
        .args(["grid", "export"])
        .arg(grid_dir)
        .arg("--to")
        .arg(to)
        .output()
        .unwrap()
}

#[test]
fn an_export_keeps_what_tables_and_curves_read_and_leaves_checkpoints_behind() {
    let tmp = tempfile::tempdir().unwrap();
    let file = small_grid(tmp.path(), 1000, "");
    let dir = tmp.path().join("g");
    let out = grid(&file, &dir, &["--workers", "1"]);
    assert!(out.status.success(), "{}", text(&out));
    // seed1 as a run whose final evaluation is not written yet.
    std::fs::remove_file(dir.join("point_run/sac/seed1/summary.json")).unwrap();

    let copy = tmp.path().join("copy");
    let out = export(&dir, &copy);
    let said = text(&out);
    assert!(out.status.success(), "{said}");
    assert!(said.contains("exported 1 finished run(s)"), "{said}");
    assert!(said.contains("point_run/sac/seed1 (step 1000)"), "{said}");

    let names = |d: &Path| -> Vec<String> {
        let mut n: Vec<String> = std::fs::read_dir(d)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        n.sort();
        n
    };
    let seed0 = copy.join("point_run/sac/seed0");
    assert_eq!(
        names(&seed0),
        ["config.yaml", "metrics.csv", "summary.json"]
    );
    assert_eq!(
        names(&copy.join("point_run/sac/seed1")),
        ["config.yaml", "metrics.csv"]
    );
    let original = std::fs::read_to_string(dir.join("point_run/sac/seed0/metrics.csv")).unwrap();
    let thinned = std::fs::read_to_string(seed0.join("metrics.csv")).unwrap();
    let kept: Vec<String> = thinned.lines().skip(1).map(str::to_string).collect();
    assert_eq!(kept, rows_at_evaluation_steps(&original));
    assert!(kept.len() >= 3 && kept.len() < original.lines().count() - 1);

    // The copy tabulates and draws as the grid does.
    let table = |d: &Path| {
        let out = aec().arg("table").arg(d).output().unwrap();
        assert!(out.status.success(), "{}", text(&out));
        String::from_utf8(out.stdout).unwrap()
    };
    let from_copy = table(&copy);
    assert_eq!(from_copy, table(&dir));
    assert!(from_copy.contains("(1/2 seeds)"), "{from_copy}");
    let drawn = |d: &Path, name: &str| {
        let image = tmp.path().join(name);
        let out = aec()
            .arg("plot")
            .arg(d)
            .arg("--out")
            .arg(&image)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", text(&out));
        aec_lab::results::plot::read_figure(&image).unwrap()
    };
    assert_eq!(drawn(&copy, "copy.png"), drawn(&dir, "grid.png"));

    // Exporting again replaces the copy; a folder holding other files is refused.
    let again = export(&dir, &copy);
    assert!(again.status.success(), "{}", text(&again));
    let other = tmp.path().join("other");
    std::fs::create_dir_all(&other).unwrap();
    std::fs::write(other.join("notes.txt"), "mine").unwrap();
    let refused = export(&dir, &other);
    let said = text(&refused);
    assert!(!refused.status.success(), "{said}");
    assert!(said.contains("holds files but no grid.json"), "{said}");
    assert_eq!(
        std::fs::read_to_string(other.join("notes.txt")).unwrap(),
        "mine"
    );
    // So is another grid's own folder, checkpoints and all.
    let live = tmp.path().join("live");
    let out = grid(&file, &live, &["--workers", "1"]);
    assert!(out.status.success(), "{}", text(&out));
    let refused = export(&dir, &live);
    let said = text(&refused);
    assert!(
        said.contains("it is a grid's own folder, not an export"),
        "{said}"
    );
    assert!(live.join("point_run/sac/seed0/summary.json").is_file());
}

#[test]
fn a_finished_grid_given_a_larger_budget_resumes_each_run_to_it() {
    let tmp = tempfile::tempdir().unwrap();
    let file = small_grid(tmp.path(), 300, "");
    // A budget the warm-up covers is warned about before anything runs.
    let dry = grid(
        &file,
        &tmp.path().join("dry"),
        &["--dry-run", "--set", "train.steps=150"],
    );
    assert!(
        text(&dry).contains(
            "2 runs (point_run/sac/seed0, …): `train.warmup_steps` (200) >= `train.steps` (150)"
        ),
        "{}",
        text(&dry)
    );

    let dir = tmp.path().join("g");
    let out = grid(&file, &dir, &[]);
    assert!(out.status.success(), "{}", text(&out));
    let run = dir.join("point_run/sac/seed0");
    let short = std::fs::read_to_string(run.join("metrics.csv")).unwrap();

    // Another key than a resumable one is refused, named per folder.
    let out = grid(&file, &dir, &["--set", "agent.batch_size=16"]);
    let said = text(&out);
    assert_eq!(out.status.code(), Some(1), "{said}");
    assert!(
        said.contains("point_run/sac/seed0: differs in agent.batch_size (32 → 16)")
            && said.contains("point_run/sac/seed1: differs in agent.batch_size (32 → 16)"),
        "{said}"
    );

    let out = grid(&file, &dir, &["--set", "train.steps=600"]);
    let said = text(&out);
    assert!(out.status.success(), "{said}");
    assert!(
        said.contains("point_run/sac/seed0: extended (train.steps (300 → 600))"),
        "{said}"
    );
    assert_eq!(grid_status(&dir)["counts"]["done"], 2);
    let summary = aec_train::Summary::read(&run).unwrap().unwrap();
    assert_eq!(summary.steps, 600);
    assert!(run.join("summary-step300.json").is_file());
    // The extended run is the run a budget of 600 from the start makes.
    let straight = tmp.path().join("straight");
    let out = grid(&file, &straight, &["--set", "train.steps=600"]);
    assert!(out.status.success(), "{}", text(&out));
    assert_eq!(
        metrics_without_timing(&run),
        metrics_without_timing(&straight.join("point_run/sac/seed0"))
    );
    let long = std::fs::read_to_string(run.join("metrics.csv")).unwrap();
    assert!(long.lines().count() > short.lines().count());

    // A summary cut short is no finished run: the table names it and
    // leaves it out, and the grid evaluates the run anew.
    let other = dir.join("point_run/sac/seed1");
    let whole = std::fs::read_to_string(other.join("summary.json")).unwrap();
    std::fs::write(other.join("summary.json"), "{\"steps\": 60").unwrap();
    let status = grid_status(&dir);
    assert_eq!(status["counts"]["done"], 1, "{status}");
    let table = aec().arg("table").arg(&dir).output().unwrap();
    let said = text(&table);
    assert!(
        said.contains("1 run(s) have a summary.json that does not read")
            && said.contains(&other.join("summary.json").display().to_string()),
        "{said}"
    );
    let out = grid(&file, &dir, &["--set", "train.steps=600"]);
    assert!(out.status.success(), "{}", text(&out));
    let again = aec_train::Summary::read(&other).unwrap().unwrap();
    let before: aec_train::Summary = serde_json::from_str(&whole).unwrap();
    assert_eq!(again.steps, 600);
    assert_eq!(again.eval.return_mean, before.eval.return_mean);
    assert!(other.join("summary.json.unreadable").is_file());
}
