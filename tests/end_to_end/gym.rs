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

/// `aec train` of a tiny SAC on the env block `env`, into `run`, with
/// `settings` (`key=value`, each passed as `--set`).
fn train_command(env: &str, run: &Path, settings: &[&str]) -> Command {
    let mut command = aec();
    command
        .arg("train")
        .arg(
            PathBuf::from(env!("CARGO_MANIFEST_DIR"))
                .join("../examples/configs/point_run/sac.yaml"),
        )
        .args(["--quiet", "--out"])
        .arg(run)
        .args(["--set", &format!("env={env}")]);
    let tiny = [
        "agent.actor.hidden=[8, 8]",
        "agent.reward_critic.ensemble.hidden=[8, 8]",
    ];
    for setting in settings.iter().chain(&tiny) {
        command.args(["--set", setting]);
    }
    command
}

/// A short SAC run on the env block `env`, into `run`.
fn train(env: &str, run: &Path, extra: &[&str]) -> Output {
    train_command(
        env,
        run,
        &[
            "train.steps=300",
            "train.warmup_steps=100",
            "train.log_every=10",
            "train.checkpoint_every=20",
        ],
    )
    .args(extra)
    .output()
    .unwrap()
}

fn summary(run: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(run.join("summary.json")).unwrap()).unwrap()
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
    assert!(
        stderr.contains("at step 55: gymnasium `AecFaulty-v0`: step (after 54 steps of this env): Python raised"),
        "{stderr}"
    );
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
    assert!(
        stderr.contains("reset (after 0 steps of this env): Python raised"),
        "{stderr}"
    );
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
        // Steps count from 1 in the message, as in every "at step N".
        assert!(
            stderr.contains(&format!("at step {fail_at}: non-finite output")),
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
    assert!(
        stderr.contains(&format!(
            "the gym venv's Python ({}) `{}` cannot be started",
            empty_venv.display(),
            empty_venv.join("bin/python").display()
        )),
        "{stderr}"
    );
    assert!(stderr.contains("scripts/setup"), "{stderr}");
}

/// The pids of `parent`'s child processes, oldest first.
fn children(parent: u32) -> Vec<u32> {
    let mut pids: Vec<u32> = std::fs::read_dir(format!("/proc/{parent}/task"))
        .into_iter()
        .flatten()
        .flatten()
        .filter_map(|task| std::fs::read_to_string(task.path().join("children")).ok())
        .flat_map(|list| {
            list.split_whitespace()
                .filter_map(|p| p.parse().ok())
                .collect::<Vec<u32>>()
        })
        .collect();
    pids.sort_unstable();
    pids
}

/// A run of 1 200 steps on the well-behaved faulty env (it never fails)
/// with a checkpoint every 100 steps, started in the background.
fn spawn_long_run(run: &Path) -> std::process::Child {
    train_command(
        &format!("{FAULTY}, kwargs: {{mode: none}}}}"),
        run,
        &[
            "train.steps=1200",
            "train.warmup_steps=100",
            "train.log_every=50",
            "train.checkpoint_every=100",
            "train.eval_every=0",
        ],
    )
    .stderr(std::process::Stdio::piped())
    .spawn()
    .unwrap()
}

#[test]
fn a_worker_killed_with_sigkill_stops_the_run_with_a_named_error_and_resume_finishes_it() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let child = spawn_long_run(&run);
    let checkpoint = run.join("checkpoints/step_000000000200/manifest.json");
    let started = std::time::Instant::now();
    while !checkpoint.is_file() {
        assert!(
            started.elapsed().as_secs() < 120,
            "no checkpoint at step 200"
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    // The training env's worker is the first the trainer started.
    let worker = children(child.id())[0];
    assert!(Command::new("kill")
        .args(["-9", &worker.to_string()])
        .status()
        .unwrap()
        .success());
    let out = child.wait_with_output().unwrap();
    let stderr = failed(&out);
    assert!(
        stderr.contains("gymnasium `AecFaulty-v0`: step (after"),
        "{stderr}"
    );
    assert!(
        stderr.contains(&format!(
            "its worker process (pid {worker}) was killed by signal 9 (SIGKILL)"
        )),
        "{stderr}"
    );
    assert!(stderr.contains("at step "), "{stderr}");

    let resumed = aec()
        .arg("resume")
        .arg(&run)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(
        resumed.status.success(),
        "{}",
        String::from_utf8_lossy(&resumed.stderr)
    );
    assert_eq!(summary(&run)["steps"], 1200);
}

#[test]
fn with_restart_on_crash_a_segfaulting_worker_is_replaced_and_the_run_finishes() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let once = dir.path().join("crashed-once");
    let out = train(
        &format!(
            "{FAULTY}, restart_on_crash: 1, kwargs: {{mode: segfault, fail_at: 30, once_file: {}}}}}",
            once.display()
        ),
        &run,
        &[],
    );
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(once.is_file(), "the env never crashed");
    assert!(
        stderr.contains("was killed by signal 11 (SIGSEGV)"),
        "{stderr}"
    );
    assert!(
        stderr.contains("the worker was restarted (1 so far in this run)"),
        "{stderr}"
    );
    let csv = std::fs::read_to_string(run.join("metrics.csv")).unwrap();
    let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
    let column = header
        .iter()
        .position(|c| *c == "env/restarts")
        .expect("an env/restarts column");
    let restarts: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(column).unwrap())
        .filter(|v| !v.is_empty())
        .collect();
    // Rows every 10 steps (the final evaluation's row has none): 0 before
    // the crash at step 30, 1 from then on.
    assert_eq!(restarts.first(), Some(&"0"), "{csv}");
    assert_eq!(restarts.last(), Some(&"1"), "{csv}");
    // The lost step stored nothing, but the run still counts 300 steps.
    assert_eq!(summary(&run)["steps"], 300);
}

