//! Every native task is a deterministic function of its seed and actions.

use aec_core::{Env, EnvConfig};
use aec_envs::{PointCircleConfig, PointGoalConfig, PointRunConfig};

fn configs() -> Vec<(&'static str, Box<dyn EnvConfig>)> {
    vec![
        ("point_run", Box::new(PointRunConfig::default())),
        ("point_circle", Box::new(PointCircleConfig::default())),
        ("point_goal", Box::new(PointGoalConfig::default())),
    ]
}

/// Rolls out a fixed action pattern over several episodes, recording
/// everything the env returns.
fn rollout(env: &mut dyn Env, seed: u64) -> Vec<(Vec<f32>, f64, f64, bool, bool)> {
    let mut trace = Vec::new();
    let mut obs = env.reset(Some(seed)).unwrap();
    trace.push((obs.clone(), 0.0, 0.0, false, false));
    for t in 0..700 {
        let angle = t as f32 * 0.37;
        let step = env.step(&[angle.cos(), angle.sin() * 0.8]).unwrap();
        let done = step.terminated || step.truncated;
        trace.push((
            step.obs.clone(),
            step.reward,
            step.cost,
            step.terminated,
            step.truncated,
        ));
        obs = if done {
            env.reset(None).unwrap()
        } else {
            step.obs
        };
        trace.push((obs.clone(), 0.0, 0.0, false, false));
    }
    trace
}

#[test]
fn the_same_seed_gives_the_same_trajectory_and_another_seed_a_different_one() {
    for (name, config) in configs() {
        let a = rollout(
            config
                .build(&aec_core::BuildContext::default())
                .unwrap()
                .as_mut(),
            42,
        );
        let b = rollout(
            config
                .build(&aec_core::BuildContext::default())
                .unwrap()
                .as_mut(),
            42,
        );
        let c = rollout(
            config
                .build(&aec_core::BuildContext::default())
                .unwrap()
                .as_mut(),
            43,
        );
        assert_eq!(a, b, "{name} is not deterministic under a seed");
        assert_ne!(a, c, "{name} ignores its seed");
    }
}

#[test]
fn episodes_are_truncated_at_the_time_limit_and_never_terminated() {
    for (name, config) in configs() {
        let mut env = config.build(&aec_core::BuildContext::default()).unwrap();
        let limit = env.max_episode_steps().unwrap();
        env.reset(Some(0)).unwrap();
        for t in 1..=limit {
            let step = env.step(&[0.3, -0.2]).unwrap();
            assert!(!step.terminated, "{name} terminated");
            assert_eq!(step.truncated, t == limit, "{name} at step {t}");
            assert_eq!(step.obs.len(), env.observation_space().dim());
        }
    }
}

#[test]
fn a_wrong_action_width_is_an_error_naming_the_task() {
    for (name, config) in configs() {
        let mut env = config.build(&aec_core::BuildContext::default()).unwrap();
        env.reset(Some(0)).unwrap();
        let err = env.step(&[0.0, 0.0, 0.0]).unwrap_err().to_string();
        assert!(err.contains(name) && err.contains('3'), "{err}");
    }
}
