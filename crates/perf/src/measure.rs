//! The measurements behind the figures: native env steps, replay
//! sampling, matmul peaks, the gymnasium bridge against a Python loop,
//! checkpoint I/O, and one agent update at the standard sizes.

use std::time::Instant;

use aec_core::rng::{stream, Stream};
use aec_core::{
    Agent, AgentConfig, AgentSpec, BoxSpace, BuildContext, CostLimit, EnvConfig, Metrics,
    Precision, ReplayBuffer, Transition,
};
use rand::Rng as _;
use tch::{Device, Kind, Tensor};

use crate::report::{figure, value, Figure};

/// Steps per second under a fixed cycle of pre-drawn random actions, so the
/// figure measures the task, not the random generator.
pub(crate) fn env_steps_per_second(config: &dyn EnvConfig, steps: usize) -> anyhow::Result<f64> {
    let mut env = config.build(&BuildContext::new("env"))?;
    let mut rng = stream(0, Stream::Exploration);
    let actions: Vec<Vec<f32>> = (0..1024)
        .map(|_| env.action_space().sample(&mut rng))
        .collect();
    env.reset(Some(0))?;
    let started = Instant::now();
    for t in 0..steps {
        let step = env.step(&actions[t % actions.len()])?;
        if step.terminated || step.truncated {
            env.reset(None)?;
        }
    }
    Ok(steps as f64 / started.elapsed().as_secs_f64())
}

pub(crate) fn random_transitions(replay: &mut ReplayBuffer, count: usize) {
    let mut rng = stream(0, Stream::Sampling);
    let (o, a) = (replay.obs_dim(), replay.act_dim());
    let mut row = |n: usize| -> Vec<f32> { (0..n).map(|_| rng.random_range(-1.0..1.0)).collect() };
    for k in 0..count {
        let (obs, next, act) = (row(o), row(o), row(a));
        replay.push(&Transition {
            obs: &obs,
            action: &act,
            reward: obs[0],
            cost: next[0].abs(),
            next_obs: &next,
            terminated: k % 1000 == 999,
            truncated: false,
            episode_start: k.is_multiple_of(1000),
        });
    }
}

pub(crate) fn replay_sample_micros(replay: &mut ReplayBuffer, reps: usize) -> Vec<f64> {
    let mut rng = stream(1, Stream::Sampling);
    (0..reps)
        .map(|_| {
            let started = Instant::now();
            let batch = replay.sample(256, &mut rng);
            let elapsed = started.elapsed().as_secs_f64() * 1e6;
            drop(batch);
            elapsed
        })
        .collect()
}

/// GFLOP/s of an `n`³ matmul in `kind`.
pub(crate) fn matmul_gflops(n: i64, reps: usize, kind: Kind) -> Vec<f64> {
    let a = Tensor::randn([n, n], (Kind::Float, Device::Cpu)).to_kind(kind);
    let b = Tensor::randn([n, n], (Kind::Float, Device::Cpu)).to_kind(kind);
    let flop = 2.0 * (n * n * n) as f64;
    crate::ablations::millis(reps, || {
        let _ = a.matmul(&b);
    })
    .into_iter()
    .map(|ms| flop / (ms / 1e3) / 1e9)
    .collect()
}

/// Steps/s of gymnasium's Hopper-v4 in a plain Python loop, through the
/// bridge in this process and through an env worker, and the ratios of
/// their times; nothing when the gymnasium venv is missing or fails (the
/// bench then says why on stderr).
pub(crate) fn bridge_figures(steps: usize, reps: usize) -> Vec<Figure> {
    let cost = aec_plugin_costs::VelocityConfig::default();
    let runs: Result<Vec<_>, _> = (0..reps)
        .map(|_| aec_gym::overhead::measure("Hopper-v4", &cost, steps))
        .collect();
    match runs {
        Ok(runs) => {
            let rate = |s: f64| steps as f64 / s;
            let rates = |name: &str, of: fn(&aec_gym::overhead::Overhead) -> f64| {
                figure(
                    format!("gymnasium Hopper-v4: {name}"),
                    "steps/s",
                    1,
                    runs.iter().map(|r| rate(of(r))).collect(),
                )
            };
            let ratio = |name: &str, of: fn(&aec_gym::overhead::Overhead) -> f64| {
                figure(name.into(), "ratio", 1, runs.iter().map(of).collect())
            };
            vec![
                rates("Python step loop", |r| r.python_s),
                rates("through the bridge in process", |r| r.in_process_s),
                rates("through an env worker", |r| r.worker_s),
                ratio(
                    "gymnasium bridge in process: time / Python loop time",
                    |r| r.in_process_ratio(),
                ),
                ratio("gymnasium env worker: time / in-process bridge time", |r| {
                    r.worker_ratio()
                }),
            ]
        }
        Err(e) => {
            eprintln!("bench: skipping the gymnasium bridge: {e}");
            Vec::new()
        }
    }
}

