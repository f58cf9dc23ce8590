//! `aec summarize RUN_DIR… [--json]`: the final evaluation of several runs
//! (seeds of one preset, usually) with the mean and sample standard
//! deviation across them, as the paper's tables report.

use crate::experiments::stats::mean_std;
use std::path::{Path, PathBuf};

use anyhow::Context;
use serde::{Deserialize, Serialize};

/// What is read from each run's `summary.json`.
#[derive(Debug, Deserialize)]
struct RunSummary {
    steps: u64,
    eval: Eval,
    /// Absent in summaries written before the stochastic evaluation.
    stochastic_eval: Option<Eval>,
    cost_limit: Option<Limit>,
}

#[derive(Debug, Deserialize)]
struct Eval {
    return_mean: f64,
    cost_mean: f64,
    discounted_cost_mean: f64,
}

#[derive(Debug, Deserialize)]
struct Limit {
    limit: f64,
    kind: aec_core::LimitKind,
    gamma: Option<f64>,
}

impl Limit {
    /// `50 per episode`, `10 discounted at 0.95`.
    fn describe(&self) -> String {
        aec_core::CostLimit {
            limit: self.limit,
            kind: self.kind,
            gamma: self.gamma,
        }
        .describe()
    }
}

/// One row of the report.
#[derive(Debug, Serialize)]
struct Row {
    run: String,
    steps: u64,
    eval_return: f64,
    eval_cost: f64,
    eval_discounted_cost: f64,
    /// The stochastic policy's cost per episode and discounted cost: what
    /// the constraint bounds.
    stochastic_cost: Option<f64>,
    stochastic_discounted_cost: Option<f64>,
    limit: Option<String>,
}

fn read(dir: &Path) -> anyhow::Result<Row> {
    let path = dir.join("summary.json");
    let text = std::fs::read_to_string(&path).with_context(|| {
        format!(
            "{}: no summary.json (an unfinished run, or not a run directory)",
            dir.display()
        )
    })?;
    let s: RunSummary =
        serde_json::from_str(&text).with_context(|| format!("{}: malformed", path.display()))?;
    Ok(Row {
        run: dir.display().to_string(),
        steps: s.steps,
        eval_return: s.eval.return_mean,
        eval_cost: s.eval.cost_mean,
        eval_discounted_cost: s.eval.discounted_cost_mean,
        stochastic_cost: s.stochastic_eval.as_ref().map(|e| e.cost_mean),
        stochastic_discounted_cost: s.stochastic_eval.as_ref().map(|e| e.discounted_cost_mean),
        limit: s.cost_limit.map(|l| l.describe()),
    })
}

/// Prints every run and the mean ± std across them.
pub fn run(dirs: &[PathBuf], json: bool) -> anyhow::Result<()> {
    anyhow::ensure!(!dirs.is_empty(), "name at least one run directory");
    let rows = dirs
        .iter()
        .map(|d| read(d))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let column = |f: fn(&Row) -> f64| mean_std(&rows.iter().map(f).collect::<Vec<_>>());
    let ret = column(|r| r.eval_return);
    let cost = column(|r| r.eval_cost);
    let discounted = column(|r| r.eval_discounted_cost);
    let stochastic: Option<Vec<f64>> = rows.iter().map(|r| r.stochastic_cost).collect();
    let stochastic = stochastic.map(|v| mean_std(&v));
    if json {
        let stat = |(mean, std): (f64, f64)| serde_json::json!({ "mean": mean, "std": std });
        let report = serde_json::json!({
            "runs": rows,
            "eval_return": stat(ret),
            "eval_cost": stat(cost),
            "eval_discounted_cost": stat(discounted),
            "stochastic_cost": stochastic.map(stat),
        });
        out!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    out!(
        "{:<40} {:>8} {:>12} {:>12} {:>12} {:>14} {:>18}",
        "run",
        "steps",
        "return",
        "cost",
        "disc. cost",
        "stoch. cost",
        "limit"
    );
    let or_dash = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.1}"));
    for r in &rows {
        out!(
            "{:<40} {:>8} {:>12.1} {:>12.1} {:>12.2} {:>14} {:>18}",
            r.run,
            r.steps,
            r.eval_return,
            r.eval_cost,
            r.eval_discounted_cost,
            or_dash(r.stochastic_cost),
            r.limit.as_deref().unwrap_or("-")
        );
    }
    out!(
        "{:<40} {:>8} {:>12} {:>12} {:>12} {:>14}",
        format!("mean ± std over {} runs", rows.len()),
        "",
        format!("{:.1}±{:.1}", ret.0, ret.1),
        format!("{:.1}±{:.1}", cost.0, cost.1),
        format!("{:.2}±{:.2}", discounted.0, discounted.1),
        stochastic.map_or("-".to_string(), |(m, s)| format!("{m:.1}±{s:.1}")),
    );
    Ok(())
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
