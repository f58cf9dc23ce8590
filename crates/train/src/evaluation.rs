//! Deterministic evaluation of an agent: the episodes, and the fixed plan
//! every evaluation of a run follows.

use aec_core::metrics::names;
use aec_core::stats::{mean_std, Deviation};
use aec_core::{ActMode, Agent, Env, Error, Result};
use serde::Serialize;

use crate::metrics_log::MetricsLog;

/// Per-episode results of one evaluation.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Evaluation {
    pub returns: Vec<f64>,
    pub costs: Vec<f64>,
    /// Cost returns discounted with the agent's γ, comparable to a
    /// discounted limit.
    pub discounted_costs: Vec<f64>,
}

impl Evaluation {
    /// Mean discounted cost return.
    pub fn discounted_cost_mean(&self) -> f64 {
        mean_std(&self.discounted_costs, Deviation::Population).0
    }

    /// Logs the evaluation's means.
    pub(crate) fn record(&self, log: &mut MetricsLog) -> Result<()> {
        log.record(
            names::EVAL_RETURN,
            mean_std(&self.returns, Deviation::Population).0,
        )?;
        log.record(
            names::EVAL_COST,
            mean_std(&self.costs, Deviation::Population).0,
        )?;
        log.record(names::EVAL_DISCOUNTED_COST, self.discounted_cost_mean())
    }
}

/// Runs `episodes` episodes with the deterministic policy; episode `i` starts
/// from `reset(Some(seed + i))`, so every evaluation of a run sees the same
/// start states. An episode ends at termination or truncation, or after
/// `max_steps` steps for tasks without a time limit.
pub fn evaluate(
    agent: &mut dyn Agent,
    env: &mut dyn Env,
    episodes: usize,
    seed: u64,
    max_steps: usize,
) -> Result<Evaluation> {
    evaluate_policy(
        agent,
        env,
        episodes,
        seed,
        max_steps,
        ActMode::Deterministic,
    )
}

/// [`evaluate`] with the policy's actions chosen by `mode`: the
/// deterministic mode, or samples of the stochastic policy (what a
/// constraint on the training policy bounds).
pub fn evaluate_policy(
    agent: &mut dyn Agent,
    env: &mut dyn Env,
    episodes: usize,
    seed: u64,
    max_steps: usize,
    mode: ActMode,
) -> Result<Evaluation> {
    let gamma = agent.gamma();
    let mut result = Evaluation::default();
    for episode in 0..episodes {
        let mut obs = env.reset(Some(seed.wrapping_add(episode as u64)))?;
        let (mut ret, mut cost, mut discounted, mut discount) = (0.0, 0.0, 0.0, 1.0);
        for t in 0..max_steps {
            let action = agent.act(&obs, mode);
            let step = env.step(&action)?;
            if !(step.reward.is_finite() && step.cost.is_finite()) {
                return Err(Error::Env(format!(
                    "evaluation episode {episode}, step {t}: reward {} cost {}",
                    step.reward, step.cost
                )));
            }
            ret += step.reward;
            cost += step.cost;
            discounted += discount * step.cost;
            discount *= gamma;
            if step.terminated || step.truncated {
                break;
            }
            obs = step.obs;
        }
        result.returns.push(ret);
        result.costs.push(cost);
        result.discounted_costs.push(discounted);
    }
    Ok(result)
}

/// Seeds of evaluation episodes sit far from training resets.
pub(crate) const EVAL_SEED_OFFSET: u64 = 1_000_000;
/// Episode cap for evaluating tasks without a time limit.
pub(crate) const EVAL_MAX_STEPS: usize = 10_000;

/// The fixed settings of every evaluation in a run.
#[derive(Clone, Copy, Debug)]
pub(crate) struct EvalPlan {
    pub episodes: usize,
    pub seed: u64,
    pub max_steps: usize,
}

impl EvalPlan {
    pub fn run(&self, agent: &mut dyn Agent, env: &mut dyn Env) -> Result<Evaluation> {
        evaluate(agent, env, self.episodes, self.seed, self.max_steps)
    }
}
