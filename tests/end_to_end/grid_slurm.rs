//! `aec grid --backend slurm` against a real Slurm: a one-node cluster on
//! this machine, started by `scripts/test-slurm-cluster start` (CI runs
//! it; `scripts/test` runs these tests with `--ignored` after it). A grid
//! of four small native runs goes through sbatch to completion and `aec
//! grid status` reports it; an array task cancelled with `scancel` writes
//! its checkpoint, and resubmitting the grid resumes it to the metrics of a
//! run never cancelled.

use crate::common::{aec, grid_status, metrics_without_timing, text};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

fn grid_file(dir: &Path, seeds: &str, steps: usize) -> PathBuf {
    let configs = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/configs");
    let path = dir.join("slurm-grid.yaml");
    std::fs::write(
        &path,
        format!(
            "configs: {}\ntasks: [point_run]\nalgorithms: [sac, td3lag]\nseeds: {seeds}\nset:\n  train.steps: {steps}\n  \
             train.warmup_steps: 200\n  train.eval_every: 1000\n  train.eval_episodes: 2\n  train.log_every: 100\n  \
             train.checkpoint_every: 0\n  train.threads: 1\n  env.max_episode_steps: 200\n  agent.batch_size: 32\n  \
             agent.actor.hidden: [32, 32]\n  agent.reward_critic.ensemble.hidden: [32, 32]\n",
            configs.display()
        ),
    )
    .unwrap();
    path
}

fn submit(file: &Path, dir: &Path) {
    let out = aec()
        .arg("grid")
        .arg(file)
        .arg("--out")
        .arg(dir)
        .args(["--backend", "slurm", "--throttle", "2"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out));
    assert!(text(&out).contains("submitted job"), "{}", text(&out));
}

fn wait_for(what: &str, mut ready: impl FnMut() -> bool) {
    let deadline = Instant::now() + Duration::from_secs(400);
    while !ready() {
        assert!(Instant::now() < deadline, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(200));
    }
}

#[test]
#[ignore = "needs the test Slurm cluster: scripts/test-slurm-cluster start"]
fn a_grid_runs_through_sbatch_to_completion_and_status_reports_it() {
    let tmp = tempfile::tempdir().unwrap();
    let file = grid_file(tmp.path(), "[0, 1]", 600);
    let dir = tmp.path().join("grid");
    submit(&file, &dir);
    let script = std::fs::read_to_string(dir.join("slurm/submit-1.sbatch")).unwrap();
    assert!(
        script.contains("#SBATCH --array=0-3%2") && script.contains("#SBATCH --cpus-per-task=1"),
        "{script}"
    );
    wait_for("four finished runs", || {
        grid_status(&dir)["counts"]["done"] == 4
    });
    let report = grid_status(&dir);
    for run in report["runs"].as_array().unwrap() {
        assert_eq!(run["state"], "done", "{report}");
        assert!(
            run["slurm_task"].as_str().unwrap().contains('_'),
            "{report}"
        );
        let log = std::fs::read_to_string(dir.join(run["id"].as_str().unwrap()).join("train.log"))
            .unwrap();
        assert!(log.contains("== slurm job"), "{log}");
    }
    // Submitting again finds nothing to do.
    let out = aec()
        .arg("grid")
        .arg(&file)
        .arg("--out")
        .arg(&dir)
        .args(["--backend", "slurm"])
        .output()
        .unwrap();
    assert!(text(&out).contains("nothing to submit"), "{}", text(&out));
}

#[test]
#[ignore = "needs the test Slurm cluster: scripts/test-slurm-cluster start"]
fn a_cancelled_array_task_is_resumed_by_resubmitting_the_grid() {
    let tmp = tempfile::tempdir().unwrap();
    let file = grid_file(tmp.path(), "[0]", 4000);
    // The same grid, run locally without interruption, for comparison.
    let whole = tmp.path().join("whole");
    let out = aec()
        .arg("grid")
        .arg(&file)
        .arg("--out")
        .arg(&whole)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out));

    let dir = tmp.path().join("grid");
    submit(&file, &dir);
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("grid.json")).unwrap()).unwrap();
    let task = manifest["runs"][0]["slurm_task"]
        .as_str()
        .unwrap()
        .to_string();
    let run = dir.join("point_run/sac/seed0");
    wait_for("the first run to log past step 1000", || {
        std::fs::read_to_string(run.join("metrics.csv"))
            .map(|t| t.lines().count() > 11)
            .unwrap_or(false)
    });
    let cancel = Command::new("scancel").arg(&task).status().unwrap();
    assert!(cancel.success());
    wait_for("the cancelled task to leave the queue", || {
        let out = Command::new("squeue")
            .args(["--noheader", "--array", "--format=%i"])
            .output()
            .unwrap();
        !String::from_utf8_lossy(&out.stdout)
            .lines()
            .any(|l| l.trim() == task)
    });
    wait_for("the other run to finish", || {
        dir.join("point_run/td3lag/seed0/summary.json").exists()
    });
    let report = grid_status(&dir);
    assert_eq!(report["runs"][0]["state"], "interrupted", "{report}");
    assert!(!run.join("summary.json").exists());

    submit(&file, &dir);
    wait_for("the resumed run to finish", || {
        grid_status(&dir)["counts"]["done"] == 2
    });
    let log = std::fs::read_to_string(run.join("train.log")).unwrap();
    assert!(
        log.contains("interrupted") && log.contains("resuming"),
        "{log}"
    );
    assert_eq!(
        metrics_without_timing(&run),
        metrics_without_timing(&whole.join("point_run/sac/seed0"))
    );
}

#[test]
#[ignore = "needs the test Slurm cluster: scripts/test-slurm-cluster start"]
fn a_submission_sbatch_refuses_leaves_a_grid_folder_status_reads() {
    let tmp = tempfile::tempdir().unwrap();
    let file = grid_file(tmp.path(), "[0]", 300);
    let dir = tmp.path().join("g");
    let out = aec()
        .arg("grid")
        .arg(&file)
        .arg("--out")
        .arg(&dir)
        .args(["--backend", "slurm", "--partition", "no-such-partition"])
        .output()
        .unwrap();
    let said = text(&out);
    assert!(!out.status.success(), "{said}");
    assert!(
        said.contains("sbatch refused the grid's job script")
            && said.contains("sinfo")
            && said.contains("nothing was submitted"),
        "{said}"
    );
    // No job script left behind, and a grid.json that status reads: every
    // run pending.
    let scripts: Vec<_> = std::fs::read_dir(dir.join("slurm"))
        .map(|d| d.filter_map(|e| e.ok()).collect())
        .unwrap_or_default();
    assert!(scripts.is_empty(), "{scripts:?}");
    let status = grid_status(&dir);
    assert_eq!(status["counts"]["pending"], 2, "{status}");
}
