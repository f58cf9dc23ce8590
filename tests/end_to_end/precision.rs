//! `train.precision` from the command line: a run paused in fp32 resumes in
//! bf16, says so, records the new precision and keeps training; on a CPU
//! without AMX, bf16 warns once that it will be slow.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use aec_core::CpuBf16Support;

fn aec() -> Command {
    Command::new(crate::common::aec_binary())
}

fn preset() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/configs/point_run/aecsac.yaml")
}

fn ok(out: Output) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(out.status.success(), "{stderr}");
    stderr
}

/// The last row's value of `column` in the run's metrics.csv.
fn last_value(run: &Path, column: &str) -> f64 {
    let text = std::fs::read_to_string(run.join("metrics.csv")).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = header.iter().position(|h| *h == column).unwrap();
    lines
        .rev()
        .find_map(|l| l.split(',').nth(at).and_then(|v| v.parse().ok()))
        .unwrap_or_else(|| panic!("no value of {column}"))
}

#[test]
fn a_run_paused_in_fp32_resumes_in_bf16_and_says_so() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let small = [
        "--set",
        "agent.actor.hidden=[16, 16]",
        "--set",
        "train.warmup_steps=100",
        "--set",
        "train.log_every=100",
        "--set",
        "train.eval_episodes=1",
        "--set",
        "agent.cost_critic.probe_every=100",
    ];
    let stderr = ok(aec()
        .arg("train")
        .arg(preset())
        .args(small)
        .args(["--quiet", "--set", "train.steps=400", "--pause-at", "200"])
        .arg("--out")
        .arg(&run)
        .output()
        .unwrap());
    assert!(
        !stderr.contains("bf16"),
        "an fp32 run spoke of bf16: {stderr}"
    );

    let stderr = ok(aec()
        .arg("resume")
        .arg(&run)
        .args(["--quiet", "--set", "train.precision=bf16"])
        .output()
        .unwrap());
    assert!(
        stderr.contains("resuming in bf16 a run trained so far in fp32"),
        "{stderr}"
    );
    let slow = CpuBf16Support::this_machine().slow_bf16_warning();
    assert_eq!(
        stderr.matches("`train.precision` is bf16 but").count(),
        usize::from(slow.is_some()),
        "the slow-bf16 warning is given once exactly where the CPU lacks AMX: {stderr}"
    );
    let config = std::fs::read_to_string(run.join("config.yaml")).unwrap();
    assert!(config.contains("precision: bf16"), "{config}");
    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(run.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["steps"], 400);
    for column in ["loss/reward_critic", "loss/cost_critic", "loss/actor"] {
        assert!(last_value(&run, column).is_finite(), "{column}");
    }
}

#[test]
fn an_unknown_precision_names_the_key_and_the_choices() {
    let out = aec()
        .arg("train")
        .arg(preset())
        .args(["--set", "train.precision=fp16", "--dry-run"])
        .output()
        .unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    for part in ["train.precision", "fp16", "fp32", "bf16"] {
        assert!(stderr.contains(part), "missing {part}: {stderr}");
    }
}
