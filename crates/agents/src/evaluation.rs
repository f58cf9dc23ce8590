//! Deterministic evaluation of an agent.

use aec_core::{ActMode, Agent, Env, Error, Result};
use serde::Serialize;

/// Per-episode results of one evaluation.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Evaluation {
    pub returns: Vec<f64>,
    pub costs: Vec<f64>,
    /// Cost returns discounted with the agent's γ, comparable to a
    /// discounted limit.
    pub discounted_costs: Vec<f64>,
}

/// Mean and (population) standard deviation.
pub fn mean_std(values: &[f64]) -> (f64, f64) {
    if values.is_empty() {
        return (f64::NAN, f64::NAN);
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    (mean, var.sqrt())
}

impl Evaluation {
    /// Mean and standard deviation of the episode returns.
    pub fn returns(&self) -> (f64, f64) {
        mean_std(&self.returns)
    }

    /// Mean and standard deviation of the episode costs.
    pub fn costs(&self) -> (f64, f64) {
        mean_std(&self.costs)
    }

    /// Mean discounted cost return.
    pub fn discounted_cost_mean(&self) -> f64 {
        mean_std(&self.discounted_costs).0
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
    let gamma = agent.gamma();
    let mut result = Evaluation::default();
    for episode in 0..episodes {
        let mut obs = env.reset(Some(seed.wrapping_add(episode as u64)))?;
        let (mut ret, mut cost, mut discounted, mut discount) = (0.0, 0.0, 0.0, 1.0);
        for t in 0..max_steps {
            let action = agent.act(&obs, ActMode::Deterministic);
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_std_matches_a_hand_computation() {
        let (m, s) = mean_std(&[1.0, 2.0, 3.0, 6.0]);
        assert!((m - 3.0).abs() < 1e-12);
        // deviations -2, -1, 0, 3 → variance 14/4
        assert!((s - (14.0f64 / 4.0).sqrt()).abs() < 1e-12);
    }
}
