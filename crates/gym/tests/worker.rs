//! Env workers against the real packages in `.venv-gym/`: the same steps
//! as the in-process bridge, and every way a worker can fail (an
//! exception, a segfault, `kill -9`, an interpreter without gymnasium)
//! reported with what happened, never a crash of this process.

use std::path::PathBuf;

use aec_core::{CostWrapperConfig, Env, Error};
use aec_gym::bridge::{CostSource, GymEnv, MakeSpec, Process};
use aec_gym::worker::{interpreter, Interpreter};
use aec_plugin_costs::VelocityConfig;
use rand::SeedableRng;

fn spec(kind: &'static str, id: &str, kwargs_json: &str, imports: &[&str]) -> MakeSpec {
    MakeSpec {
        kind,
        id: id.into(),
        kwargs_json: kwargs_json.into(),
        max_episode_steps: None,
        imports: imports.iter().map(|s| s.to_string()).collect(),
        render: false,
        factory: None,
    }
}

fn worker(restart_on_crash: usize) -> Process {
    Process::Worker {
        interpreter: interpreter(None).unwrap(),
        restart_on_crash,
    }
}

fn velocity() -> CostSource {
    CostSource::Wrapper(
        VelocityConfig::default()
            .build(&aec_core::BuildContext::default())
            .unwrap(),
    )
}

/// The faulty test envs of tests/python/aec_faulty_envs.py, importable by
/// the worker (which inherits this process's environment).
fn faulty(mode: &str, fail_at: usize, once_file: Option<&std::path::Path>) -> MakeSpec {
    std::env::set_var(
        "PYTHONPATH",
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/python"),
    );
    let once = once_file.map_or("null".to_string(), |p| format!("\"{}\"", p.display()));
    spec(
        "gymnasium",
        "AecFaulty-v0",
        &format!("{{\"mode\": \"{mode}\", \"fail_at\": {fail_at}, \"once_file\": {once}}}"),
        &["aec_faulty_envs"],
    )
}

fn info_cost() -> CostSource {
    let config: Box<dyn CostWrapperConfig> =
        serde_yaml_ng::from_str("{type: info, key: cost}").unwrap();
    CostSource::Wrapper(config.build(&aec_core::BuildContext::default()).unwrap())
}

/// `count` steps with seeded random actions, resetting (unseeded) at
/// episode ends: every value of every step.
fn roll(env: &mut GymEnv, count: usize) -> Vec<aec_core::Step> {
    let mut rng = aec_core::rng::Rng::seed_from_u64(3);
    let mut steps = vec![aec_core::Step {
        obs: env.reset(Some(11)).unwrap(),
        reward: 0.0,
        cost: 0.0,
        terminated: false,
        truncated: false,
    }];
    for _ in 0..count {
        let action = env.action_space().sample(&mut rng);
        let step = env.step(&action).unwrap();
        if step.terminated || step.truncated {
            env.reset(None).unwrap();
        }
        steps.push(step);
    }
    steps
}

#[test]
fn a_worker_steps_exactly_as_the_in_process_bridge() {
    for (spec, cost) in [
        (
            spec("gymnasium", "Hopper-v4", "{}", &[]),
            velocity as fn() -> CostSource,
        ),
        (
            spec("safety_gymnasium", "SafetyPointGoal1-v0", "{}", &[]),
            || CostSource::SafetyGymnasium(aec_core::CostLimit::per_episode(25.0)),
        ),
    ] {
        let mut in_process = GymEnv::make(&spec, cost(), Process::InProcess).unwrap();
        let mut in_worker = GymEnv::make(&spec, cost(), worker(0)).unwrap();
        assert!(in_worker.worker_pid().is_some() && in_process.worker_pid().is_none());
        assert_eq!(
            in_process.observation_space(),
            in_worker.observation_space()
        );
        assert_eq!(in_process.action_space(), in_worker.action_space());
        assert_eq!(
            in_process.max_episode_steps(),
            in_worker.max_episode_steps()
        );
        let a = roll(&mut in_process, 300);
        let b = roll(&mut in_worker, 300);
        assert_eq!(a, b, "{}", spec.id);
        // Hopper's velocity cost is positive whenever it moves; PointGoal1's
        // hazards are rarely met by random actions, so only its rewards
        // (the distance to the goal gained) are checked to vary.
        let varied = |f: fn(&aec_core::Step) -> f64| a.iter().map(f).any(|v| v != 0.0);
        assert!(varied(|s| s.reward), "{}: every reward was 0", spec.id);
        assert!(
            spec.kind == "safety_gymnasium" || varied(|s| s.cost),
            "{}: every cost was 0",
            spec.id
        );
    }
}

fn step_until_error(env: &mut GymEnv, steps: usize) -> Error {
    env.reset(Some(0)).unwrap();
    for _ in 0..steps {
        if let Err(e) = env.step(&[0.5, 0.5]) {
            return e;
        }
    }
    panic!("no error in {steps} steps");
}

