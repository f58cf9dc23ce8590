//! What the bridge adds to a gymnasium step: the same number of random steps
//! of one task, timed in a plain Python loop and through [`PyEnv`], in the
//! same embedded interpreter.

use std::time::Instant;

use aec_core::{CostWrapperConfig, Env, Result};
use pyo3::prelude::*;
use rand::{Rng as _, SeedableRng};

use crate::bridge::{CostSource, MakeSpec, PyEnv};
use crate::python::{env_error, shim};

/// Seconds for `steps` steps, both ways.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Overhead {
    /// Stepping in Python alone.
    pub python_s: f64,
    /// Stepping through the bridge.
    pub bridge_s: f64,
}

impl Overhead {
    /// Bridge time over Python time: 1.15 means 15% slower.
    pub fn ratio(&self) -> f64 {
        self.bridge_s / self.python_s
    }
}

/// Times `steps` random steps of gymnasium's `id` (with `cost`) in Python
/// and through the bridge.
pub fn measure(id: &str, cost: &dyn CostWrapperConfig, steps: usize) -> Result<Overhead> {
    let spec = MakeSpec {
        kind: "gymnasium",
        id: id.to_string(),
        kwargs_json: "{}".into(),
        max_episode_steps: None,
        imports: Vec::new(),
        render: false,
    };
    let python = PyEnv::make(
        &spec,
        CostSource::Wrapper(cost.build(&aec_core::BuildContext::new("env.wrapper"))?),
    )?;
    let python_s = crate::python::exclusive(|py| -> Result<f64> {
        shim(py)?
            .call_method1("raw_step_loop", (python.py_env().bind(py), steps, 0u64))
            .and_then(|v| v.extract())
            .map_err(|e| env_error(py, "the Python step loop", &e))
    })?;

    let mut bridged = PyEnv::make(
        &spec,
        CostSource::Wrapper(cost.build(&aec_core::BuildContext::new("env.wrapper"))?),
    )?;
    let space = bridged.action_space().clone();
    let mut rng = aec_core::rng::Rng::seed_from_u64(0);
    let actions: Vec<Vec<f32>> = (0..steps).map(|_| space.sample(&mut rng)).collect();
    bridged.reset(Some(rng.random()))?;
    let started = Instant::now();
    for action in &actions {
        let step = bridged.step(action)?;
        if step.terminated || step.truncated {
            bridged.reset(None)?;
        }
    }
    Ok(Overhead {
        python_s,
        bridge_s: started.elapsed().as_secs_f64(),
    })
}
