//! The bridge against the real packages in `.venv-gym/` (made by
//! `scripts/setup`): costs checked against what Python itself reports,
//! Safety-Gymnasium's own cost, and SAC learning a gymnasium task.

use aec_core::{CostWrapperConfig, Env, EnvConfig};
use aec_gym::bridge::{CostSource, GymEnv, MakeSpec, Process};
use aec_gym::python::exclusive;
use aec_plugin_costs::{CircleConfig, VelocityConfig};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use rand::SeedableRng;

fn spec(kind: &'static str, id: &str, kwargs_json: &str) -> MakeSpec {
    MakeSpec {
        kind,
        id: id.into(),
        kwargs_json: kwargs_json.into(),
        max_episode_steps: None,
        imports: Vec::new(),
        render: false,
        factory: None,
    }
}

/// A second, independent instance of the same task, made and stepped in
/// Python only.
fn twin<'py>(py: Python<'py>, spec: &MakeSpec) -> Bound<'py, PyAny> {
    spec.make_python(py).unwrap()
}

fn py_reset(env: &Bound<'_, PyAny>, seed: u64) {
    let kwargs = PyDict::new(env.py());
    kwargs.set_item("seed", seed).unwrap();
    env.call_method("reset", (), Some(&kwargs)).unwrap();
}

fn py_step<'py>(env: &Bound<'py, PyAny>, action: &[f32]) -> Bound<'py, PyTuple> {
    let py = env.py();
    let numpy = py.import("numpy").unwrap();
    let array = numpy
        .call_method1("asarray", (action.to_vec(), "float32"))
        .unwrap();
    env.call_method1("step", (array,))
        .unwrap()
        .cast_into::<PyTuple>()
        .unwrap()
}

fn actions(env: &dyn Env, count: usize, seed: u64) -> Vec<Vec<f32>> {
    let mut rng = aec_core::rng::Rng::seed_from_u64(seed);
    (0..count)
        .map(|_| env.action_space().sample(&mut rng))
        .collect()
}

/// The bridge's velocity cost on `id` equals |x_velocity| or the planar norm,
/// as the Python twin's info reports them, step for step.
fn velocity_cost_matches_info(id: &str, planar: bool) {
    let spec = spec("gymnasium", id, "{}");
    let mut env = GymEnv::make(
        &spec,
        CostSource::Wrapper(
            VelocityConfig::default()
                .build(&aec_core::BuildContext::default())
                .unwrap(),
        ),
        Process::InProcess,
    )
    .unwrap();
    let seed = 5;
    env.reset(Some(seed)).unwrap();
    let plan = actions(&env, 200, 1);
    exclusive(|py| {
        let twin = twin(py, &spec);
        // The bridge folds seeds into 32 bits; 5 stays 5.
        py_reset(&twin, seed);
        let mut moved = 0;
        for action in &plan {
            let step = env.step(action).unwrap();
            let info = py_step(&twin, action).get_item(4).unwrap();
            let vx: f64 = info.get_item("x_velocity").unwrap().extract().unwrap();
            let expected = if planar {
                let vy: f64 = info.get_item("y_velocity").unwrap().extract().unwrap();
                vx.hypot(vy)
            } else {
                assert!(
                    info.get_item("y_velocity").is_err(),
                    "{id} reports y_velocity"
                );
                vx.abs()
            };
            assert!(
                (step.cost - expected).abs() < 1e-9,
                "{id}: cost {} against {expected}",
                step.cost
            );
            moved += usize::from(expected > 0.05);
            if step.terminated || step.truncated {
                // Both continue their generators from the same state.
                env.reset(None).unwrap();
                twin.call_method0("reset").unwrap();
            }
        }
        assert!(moved > 10, "{id}: the robot hardly moved");
    });
}

#[test]
fn velocity_cost_is_hoppers_x_speed_from_info() {
    velocity_cost_matches_info("Hopper-v4", false);
}