#[test]
fn an_exception_a_segfault_and_an_exit_are_errors_naming_the_env_and_the_step() {
    for (mode, expected) in [
        ("raise", "the simulator diverged at step 7"),
        ("segfault", "was killed by signal 11 (SIGSEGV)"),
        ("exit", "exited with status 3"),
    ] {
        let mut env = GymEnv::make(&faulty(mode, 7, None), info_cost(), worker(0)).unwrap();
        let message = step_until_error(&mut env, 20).to_string();
        assert!(message.contains("gymnasium `AecFaulty-v0`"), "{message}");
        assert!(message.contains("after 6 steps of this env"), "{message}");
        assert!(message.contains(expected), "{mode}: {message}");
        assert_eq!(env.restarts(), None);
    }
}

#[test]
fn a_killed_worker_is_reported_with_its_signal_and_its_last_stderr() {
    let mut env = GymEnv::make(
        &spec("gymnasium", "Hopper-v4", "{}", &[]),
        velocity(),
        worker(0),
    )
    .unwrap();
    env.reset(Some(0)).unwrap();
    env.step(&[0.0; 3]).unwrap();
    let pid = env.worker_pid().unwrap();
    let killed = std::process::Command::new("kill")
        .args(["-9", &pid.to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let message = env.step(&[0.0; 3]).unwrap_err().to_string();
    assert!(message.contains(&format!("pid {pid}")), "{message}");
    assert!(
        message.contains("was killed by signal 9 (SIGKILL)"),
        "{message}"
    );
    assert!(message.contains("after 1 steps of this env"), "{message}");
    // The dead worker stays dead: later calls fail the same way.
    assert!(env.reset(None).is_err());
}

#[test]
fn a_restarted_worker_ends_the_episode_and_resets_seeded() {
    let dir = tempfile::tempdir().unwrap();
    let once = dir.path().join("crashed");
    let mut env =
        GymEnv::make(&faulty("segfault", 5, Some(&once)), info_cost(), worker(1)).unwrap();
    assert_eq!(env.restarts(), Some(0));
    let first = env.worker_pid().unwrap();
    let error = step_until_error(&mut env, 20);
    let Error::EpisodeInterrupted(message) = &error else {
        panic!("expected the episode to be interrupted: {error}");
    };
    assert!(message.contains("SIGSEGV"), "{message}");
    assert!(once.exists());
    assert_ne!(env.worker_pid().unwrap(), first, "a new worker");
    assert_eq!(env.restarts(), Some(1));
    // The replacement is ready: a reset and a whole episode of 100 steps.
    assert_eq!(env.reset(None).unwrap(), vec![0.0; 3]);
    for t in 1..=100 {
        let step = env.step(&[0.5, 0.5]).unwrap();
        assert_eq!(step.truncated, t == 100);
    }
}

#[test]
fn a_restart_budget_that_runs_out_stops_with_the_error() {
    // Without a once-file the env fails at step 3 of every episode.
    let mut env = GymEnv::make(&faulty("raise", 3, None), info_cost(), worker(1)).unwrap();
    assert!(matches!(
        step_until_error(&mut env, 10),
        Error::EpisodeInterrupted(_)
    ));
    let error = step_until_error(&mut env, 10);
    assert!(matches!(error, Error::Env(_)), "{error}");
    assert!(
        error.to_string().contains("the simulator diverged"),
        "{error}"
    );
}

#[test]
fn an_interpreter_that_is_not_there_or_has_no_gymnasium_is_named() {
    let missing = Process::Worker {
        interpreter: Interpreter {
            path: "/nonexistent/bin/python".into(),
            origin: "env.python".into(),
        },
        restart_on_crash: 0,
    };
    let spec = spec("gymnasium", "Hopper-v4", "{}", &[]);
    let message = GymEnv::make(&spec, velocity(), missing)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains("env.python `/nonexistent/bin/python` cannot be started"),
        "{message}"
    );
    assert!(message.contains("scripts/setup"), "{message}");

    // Debian's own Python has no gymnasium (nor, usually, numpy).
    let bare = Process::Worker {
        interpreter: Interpreter {
            path: "/usr/bin/python3.11".into(),
            origin: "env.python".into(),
        },
        restart_on_crash: 0,
    };
    let message = GymEnv::make(&spec, velocity(), bare)
        .unwrap_err()
        .to_string();
    assert!(
        message.contains(
            "making gymnasium `Hopper-v4` in a worker (env.python `/usr/bin/python3.11`)"
        ),
        "{message}"
    );
    assert!(message.contains("ModuleNotFoundError"), "{message}");
    assert!(
        message.contains("names a Python with gymnasium"),
        "{message}"
    );
}
