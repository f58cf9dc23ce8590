//! `aec bench [--quick] [--json]`: speed of the native tasks, replay
//! sampling and one update of SAC, AECSAC, TQC and AECTQC at the standard
//! sizes, each as the median of repeated timings with their min and max. Timings are for comparing builds on one machine in one
//! run, not absolute truths.

use std::time::Instant;

use aec_core::rng::{stream, Stream};
use aec_core::{
    Agent, AgentConfig, AgentSpec, BoxSpace, CostLimit, EnvConfig, LimitKind, Metrics,
    ReplayBuffer, Transition,
};
use aec_envs::{PointCircleConfig, PointGoalConfig, PointRunConfig};
use rand::Rng as _;
use serde::Serialize;

/// One measured figure.
#[derive(Debug, Serialize)]
pub struct Figure {
    pub name: String,
    pub unit: &'static str,
    pub threads: usize,
    pub median: f64,
    pub min: f64,
    pub max: f64,
    pub repetitions: usize,
}

fn figure(name: String, unit: &'static str, threads: usize, mut samples: Vec<f64>) -> Figure {
    samples.sort_by(|a, b| a.total_cmp(b));
    Figure {
        name,
        unit,
        threads,
        median: samples[samples.len() / 2],
        min: samples[0],
        max: samples[samples.len() - 1],
        repetitions: samples.len(),
    }
}

/// Runs every benchmark and prints the report.
pub fn run(quick: bool, json: bool) -> anyhow::Result<()> {
    let mut figures = Vec::new();
    let (env_steps, env_reps) = if quick { (5_000, 1) } else { (500_000, 5) };
    let envs: Vec<(&str, Box<dyn EnvConfig>)> = vec![
        ("point_run", Box::new(PointRunConfig::default())),
        ("point_circle", Box::new(PointCircleConfig::default())),
        ("point_goal", Box::new(PointGoalConfig::default())),
    ];
    for (name, config) in envs {
        let samples = (0..env_reps)
            .map(|_| env_steps_per_second(config.as_ref(), env_steps))
            .collect::<anyhow::Result<Vec<_>>>()?;
        figures.push(figure(format!("env {name}"), "steps/s", 1, samples));
    }

    let (capacity, sample_reps) = if quick { (10_000, 5) } else { (1_000_000, 500) };
    figures.push(figure(
        format!("replay sample 256 of {capacity}"),
        "us",
        1,
        replay_sample_micros(capacity, sample_reps),
    ));

    let update_reps = if quick { 2 } else { 30 };
    for (name, agent) in UPDATES {
        for threads in [1, 2] {
            tch::set_num_threads(threads as i32);
            let config: Box<dyn AgentConfig> = serde_yaml::from_str(agent)?;
            figures.push(figure(
                format!("{name} update (obs 17, act 6, batch 256)"),
                "ms",
                threads,
                update_millis(config.as_ref(), update_reps)?,
            ));
        }
    }
    tch::set_num_threads(1);

    if json {
        println!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({ "figures": figures }))?
        );
    } else {
        println!(
            "{:<64} {:>8} {:>12} {:>12} {:>12} {:>8}",
            "figure", "threads", "median", "min", "max", "unit"
        );
        for f in &figures {
            println!(
                "{:<64} {:>8} {:>12.2} {:>12.2} {:>12.2} {:>8}",
                f.name, f.threads, f.median, f.min, f.max, f.unit
            );
        }
    }
    Ok(())
}

/// Steps per second under a fixed cycle of pre-drawn random actions, so the
/// figure measures the task, not the random generator.
fn env_steps_per_second(config: &dyn EnvConfig, steps: usize) -> anyhow::Result<f64> {
    let mut env = config.build()?;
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

fn random_transitions(replay: &mut ReplayBuffer, count: usize) {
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
            episode_start: k % 1000 == 0,
        });
    }
}

fn replay_sample_micros(capacity: usize, reps: usize) -> Vec<f64> {
    let mut replay = ReplayBuffer::new(capacity, 17, 6);
    random_transitions(&mut replay, capacity);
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

/// The agents whose update is timed, at their defaults: actor [256, 256];
/// SAC critics 2 × [256, 256]; AECSAC adds 10 cost critics [256, 256]; TQC
/// critics 5 × 25 atoms × [512, 512, 512]; AECTQC adds as many quantile cost
/// critics. The constrained ones run AEC and the PID multiplier.
const UPDATES: [(&str, &str); 4] = [
    ("SAC, 2 critics [256, 256]", "{type: sac}"),
    ("AECSAC, + 10 cost critics", "{type: sac, cost_critic: {}}"),
    ("TQC, 5 x 25 [512, 512, 512]", "{type: tqc}"),
    (
        "AECTQC, + 5 x 25 cost critics",
        "{type: tqc, cost_critic: {ensemble: {type: quantile}}}",
    ),
];

/// Milliseconds per update on random transitions of Walker2d's sizes.
fn update_millis(config: &dyn AgentConfig, reps: usize) -> anyhow::Result<Vec<f64>> {
    tch::manual_seed(0);
    let spec = AgentSpec {
        observation_space: BoxSpace::uniform(17, -f32::INFINITY, f32::INFINITY),
        action_space: BoxSpace::uniform(6, -1.0, 1.0),
        cost_limit: Some(CostLimit {
            limit: 25.0,
            kind: LimitKind::PerEpisode,
        }),
        max_episode_steps: Some(1000),
        seed: 0,
    };
    let mut agent: Box<dyn Agent> = config.build(&spec)?;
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
