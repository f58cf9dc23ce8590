//! The final evaluation of several runs (seeds of one preset, usually)
//! with the mean and sample standard deviation across them, as the paper's
//! tables report (`aec summarize`).

use std::path::{Path, PathBuf};

use aec_train::Summary;
use serde::Serialize;

use super::stats::mean_std;

/// One run of the report.
#[derive(Debug, Serialize)]
pub struct Row {
    /// The run's folder.
    pub run: String,
    /// Steps trained.
    pub steps: u64,
    /// The deterministic policy's mean return.
    pub eval_return: f64,
    /// Its mean cost per episode.
    pub eval_cost: f64,
    /// Its mean discounted cost return.
    pub eval_discounted_cost: f64,
    /// The stochastic policy's mean return (absent in summaries older than
    /// the stochastic evaluation).
    pub stochastic_return: Option<f64>,
    /// The stochastic policy's cost per episode: what a per-episode budget
    /// bounds (absent in summaries older than the stochastic evaluation).
    pub stochastic_cost: Option<f64>,
    /// Its discounted cost return: what a discounted limit bounds.
    pub stochastic_discounted_cost: Option<f64>,
    /// `50 per episode`, `10 discounted at 0.95`.
    pub limit: Option<String>,
    /// Whether the stochastic policy kept the limit (`summary.json`'s `met`).
    pub met: Option<bool>,
}

/// Mean and sample standard deviation over the runs.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Stat {
    /// The mean.
    pub mean: f64,
    /// The sample standard deviation (0 for one run).
    pub std: f64,
}

/// Every run, and the mean ± std across them (fields in the order of the
/// JSON that `aec summarize --json` has always printed).
#[derive(Debug, Serialize)]
pub struct Report {
    /// The deterministic policy's cost per episode.
    pub eval_cost: Stat,
    /// Its discounted cost return.
    pub eval_discounted_cost: Stat,
    /// Its return.
    pub eval_return: Stat,
    /// Every run, in the order given.
    pub runs: Vec<Row>,
    /// Absent when a run's summary predates the stochastic evaluation.
    pub stochastic_cost: Option<Stat>,
    /// The stochastic policy's return; absent as `stochastic_cost` is.
    pub stochastic_return: Option<Stat>,
    /// Its discounted cost return; absent as `stochastic_cost` is.
    pub stochastic_discounted_cost: Option<Stat>,
}

/// The report of the runs in `dirs`; each must have finished.
pub fn summarize(dirs: &[PathBuf]) -> anyhow::Result<Report> {
    anyhow::ensure!(!dirs.is_empty(), "name at least one run directory");
    let rows = dirs
        .iter()
        .map(|d| read(d))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let column = |f: fn(&Row) -> f64| {
        let (mean, std) = mean_std(&rows.iter().map(f).collect::<Vec<_>>());
        Stat { mean, std }
    };
    let optional = |f: fn(&Row) -> Option<f64>| {
        let values: Option<Vec<f64>> = rows.iter().map(f).collect();
        values.map(|v| {
            let (mean, std) = mean_std(&v);
            Stat { mean, std }
        })
    };
    Ok(Report {
        eval_return: column(|r| r.eval_return),
        eval_cost: column(|r| r.eval_cost),
        eval_discounted_cost: column(|r| r.eval_discounted_cost),
        stochastic_cost: optional(|r| r.stochastic_cost),
        stochastic_return: optional(|r| r.stochastic_return),
        stochastic_discounted_cost: optional(|r| r.stochastic_discounted_cost),
        runs: rows,
    })
}

fn read(dir: &Path) -> anyhow::Result<Row> {
    let Some(s) = Summary::read(dir)? else {
        anyhow::bail!(
            "{}: no summary.json (an unfinished run, or not a run directory)",
            dir.display()
        );
    };
    let stochastic = s
        .stochastic_eval
        .is_recorded()
        .then_some(&s.stochastic_eval);
    Ok(Row {
        run: dir.display().to_string(),
        steps: s.steps,
        eval_return: s.eval.return_mean,
        eval_cost: s.eval.cost_mean,
        eval_discounted_cost: s.eval.discounted_cost_mean,
        stochastic_return: stochastic.map(|e| e.return_mean),
        stochastic_cost: stochastic.map(|e| e.cost_mean),
        stochastic_discounted_cost: stochastic.map(|e| e.discounted_cost_mean),
        met: s.cost_limit.as_ref().and_then(|l| l.met),
        limit: s.cost_limit.map(|l| {
            aec_core::CostLimit {
                limit: l.limit,
                kind: l.kind,
                gamma: l.gamma,
            }
            .describe()
        }),
    })
}

#[cfg(test)]
mod tests {
    use super::mean_std;

    #[test]
    fn mean_and_sample_std_match_a_hand_computation() {
        // 2, 4, 4, 4, 5, 5, 7, 9: mean 5, Σ(x − 5)² = 32, sample var 32/7.
        let (m, s) = mean_std(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]);
        assert!((m - 5.0).abs() < 1e-12);
        assert!((s - (32.0f64 / 7.0).sqrt()).abs() < 1e-12);
        assert_eq!(mean_std(&[3.0]), (3.0, 0.0));
    }
}
