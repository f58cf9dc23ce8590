//! `aec bench [--quick] [--json] [--vector-envs [--python P]]`: `aec-perf`'s
//! report, as a table or JSON.

/// `aec bench`.
#[derive(Debug, clap::Args)]
pub struct BenchArgs {
    /// Few repetitions (a smoke test, not a measurement).
    #[arg(long)]
    pub quick: bool,
    /// Print the report as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Measure only vector envs: steps/s of N = 1, 2, 4 and 8 copies of
    /// native point_goal and of gymnasium's Hopper-v4 (`bench/vector/run`
    /// sets them beside gymnasium's and Stable-Baselines3's vector envs).
    #[arg(long)]
    pub vector_envs: bool,
    /// With --vector-envs: the Python the Hopper workers run (`env.python`);
    /// the gym venv's by default.
    #[arg(long, value_name = "PYTHON", requires = "vector_envs")]
    pub python: Option<std::path::PathBuf>,
    /// With --vector-envs: the numbers of envs to measure, comma-separated
    /// (default 1,2,4,8).
    #[arg(long, value_name = "N,...", requires = "vector_envs", value_delimiter = ',', value_parser = clap::value_parser!(u64).range(1..))]
    pub env_counts: Vec<u64>,
    /// With --vector-envs: how many times each figure is measured
    /// (default 3; 1 with --quick).
    #[arg(long, value_name = "N", requires = "vector_envs", value_parser = clap::value_parser!(u64).range(1..))]
    pub repetitions: Option<u64>,
}

/// Runs every benchmark and prints the report.
pub fn run(args: BenchArgs) -> anyhow::Result<()> {
    let report = if args.vector_envs {
        let counts: Vec<usize> = args.env_counts.iter().map(|&n| n as usize).collect();
        aec_perf::run_vector_envs(
            args.python.as_deref(),
            &counts,
            args.quick,
            args.repetitions.map(|r| r as usize),
        )?
    } else {
        aec_perf::run(args.quick)?
    };
    if args.json {
        out!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        out!("{}", report.text().trim_end());
    }
    Ok(())
}