#[test]
fn worker_keys_are_refused_with_in_process() {
    refused_before_training(
        "{type: gymnasium, id: Hopper-v4, process: in_process, restart_on_crash: 2, wrapper: {type: velocity}}",
        &["env.restart_on_crash", "applies to env workers only, but `process` is in_process"],
    );
    refused_before_training(
        "{type: gymnasium, id: Hopper-v4, process: sideways, wrapper: {type: velocity}}",
        &["env.process", "sideways", "worker", "in_process"],
    );
}

#[test]
fn an_env_class_named_module_colon_class_and_a_module_colon_id_train() {
    for id in ["aec_faulty_envs:Faulty", "aec_faulty_envs:AecFaulty-v0"] {
        let dir = tempfile::tempdir().unwrap();
        let out = train(
            &format!("{{type: gymnasium, id: '{id}', kwargs: {{mode: none}}, max_episode_steps: 40, wrapper: {{type: info, key: cost}}}}"),
            &dir.path().join("run"),
            &[],
        );
        assert!(
            out.status.success(),
            "{id}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let dir = tempfile::tempdir().unwrap();
    let stderr = failed(&train(
        "{type: gymnasium, id: 'no_such_robots:Walker', wrapper: {type: none}}",
        &dir.path().join("run"),
        &[],
    ));
    assert!(
        stderr.contains("the env id `no_such_robots:Walker` names module `no_such_robots`, which is not importable"),
        "{stderr}"
    );
}

/// The transitions of `run`'s newest checkpoint, each as its fields' bits.
fn saved_transitions(run: &Path, obs_dim: usize, act_dim: usize) -> Vec<Vec<u64>> {
    let (saved, _) = aec_train::checkpoint::load_newest(run).unwrap();
    let mut replay = aec_core::ReplayBuffer::new(1_000_000, obs_dim, act_dim);
    saved.load_replay(&mut replay).unwrap();
    (0..replay.len())
        .map(|i| {
            let t = replay.get(i);
            let floats = t.obs.iter().chain(t.action).chain(t.next_obs);
            floats
                .chain([&t.reward, &t.cost])
                .map(|v| v.to_bits() as u64)
                .chain([t.terminated, t.truncated, t.episode_start].map(u64::from))
                .collect()
        })
        .collect()
}

#[test]
fn two_hopper_envs_fill_the_buffer_from_both_and_the_first_steps_as_one_env_does() {
    let dir = tempfile::tempdir().unwrap();
    let hopper = "{type: gymnasium, id: Hopper-v4, wrapper: {type: velocity}}";
    let random_run = |run: &Path, envs: usize| {
        // Every action random (warm-up to the end), so that both runs take
        // the same actions in the first env.
        let steps = 300 * envs;
        let out = train_command(
            hopper,
            run,
            &[
                &format!("train.envs={envs}"),
                &format!("train.steps={steps}"),
                &format!("train.warmup_steps={steps}"),
                "train.log_every=100",
                "train.eval_episodes=1",
            ],
        )
        .output()
        .unwrap();
        assert!(out.status.success(), "{}", crate::common::text(&out));
        saved_transitions(run, 11, 3)
    };
    let one = random_run(&dir.path().join("one"), 1);
    let two = random_run(&dir.path().join("two"), 2);
    assert_eq!(two.len(), 2 * one.len());
    // The buffer alternates the two envs' steps; the first env's are the
    // one-env run's, bit for bit, episode ends and restarts included.
    let first: Vec<&Vec<u64>> = two.iter().step_by(2).collect();
    let second: Vec<&Vec<u64>> = two.iter().skip(1).step_by(2).collect();
    assert_eq!(first, one.iter().collect::<Vec<_>>());
    assert_ne!(first, second);
    let ends = |steps: &[&Vec<u64>]| steps.iter().filter(|t| t[t.len() - 3] == 1).count();
    assert!(ends(&first) > 1, "Hopper's random episodes end early");
    assert!(ends(&second) > 1);
}

#[test]
fn processes_an_env_started_end_with_its_worker() {
    let dir = tempfile::tempdir().unwrap();
    let pids = dir.path().join("helpers.txt");
    let env = format!(
        "{{type: gymnasium, id: AecFaulty-v0, imports: [aec_faulty_envs], \
         kwargs: {{mode: none, helper_pids: '{}'}}, wrapper: {{type: info, key: cost}}}}",
        pids.display()
    );
    let out = train(&env, &dir.path().join("run"), &[]);
    assert!(out.status.success(), "{}", crate::common::text(&out));
    let helpers: Vec<i32> = std::fs::read_to_string(&pids)
        .unwrap()
        .lines()
        .map(|l| l.parse().unwrap())
        .collect();
    // The training, evaluation and probe envs each started one.
    assert!(helpers.len() >= 2, "{helpers:?}");
    for pid in helpers {
        // Gone, or a zombie (killed, not yet reaped by whoever adopted it).
        let state = std::fs::read_to_string(format!("/proc/{pid}/stat"))
            .ok()
            .and_then(|s| s.rsplit(") ").next().map(|rest| rest.chars().next()));
        assert!(
            matches!(state, None | Some(Some('Z'))),
            "the env's helper process {pid} outlived its worker (state {state:?})"
        );
    }
}
