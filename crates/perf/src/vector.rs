//! `aec bench --vector-envs`: steps/s of `N` copies of a task stepped as one
//! [`VectorEnv`], with random actions: the native `point_goal` stepped in a
//! loop in this thread, and gymnasium's Hopper-v4 in `N` worker processes
//! stepped in parallel. `bench/vector/run` sets these beside gymnasium's
//! `AsyncVectorEnv` and Stable-Baselines3's `SubprocVecEnv` at the same `N`.

use std::path::Path;
use std::time::Instant;

use aec_core::rng::{stream, Stream};
use aec_core::{BuildContext, EnvConfig, VectorEnv};

use crate::report::{figure, Figure};

/// The numbers of envs measured.
pub const ENV_COUNTS: [usize; 4] = [1, 2, 4, 8];

/// Steps/s summed over the envs, for each of `counts` (by default
/// [`ENV_COUNTS`]): `steps` vector steps of native `point_goal` and
/// `hopper_steps` of Hopper-v4 (workers running `python`, or the gym
/// venv's), `reps` times each.
pub fn figures(
    python: Option<&Path>,
    counts: &[usize],
    steps: usize,
    hopper_steps: usize,
    reps: usize,
) -> anyhow::Result<Vec<Figure>> {
    let native: Box<dyn EnvConfig> = Box::new(aec_envs::PointGoalConfig::default());
    let python_key = python
        .map(|p| {
            format!(
                ", python: {}",
                serde_json::to_string(&p.display().to_string()).unwrap()
            )
        })
        .unwrap_or_default();
    let hopper: Box<dyn EnvConfig> = serde_yaml_ng::from_str(&format!(
        "{{type: gymnasium, id: Hopper-v4, wrapper: {{type: velocity}}{python_key}}}"
    ))?;
    let mut out = Vec::new();
    for (name, config, steps) in [
        ("point_goal (native, one thread)", &native, steps),
        ("Hopper-v4 (one worker each)", &hopper, hopper_steps),
    ] {
        for &n in counts {
            let samples = (0..reps)
                .map(|_| steps_per_second(config.as_ref(), n, steps))
                .collect::<anyhow::Result<Vec<_>>>()?;
            out.push(figure(
                format!("vector env {name}, N = {n}"),
                "steps/s",
                1,
                samples,
            ));
        }
    }
    Ok(out)
}

/// Env steps per second (summed over `n` envs) of `vector_steps` random
/// vector steps, each env resetting when its episode ends (the envs whose
/// episodes ended in one vector step together, as the training loop does).
fn steps_per_second(config: &dyn EnvConfig, n: usize, vector_steps: usize) -> anyhow::Result<f64> {
    let envs = (0..n)
        .map(|_| config.build(&BuildContext::new("env")))
        .collect::<aec_core::Result<Vec<_>>>()?;
    let mut vector = VectorEnv::new(envs);
    let space = vector.first().action_space().clone();
    let mut rng = stream(0, Stream::Exploration);
    let actions: Vec<Vec<Vec<f32>>> = (0..256)
        .map(|_| (0..n).map(|_| space.sample(&mut rng)).collect())
        .collect();
    for i in 0..n {
        vector.env_mut(i).reset(Some(i as u64))?;
    }
    let started = Instant::now();
    for t in 0..vector_steps {
        let results = vector.step(&actions[t % actions.len()]);
        let mut ended = Vec::new();
        for (i, result) in results.into_iter().enumerate() {
            let step = result?;
            if step.terminated || step.truncated {
                ended.push(i);
            }
        }
        for first in vector.reset_each(&ended) {
            first?;
        }
    }
    Ok((vector_steps * n) as f64 / started.elapsed().as_secs_f64())
}
