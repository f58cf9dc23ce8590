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
    // The stochastic policy, the one the limit is judged on, as every
    // report shows by default; the deterministic one is in --json.
    let stochastic = report.stochastic_return.is_some();
    let policy = if stochastic {
        "stochastic"
    } else {
        "deterministic (these summaries predate the stochastic evaluation)"
    };
    out!("{policy} policy's final evaluation");
    out!(
        "{:<40} {:>8} {:>12} {:>12} {:>12} {:>20} {:>5}",
        "run",
        "steps",
        "return",
        "cost/episode",
        "disc. cost",
        "limit",
        "met"
    );
    for r in &report.runs {
        let (ret, cost, discounted) = match (
            r.stochastic_return,
            r.stochastic_cost,
            r.stochastic_discounted_cost,
        ) {
            (Some(ret), Some(cost), Some(discounted)) if stochastic => (ret, cost, discounted),
            _ => (r.eval_return, r.eval_cost, r.eval_discounted_cost),
        };
        out!(
            "{:<40} {:>8} {:>12.1} {:>12.1} {:>12.2} {:>20} {:>5}",
            r.run,
            r.steps,
            ret,
            cost,
            discounted,
            r.limit.as_deref().unwrap_or("-"),
            r.met.map_or("-", |m| if m { "yes" } else { "no" })
        );
    }
    let (ret, cost, discounted) = match (
        report.stochastic_return,
        report.stochastic_cost,
        report.stochastic_discounted_cost,
    ) {
        (Some(ret), Some(cost), Some(discounted)) => (ret, cost, discounted),
        _ => (
            report.eval_return,
            report.eval_cost,
            report.eval_discounted_cost,
        ),
    };
    let runs = report.runs.len();
    let stat = |s: aec_lab::results::summarize::Stat, decimals: usize| {
        if runs == 1 {
            format!("{:.decimals$}", s.mean)
        } else {
            format!("{:.decimals$}±{:.decimals$}", s.mean, s.std)
        }
    };
    out!(
        "{:<40} {:>8} {:>12} {:>12} {:>12}",
        if runs == 1 {
            "(1 run)".to_string()
        } else {
            format!("mean ± std over {runs} runs")
        },
        "",
        stat(ret, 1),
        stat(cost, 1),
        stat(discounted, 2),
    );
    Ok(())
}
