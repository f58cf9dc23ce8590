//! `aec bench [--quick] [--json]`: `aec-perf`'s report, as a table or JSON.

/// `aec bench`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Few repetitions (a smoke test, not a measurement).
    #[arg(long)]
    pub quick: bool,
    /// Print the report as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

/// Runs every benchmark and prints the report.
pub fn run(args: BenchArgs) -> anyhow::Result<()> {
    let report = aec_perf::run(args.quick)?;
    if args.json {
        out!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        out!("{}", report.text().trim_end());
    }
    Ok(())
}
