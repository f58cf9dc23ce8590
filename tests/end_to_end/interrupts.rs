//! The `aec` binary under interruption: SIGINT and SIGTERM write a
//! checkpoint and exit 0; a process killed with SIGKILL at a random moment,
//! also while it writes a checkpoint, resumes without error and with an
//! intact log; an unwritable run directory is a clear error.

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output, Stdio};
use std::time::{Duration, Instant};

use rand::{Rng as _, SeedableRng};

fn aec() -> Command {
    Command::new(crate::common::aec_binary())
}

fn preset() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/configs/point_run/sac.yaml")
}

/// A run without periodic checkpoints, once it has written a few log rows.
fn start_training_until_it_logs(run: &Path) -> Child {
    let child = start_training(run, 0);
    let csv = run.join("metrics.csv");
    wait_until("a few log rows", || {
        std::fs::read_to_string(&csv).is_ok_and(|t| t.lines().count() > 4)
    });
    child
}

/// A long, small SAC run that checkpoints every `every` steps.
fn start_training(run: &Path, every: usize) -> Child {
    aec()
        .arg("train")
        .arg(preset())
        .args([
            "--set",
            "train.steps=1000000",
            "--set",
            "train.warmup_steps=100",
            "--set",
            "train.log_every=50",
            "--set",
            &format!("train.checkpoint_every={every}"),
            "--set",
            "agent.batch_size=32",
            "--set",
            "agent.actor.hidden=[32, 32]",
            "--set",
            "agent.reward_critic.ensemble.hidden=[32, 32]",
            "--quiet",
            "--out",
        ])
        .arg(run)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("aec starts")
}

fn wait_until(what: &str, mut ready: impl FnMut() -> bool) {
    let deadline = Instant::now() + Duration::from_secs(120);
    while !ready() {
        assert!(Instant::now() < deadline, "timed out waiting for {what}");
        std::thread::sleep(Duration::from_millis(5));
    }
}

fn checkpoint_steps(run: &Path) -> Vec<u64> {
    let Ok(entries) = std::fs::read_dir(run.join("checkpoints")) else {
        return Vec::new();
    };
    let mut steps: Vec<u64> = entries
        .filter_map(|e| {
            let name = e.ok()?.file_name().to_string_lossy().into_owned();
            name.strip_prefix("step_")?.parse().ok()
        })
        .collect();
    steps.sort();
    steps
}

fn signal(child: &Child, name: &str) {
    let status = Command::new("kill")
        .args([format!("-{name}"), child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
}

fn finished(child: Child) -> Output {
    child.wait_with_output().unwrap()
}

/// Resumes `run` up to `steps` and asserts a clean finish.
fn resume_to(run: &Path, steps: u64) -> String {
    let out = aec()
        .arg("resume")
        .arg(run)
        .args(["--quiet", "--set", &format!("train.steps={steps}")])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "resume failed: {stderr}");
    assert!(run.join("summary.json").is_file());
    stderr
}

/// Every row has the header's width; steps rise strictly, except the final
/// evaluation's row, which repeats the last step.
fn assert_log_intact(run: &Path, last: u64) {
    let text = std::fs::read_to_string(run.join("metrics.csv")).unwrap();
    let mut lines = text.lines();
    let width = lines.next().unwrap().split(',').count();
    let steps: Vec<u64> = lines
        .map(|l| {
            assert_eq!(l.split(',').count(), width, "a torn row: {l}");
            l.split(',').next().unwrap().parse().unwrap()
        })
        .collect();
    let (&end, body) = steps.split_last().unwrap();
    assert_eq!(end, last);
    assert!(
        body.windows(2).all(|w| w[0] < w[1]),
        "steps repeat or go back: {steps:?}"
    );
    assert_event_file_intact(run);
}

/// Walks the TFRecord framing of the event file: every record's length and
/// data checksums hold, and nothing trails the last record.
fn assert_event_file_intact(run: &Path) {
    let tb = run.join("tb");
    let file = std::fs::read_dir(&tb).unwrap().next().unwrap().unwrap();
    let bytes = std::fs::read(file.path()).unwrap();
    let mut at = 0;
    let mut records = 0;
    while at < bytes.len() {
        assert!(at + 12 <= bytes.len(), "torn record header at byte {at}");
        let len_bytes = &bytes[at..at + 8];
        let len = u64::from_le_bytes(len_bytes.try_into().unwrap()) as usize;
        let len_crc = u32::from_le_bytes(bytes[at + 8..at + 12].try_into().unwrap());
        assert_eq!(len_crc, aec_train::tensorboard::masked_crc32c(len_bytes));
        let data = &bytes[at + 12..at + 12 + len];
        let crc_at = at + 12 + len;
        let data_crc = u32::from_le_bytes(bytes[crc_at..crc_at + 4].try_into().unwrap());
        assert_eq!(data_crc, aec_train::tensorboard::masked_crc32c(data));
        at = crc_at + 4;
        records += 1;
    }
    assert!(records > 1);
}

#[test]
fn sigint_and_sigterm_write_a_checkpoint_exit_zero_and_say_how_to_resume() {
    for name in ["INT", "TERM"] {
        let dir = tempfile::tempdir().unwrap();
        let run = dir.path().join("run");
        let child = start_training_until_it_logs(&run);
        signal(&child, name);
        let out = finished(child);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "SIG{name}: {stderr}");
        assert!(stderr.contains("aec resume"), "{stderr}");
        let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let step = report["stopped_at_step"].as_u64().unwrap();
        assert_eq!(checkpoint_steps(&run), vec![step]);
        resume_to(&run, step + 120);
        assert_log_intact(&run, step + 120);
    }
}

