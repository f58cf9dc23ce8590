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

/// The cost limit in `summary.json`: the configured value and kind, and its
/// discounted equivalent under the agent's γ.
#[derive(Clone, Debug, Serialize)]
pub struct LimitSummary {
    pub limit: f64,
    pub kind: aec_core::LimitKind,
    pub discounted: f64,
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
