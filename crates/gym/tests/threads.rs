//! Several threads of one process using the bridge at once, from the
//! process's first Python call. Threads making MuJoCo models at the same
//! moment once crashed the process (or hung it) while the interpreter and
//! MuJoCo were still loading; the bridge serialises its Python work, so each
//! thread's episode is exactly what it is alone. This file has one test so
//! that it is the first to touch Python in its process.

use aec_core::{CostLimit, CostWrapperConfig, Env};
use aec_gym::bridge::{CostSource, GymEnv, MakeSpec, Process};
use aec_plugin_costs::VelocityConfig;
use rand::SeedableRng;

/// Rewards and costs of 150 seeded random steps of `id`, from a fresh env.
fn rollout(kind: &'static str, id: &str, seed: u64) -> Vec<(f64, f64)> {
    let cost = match kind {
        "gymnasium" => CostSource::Wrapper(
            VelocityConfig::default()
                .build(&aec_core::BuildContext::default())
                .unwrap(),
        ),
        _ => CostSource::SafetyGymnasium(CostLimit::per_episode(25.0)),
    };
    let spec = MakeSpec {
        kind,
        id: id.into(),
        kwargs_json: "{}".into(),
        max_episode_steps: None,
        imports: Vec::new(),
        render: false,
        factory: None,
    };
    let mut env = GymEnv::make(&spec, cost, Process::InProcess).unwrap();
    env.reset(Some(seed)).unwrap();
    let mut rng = aec_core::rng::Rng::seed_from_u64(seed);
    (0..150)
        .map(|_| {
            let action = env.action_space().sample(&mut rng);
            let step = env.step(&action).unwrap();
            if step.terminated || step.truncated {
                env.reset(None).unwrap();
            }
            (step.reward, step.cost)
        })
        .collect()
}

#[test]
fn envs_made_and_stepped_in_several_threads_at_once_match_a_serial_run() {
    let tasks: [(&'static str, &str); 6] = [
        ("gymnasium", "Ant-v4"),
        ("gymnasium", "Hopper-v4"),
        ("gymnasium", "Ant-v4"),
        ("gymnasium", "Humanoid-v4"),
        ("safety_gymnasium", "SafetyPointGoal1-v0"),
        ("safety_gymnasium", "SafetyCarGoal1-v0"),
    ];
    let start = std::sync::Barrier::new(tasks.len());
    let parallel: Vec<_> = std::thread::scope(|scope| {
        let handles: Vec<_> = tasks
            .iter()
            .enumerate()
            .map(|(i, (kind, id))| {
                let start = &start;
                scope.spawn(move || {
                    start.wait();
                    rollout(kind, id, i as u64)
                })
            })
            .collect();
        handles.into_iter().map(|h| h.join().unwrap()).collect()
    });
    let serial: Vec<_> = tasks
        .iter()
        .enumerate()
        .map(|(i, (kind, id))| rollout(kind, id, i as u64))
        .collect();
    assert_eq!(parallel, serial);
}
