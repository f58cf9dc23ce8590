//! `summary.json`: what a finished run reports.

use aec_core::stats::{mean_std, Deviation};
use serde::Serialize;

use crate::evaluation::Evaluation;

/// `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub steps: u64,
    pub wall_s: f64,
    pub steps_per_s: f64,
    pub eval: EvalSummary,
    /// The same evaluation of the stochastic (training) policy.
    pub stochastic_eval: EvalSummary,
    /// The task's limit as configured and as a discounted bound.
    pub cost_limit: Option<LimitSummary>,
    /// The process's peak resident memory, in MB (Linux only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_resident_mb: Option<f64>,
}

/// An evaluation's means and (population) standard deviations over its
/// episodes.
#[derive(Clone, Debug, Serialize)]
pub struct EvalSummary {
    pub return_mean: f64,
    pub return_std: f64,
    pub cost_mean: f64,
    pub cost_std: f64,
    pub discounted_cost_mean: f64,
    pub episodes: usize,
}

/// The cost limit in `summary.json`: the configured block, the measure a
/// constrained agent bounds and the limit on it, and whether the final
/// evaluation of the stochastic policy met the limit.
#[derive(Clone, Debug, Serialize)]
pub struct LimitSummary {
    pub limit: f64,
    pub kind: aec_core::LimitKind,
    /// A discounted limit's discount.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub gamma: Option<f64>,
    /// What β follows, in words; absent for an unconstrained agent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub measure: Option<String>,
    /// The limit on that measure (`constraint/limit`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub bound: Option<f64>,
    /// Whether the final evaluation's stochastic policy kept the limit: its
    /// mean cost per episode for a per-episode budget, its mean discounted
    /// cost return for a discounted limit. Set at the end of the run.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub met: Option<bool>,
}

impl LimitSummary {
    /// The summary of `limit` for an agent that bounds `constraint`.
    pub fn new(limit: &aec_core::CostLimit, constraint: Option<&aec_core::ConstraintInfo>) -> Self {
        LimitSummary {
            limit: limit.limit,
            kind: limit.kind,
            gamma: limit.discount(),
            measure: constraint.map(|c| c.measure.clone()),
            bound: constraint.map(|c| c.bound),
            met: None,
        }
    }

    /// Whether `stochastic` kept the limit, by its kind.
    pub fn met_by(&self, stochastic: &EvalSummary) -> bool {
        let measured = match self.kind {
            aec_core::LimitKind::PerEpisode => stochastic.cost_mean,
            aec_core::LimitKind::Discounted => stochastic.discounted_cost_mean,
        };
        measured <= self.limit
    }
}

impl EvalSummary {
    /// Means and standard deviations of `e`.
    pub fn from(e: &Evaluation) -> Self {
        let (return_mean, return_std) = mean_std(&e.returns, Deviation::Population);
        let (cost_mean, cost_std) = mean_std(&e.costs, Deviation::Population);
        EvalSummary {
            return_mean,
            return_std,
            cost_mean,
            cost_std,
            discounted_cost_mean: e.discounted_cost_mean(),
            episodes: e.returns.len(),
        }
    }
}
