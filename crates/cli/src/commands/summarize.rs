//! `aec summarize RUN_DIR… [--json]`.

use std::path::PathBuf;

/// `aec summarize`.
#[derive(Debug, clap::Args)]
pub struct SummarizeArgs {
    /// Run directories, each holding a summary.json.
    #[arg(required = true)]
    pub runs: Vec<PathBuf>,
    /// Machine-readable output.
    #[arg(long)]
    pub json: bool,
}

/// Prints every run and the mean ± std across them.
pub fn run(args: SummarizeArgs) -> anyhow::Result<()> {
    let report = aec_lab::results::summarize::summarize(&args.runs)?;
    if args.json {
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
    for r in &report.runs {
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
    let (ret, cost, discounted) = (
        report.eval_return,
        report.eval_cost,
        report.eval_discounted_cost,
    );
    out!(
        "{:<40} {:>8} {:>12} {:>12} {:>12} {:>14}",
        format!("mean ± std over {} runs", report.runs.len()),
        "",
        format!("{:.1}±{:.1}", ret.mean, ret.std),
        format!("{:.1}±{:.1}", cost.mean, cost.std),
        format!("{:.2}±{:.2}", discounted.mean, discounted.std),
        report
            .stochastic_cost
            .map_or("-".to_string(), |s| format!("{:.1}±{:.1}", s.mean, s.std)),
    );
    Ok(())
}
