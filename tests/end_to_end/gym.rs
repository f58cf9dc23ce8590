//! Errors a user can act on, through the `aec` binary and the real
//! gymnasium stack in `.venv-gym/`: a missing package, an unknown id, a
//! Python exception in `step` or `reset` (with its traceback, the run's
//! files kept), NaN or inf in an observation, reward or cost, an action
//! size the env does not have, and an unsupported space.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn aec() -> Command {
    let mut cmd = Command::new(crate::common::aec_binary());
    // The test environments of tests/python/aec_faulty_envs.py.
    cmd.env(
        "PYTHONPATH",
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("python"),
    );
    cmd
}

/// A short SAC run on the env block `env`, into `run`.
fn train(env: &str, run: &Path, extra: &[&str]) -> Output {
    aec()
        .arg("train")
        .arg(
            PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join("../examples/configs/point_run/sac.yaml"),
        )
        .args(["--quiet", "--out"])
        .arg(run)
        .args(["--set", &format!("env={env}")])
        .args([
            "--set",
            "train.steps=300",
            "--set",
            "train.warmup_steps=100",
            "--set",
            "train.log_every=10",
            "--set",
            "train.checkpoint_every=20",
            "--set",
            "agent.actor.hidden=[8, 8]",
            "--set",
            "agent.reward_critic.ensemble.hidden=[8, 8]",
        ])
        .args(extra)
        .output()
        .unwrap()
}

fn failed(out: &Output) -> String {
    let stderr = String::from_utf8_lossy(&out.stderr).into_owned();
    assert_eq!(
        out.status.code(),
        Some(1),
        "expected a clean error: {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

/// Training on `env` fails with every one of `messages`, and leaves no run
/// directory behind.
fn refused_before_training(env: &str, messages: &[&str]) {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let stderr = failed(&train(env, &run, &[]));
    for message in messages {
        assert!(stderr.contains(message), "{message}: {stderr}");
    }
    assert!(
        !run.exists(),
        "no run directory for a run that never started"
    );
}

const FAULTY: &str =
    "{type: gymnasium, id: AecFaulty-v0, imports: [aec_faulty_envs], wrapper: {type: info, key: cost}";

#[test]
fn a_python_exception_in_step_is_an_error_with_its_traceback_and_the_run_is_kept() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let stderr = failed(&train(
        &format!("{FAULTY}, kwargs: {{mode: raise, fail_at: 55}}}}"),
        &run,
        &[],
    ));
    assert!(stderr.contains("step: Python raised"), "{stderr}");
    assert!(
        stderr.contains("Traceback (most recent call last)"),
        "{stderr}"
    );
    assert!(
        stderr.contains("RuntimeError: the simulator diverged at step 55"),
        "{stderr}"
    );
    assert!(stderr.contains("aec_faulty_envs.py"), "{stderr}");
    let csv = std::fs::read_to_string(run.join("metrics.csv")).unwrap();
    assert_eq!(
        csv.lines().count(),
        1 + 5,
        "rows of steps 10..50 are kept:\n{csv}"
    );
    assert!(run
        .join("checkpoints/step_000000000040/manifest.json")
        .is_file());
}

#[test]
fn a_python_exception_in_reset_is_an_error_with_its_traceback() {
    let dir = tempfile::tempdir().unwrap();
    let stderr = failed(&train(
        &format!("{FAULTY}, kwargs: {{mode: raise_in_reset}}}}"),
        &dir.path().join("run"),
        &[],
    ));
    assert!(stderr.contains("reset: Python raised"), "{stderr}");
    assert!(
        stderr.contains("ValueError: the arena could not be built"),
        "{stderr}"
    );
}

#[test]
fn nan_or_inf_in_an_observation_a_reward_or_a_cost_is_an_error_naming_the_step() {
    for (mode, fail_at, shown) in [
        ("nan", 30, "observation [3.0, NaN, 3.0]"),
        ("inf_reward", 41, "reward inf"),
        ("nan_cost", 12, "cost NaN"),
    ] {
        let dir = tempfile::tempdir().unwrap();
        let stderr = failed(&train(
            &format!("{FAULTY}, kwargs: {{mode: {mode}, fail_at: {fail_at}}}}}"),
            &dir.path().join("run"),
            &[],
        ));
        // Steps count from 0 in the message: the 30th step is step 29.
        let step = fail_at - 1;
        assert!(
            stderr.contains(&format!("step {step}: non-finite output")),
            "{mode}: {stderr}"
        );
        assert!(stderr.contains(shown), "{mode}: {stderr}");
    }
}

#[test]
fn an_action_dimension_the_env_does_not_have_is_refused_before_training() {
    refused_before_training(
        "{type: gymnasium, id: Hopper-v4, action_dim: 4, wrapper: {type: velocity}}",
        &[
            "env.action_dim",
            "is 4, but `Hopper-v4` has actions of length 3",
        ],
    );
}

#[test]
fn an_unknown_id_passes_gymnasiums_own_message_through() {
    let dir = tempfile::tempdir().unwrap();
    let stderr = failed(&train(
        "{type: gymnasium, id: Walker3d-v4, wrapper: {type: velocity}}",
        &dir.path().join("run"),
        &[],
    ));
    assert!(
        stderr.contains("making gymnasium `Walker3d-v4`"),
        "{stderr}"
    );
    assert!(stderr.contains("Walker3d"), "{stderr}");
    assert!(stderr.contains("doesn't exist"), "{stderr}");
}

#[test]
fn a_discrete_action_space_is_refused_before_training() {
    refused_before_training(
        "{type: gymnasium, id: CartPole-v1, wrapper: {type: none}}",
        &["action_space is not supported", "Discrete(2)"],
    );
}

#[test]
fn a_missing_python_stack_says_what_to_run() {
    let dir = tempfile::tempdir().unwrap();
    let empty_venv = dir.path().join("venv");
    std::fs::create_dir_all(empty_venv.join("lib/python3.11/site-packages")).unwrap();
    let out = aec()
        .env("AEC_GYM_VENV", &empty_venv)
        .args(["train", "--quiet", "--out"])
        .arg(dir.path().join("run"))
        .args([
            "--set",
            "env={type: gymnasium, id: Hopper-v4, wrapper: {type: velocity}}",
        ])
        .output()
        .unwrap();
    let stderr = failed(&out);
    // numpy may come from the system's own packages; gymnasium never does.
    assert!(stderr.contains("is missing or broken in"), "{stderr}");
    assert!(stderr.contains("scripts/setup"), "{stderr}");
}