/// Size, write time and verify-and-read time of a whole checkpoint: an
/// AECSAC agent of the standard sizes and `replay` (full), written to the
/// system's temporary folder with every file synced.
pub(crate) fn checkpoint_figures(replay: &ReplayBuffer) -> anyhow::Result<Vec<Figure>> {
    use aec_train::{checkpoint, Cursor};
    let config: Box<dyn AgentConfig> = serde_yaml_ng::from_str("{type: sac, cost_critic: {}}")?;
    let agent = config.build(&BuildContext::new("agent"), &walker_sized_spec())?;
    let state = aec_core::Stateful::state(agent.as_ref())?;
    let mut cursor = Cursor::new(0, 1);
    cursor.step = replay.len() as u64;
    cursor.envs[0].obs = vec![0.0; replay.obs_dim()];
    let trainer = checkpoint::TrainerState {
        cursor,
        envs: vec![None],
        log: Default::default(),
        wall_s: 0.0,
    };
    let dir = tempfile::tempdir()?;
    let started = Instant::now();
    let path = checkpoint::write(dir.path(), "", &trainer, &state, replay, 1)?;
    let write_s = started.elapsed().as_secs_f64();
    let bytes: u64 = std::fs::read_dir(&path)?
        .map(|e| Ok(e?.metadata()?.len()))
        .collect::<std::io::Result<Vec<u64>>>()?
        .iter()
        .sum();
    let started = Instant::now();
    let (loaded, _) = checkpoint::load_newest(dir.path())?;
    let mut back = ReplayBuffer::new(replay.capacity(), replay.obs_dim(), replay.act_dim());
    loaded.load_replay(&mut back)?;
    let read_s = started.elapsed().as_secs_f64();
    let what = format!("checkpoint, AECSAC + replay of {}", replay.len());
    Ok(vec![
        value(format!("{what}: size"), "MB", bytes as f64 * 1e-6),
        value(format!("{what}: write + fsync"), "s", write_s),
        value(format!("{what}: verify + read"), "s", read_s),
    ])
}

pub(crate) fn walker_sized_spec() -> AgentSpec {
    AgentSpec {
        observation_space: BoxSpace::uniform(17, -f32::INFINITY, f32::INFINITY),
        action_space: BoxSpace::uniform(6, -1.0, 1.0),
        // A discounted limit, so that the constraint head estimates Ĵc at
        // start states (FCB), the paper's and the costlier path.
        cost_limit: Some(CostLimit::discounted(25.0, 0.99)),
        max_episode_steps: Some(1000),
        seed: 0,
        precision: aec_core::Precision::Fp32,
        train_steps: 100_000,
        envs: 1,
    }
}

/// Milliseconds per update in `precision` on random transitions of
/// Walker2d's sizes.
pub(crate) fn update_millis(
    config: &dyn AgentConfig,
    precision: Precision,
    reps: usize,
) -> anyhow::Result<Vec<f64>> {
    tch::manual_seed(0);
    let spec = AgentSpec {
        precision,
        ..walker_sized_spec()
    };
    let mut agent: Box<dyn Agent> = config.build(&BuildContext::new("agent"), &spec)?;
    let mut replay = ReplayBuffer::new(10_000, 17, 6);
    random_transitions(&mut replay, 10_000);
    let mut metrics = Metrics::new();
    for _ in 0..3 {
        agent.update(&mut replay, &mut metrics)?;
    }
    (0..reps)
        .map(|_| {
            let started = Instant::now();
            agent.update(&mut replay, &mut metrics)?;
            Ok(started.elapsed().as_secs_f64() * 1e3)
        })
        .collect()
}