#[test]
fn a_run_killed_at_random_moments_resumes_without_error() {
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(17);
    for _ in 0..3 {
        let dir = tempfile::tempdir().unwrap();
        let run = dir.path().join("run");
        let mut child = start_training(&run, 100);
        wait_until("the first checkpoint", || {
            !checkpoint_steps(&run).is_empty()
        });
        std::thread::sleep(Duration::from_millis(rng.random_range(0..1500)));
        child.kill().unwrap();
        finished(child);
        let newest = *checkpoint_steps(&run).last().unwrap();
        resume_to(&run, newest + 150);
        assert_log_intact(&run, newest + 150);
    }
}

#[test]
fn a_run_killed_while_writing_a_checkpoint_resumes_from_the_one_before() {
    let mut caught = 0;
    for _ in 0..10 {
        let dir = tempfile::tempdir().unwrap();
        let run = dir.path().join("run");
        let mut child = start_training(&run, 50);
        wait_until("the first checkpoint", || {
            !checkpoint_steps(&run).is_empty()
        });
        let checkpoints = run.join("checkpoints");
        let partial = || {
            std::fs::read_dir(&checkpoints).is_ok_and(|mut entries| {
                entries.any(|e| {
                    e.is_ok_and(|e| e.file_name().to_string_lossy().starts_with(".partial-"))
                })
            })
        };
        let deadline = Instant::now() + Duration::from_secs(20);
        while !partial() && Instant::now() < deadline {
            std::thread::yield_now();
        }
        child.kill().unwrap();
        finished(child);
        let newest = *checkpoint_steps(&run).last().unwrap();
        if partial() {
            caught += 1;
        }
        resume_to(&run, newest + 100);
        assert_log_intact(&run, newest + 100);
        if caught == 2 {
            break;
        }
    }
    assert!(
        caught > 0,
        "never killed the process inside a checkpoint write"
    );
}

#[test]
fn an_unwritable_run_directory_is_a_clear_error_before_training() {
    // /sys refuses new folders even to root.
    let out = aec()
        .arg("train")
        .arg(preset())
        .args(["--quiet", "--out", "/sys/aec-unwritable-run"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("/sys/aec-unwritable-run"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn eval_reports_the_newest_checkpoint_and_resume_explains_a_missing_one() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let out = aec()
        .arg("train")
        .arg(preset())
        .args([
            "--quiet",
            "--set",
            "train.steps=300",
            "--set",
            "train.warmup_steps=100",
            "--set",
            "agent.actor.hidden=[16, 16]",
            "--pause-at",
            "200",
            "--out",
        ])
        .arg(&run)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = aec()
        .arg("eval")
        .arg(&run)
        .args(["--episodes", "2"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let report: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(report["step"], 200);
    assert_eq!(report["eval"]["episodes"], 2);
    assert!(report["eval"]["return_mean"].as_f64().unwrap().is_finite());

    std::fs::remove_dir_all(run.join("checkpoints")).unwrap();
    let out = aec().arg("resume").arg(&run).output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{stderr}");
    assert!(stderr.contains("no usable checkpoint"), "{stderr}");
}

#[test]
fn a_second_interrupt_ends_the_process_at_once_without_crashing() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let child = start_training_until_it_logs(&run);
    signal(&child, "INT");
    std::thread::sleep(Duration::from_millis(20));
    signal(&child, "INT");
    let out = finished(child);
    let stderr = String::from_utf8_lossy(&out.stderr);
    // 130 when the second signal came before the checkpoint was written; 0
    // when both arrived together and counted as one. Never a crash: exit
    // handlers racing libtorch once made this a segmentation fault.
    assert!(
        matches!(out.status.code(), Some(0 | 130)),
        "{:?}: {stderr}",
        out.status
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
}

#[test]
fn four_envs_killed_after_a_checkpoint_resume_to_the_metrics_of_a_run_never_stopped() {
    let dir = tempfile::tempdir().unwrap();
    let (straight, killed) = (dir.path().join("straight"), dir.path().join("killed"));
    let run = |out: &Path| {
        let mut command = aec();
        command.arg("train").arg(preset()).args([
            "--set",
            "train.envs=4",
            "--set",
            "train.steps=4000",
            "--set",
            "train.warmup_steps=200",
            "--set",
            "train.log_every=100",
            "--set",
            "train.eval_every=1000",
            "--set",
            "train.eval_episodes=1",
            "--set",
            "train.checkpoint_every=400",
            "--set",
            "env.max_episode_steps=150",
            "--set",
            "agent.batch_size=16",
            "--set",
            "agent.actor.hidden=[8, 8]",
            "--set",
            "agent.reward_critic.ensemble.hidden=[8, 8]",
            "--quiet",
            "--out",
        ]);
        command.arg(out);
        command
    };
    let out = run(&straight).output().unwrap();
    assert!(out.status.success(), "{}", crate::common::text(&out));

    let mut child = run(&killed)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    wait_until("a checkpoint past the first episodes", || {
        checkpoint_steps(&killed).last().is_some_and(|&s| s >= 800)
    });
    child.kill().unwrap();
    finished(child);
    assert!(!killed.join("summary.json").exists(), "killed too late");
    resume_to(&killed, 4000);
    assert_eq!(
        crate::common::metrics_without_timing(&straight),
        crate::common::metrics_without_timing(&killed)
    );
}