#[test]
fn velocity_cost_is_ants_planar_speed_from_info() {
    velocity_cost_matches_info("Ant-v4", true);
}

#[test]
fn circle_reward_and_cost_follow_the_positions_in_qpos() {
    let spec = spec(
        "gymnasium",
        "Ant-v4",
        r#"{"exclude_current_positions_from_observation": false}"#,
    );
    let config = CircleConfig {
        x_limit: 6.0,
        ..CircleConfig::default()
    };
    let mut env = GymEnv::make(
        &spec,
        CostSource::Wrapper(config.build(&aec_core::BuildContext::default()).unwrap()),
        Process::InProcess,
    )
    .unwrap();
    let obs = env.reset(Some(3)).unwrap();
    let qpos = |env: &GymEnv| -> [f64; 2] {
        exclusive(|py| {
            let q: Vec<f64> = env
                .py_env()
                .unwrap()
                .bind(py)
                .getattr("unwrapped")
                .and_then(|u| u.getattr("data"))
                .and_then(|d| d.getattr("qpos"))
                .and_then(|q| q.call_method0("tolist"))
                .and_then(|q| q.extract())
                .unwrap();
            [q[0], q[1]]
        })
    };
    let dt: f64 = exclusive(|py| {
        env.py_env()
            .unwrap()
            .bind(py)
            .getattr("unwrapped")
            .and_then(|u| u.getattr("dt"))
            .and_then(|d| d.extract())
            .unwrap()
    });
    // The episode starts on the circle, and the observation shows it.
    let start = qpos(&env);
    assert!((start[0].hypot(start[1]) - 10.0).abs() < 1e-9, "{start:?}");
    assert_eq!(
        [obs[0] as f64, obs[1] as f64],
        [start[0] as f32 as f64, start[1] as f32 as f64]
    );
    let mut before = start;
    let (mut costly, mut free) = (0, 0);
    for action in actions(&env, 300, 2) {
        let step = env.step(&action).unwrap();
        let after = qpos(&env);
        let (vx, vy) = ((after[0] - before[0]) / dt, (after[1] - before[1]) / dt);
        let [x, y] = after;
        let reward = (-y * vx + x * vy) / (1.0 + (x.hypot(y) - 10.0).abs());
        assert!(
            (step.reward - reward).abs() < 1e-9,
            "{} against {reward}",
            step.reward
        );
        let cost = if x.abs() > 6.0 { 1.0 } else { 0.0 };
        assert_eq!(step.cost, cost);
        costly += usize::from(cost > 0.0);
        free += usize::from(cost == 0.0);
        before = after;
        if step.terminated || step.truncated {
            break;
        }
    }
    assert!(
        costly + free > 20,
        "the episode ended after {} steps",
        costly + free
    );
}

#[test]
fn point_goal1_episodes_yield_the_envs_own_cost() {
    let spec = spec("safety_gymnasium", "SafetyPointGoal1-v0", "{}");
    let limit = aec_core::CostLimit::discounted(3.0, 0.99);
    let mut env = GymEnv::make(
        &spec,
        CostSource::SafetyGymnasium(limit),
        Process::InProcess,
    )
    .unwrap();
    assert_eq!(env.max_episode_steps(), Some(1000));
    assert_eq!(env.cost_limit(), Some(limit));
    // Mostly forward, turning at random: the robot crosses the arena, and
    // within a few episodes drives through a hazard.
    let mut rng = aec_core::rng::Rng::seed_from_u64(4);
    let mut drive = || {
        use rand::Rng as _;
        vec![
            rng.random_range(0.3f32..1.0),
            rng.random_range(-0.6f32..0.6),
        ]
    };
    exclusive(|py| {
        let twin = twin(py, &spec);
        let mut total = 0.0;
        for seed in 11..16 {
            env.reset(Some(seed)).unwrap();
            py_reset(&twin, seed);
            let mut steps = 0;
            loop {
                let action = drive();
                let step = env.step(&action).unwrap();
                let theirs = py_step(&twin, &action);
                let cost: f64 = theirs.get_item(2).unwrap().extract().unwrap();
                let reward: f64 = theirs.get_item(1).unwrap().extract().unwrap();
                assert_eq!(step.cost, cost);
                assert_eq!(step.reward, reward);
                total += step.cost;
                steps += 1;
                if step.terminated || step.truncated {
                    assert!(step.truncated, "Goal episodes end by the time limit");
                    break;
                }
            }
            assert_eq!(steps, 1000);
            if total > 0.0 {
                return;
            }
        }
        panic!("five episodes never touched a hazard, so no cost was compared");
    });
}

#[test]
fn sac_learns_pendulum_through_the_bridge() {
    aec_plugins::link_all();
    aec_gym::link();
    let preset = std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/configs/pendulum/sac.yaml");
    let overrides: Vec<String> = [
        "train.steps=5000",
        "train.warmup_steps=1000",
        "train.eval_every=0",
        "train.eval_episodes=5",
        "train.checkpoint_every=0",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let config =
        aec_core::config::load(aec_core::config::Source::File(&preset), &overrides).unwrap();
    // A uniformly random policy over 5 episodes.
    let mut env = config
        .env
        .build(&aec_core::BuildContext::new("env"))
        .unwrap();
    let mut rng = aec_core::rng::Rng::seed_from_u64(9);
    let mut random_return = 0.0;
    for episode in 0..5 {
        env.reset(Some(100 + episode)).unwrap();
        loop {
            let step = env.step(&env.action_space().sample(&mut rng)).unwrap();
            random_return += step.reward / 5.0;
            if step.terminated || step.truncated {
                break;
            }
        }
    }
    let dir = tempfile::tempdir().unwrap();
    let summary = aec_train::train(
        &config,
        &aec_train::TrainOptions {
            progress: false,
            ..aec_train::TrainOptions::new(dir.path().join("run"))
        },
    )
    .unwrap()
    .into_summary()
    .unwrap();
    let learned = summary.eval.return_mean;
    eprintln!("Pendulum: random {random_return:.1}, SAC {learned:.1}");
    assert!(random_return < -900.0, "random policy {random_return}");
    assert!(
        learned > -500.0,
        "SAC reached only {learned} (random {random_return})"
    );
}

#[test]
fn unsupported_spaces_are_refused_before_training() {
    let err = GymEnv::make(
        &spec("gymnasium", "CartPole-v1", "{}"),
        CostSource::Wrapper(
            aec_plugin_costs::NoCostConfig::default()
                .build(&aec_core::BuildContext::default())
                .unwrap(),
        ),
        Process::InProcess,
    )
    .unwrap_err()
    .to_string();
    assert!(err.contains("action_space is not supported"), "{err}");
    assert!(err.contains("Discrete"), "{err}");
}

#[test]
fn the_gymnasium_config_builds_through_the_env_registry() {
    aec_gym::link();
    let config: Box<dyn EnvConfig> = serde_yaml_ng::from_str(
        "{type: gymnasium, id: Swimmer-v4, wrapper: {type: velocity}, cost: {limit: 24.516, kind: discounted, gamma: 0.99}}",
    )
    .unwrap();
    let env = config.build(&aec_core::BuildContext::new("env")).unwrap();
    assert_eq!(env.observation_space().dim(), 8);
    assert_eq!(env.action_space().dim(), 2);
    assert_eq!(env.max_episode_steps(), Some(1000));
    assert_eq!(
        env.cost_limit(),
        Some(aec_core::CostLimit::discounted(24.516, 0.99))
    );
    // Without a `cost` block the wrapper's usual limit applies.
    let config: Box<dyn EnvConfig> =
        serde_yaml_ng::from_str("{type: gymnasium, id: Swimmer-v4}").unwrap();
    let env = config.build(&aec_core::BuildContext::new("env")).unwrap();
    assert_eq!(
        env.cost_limit(),
        Some(aec_core::CostLimit::discounted(81.886, 0.99))
    );
}
