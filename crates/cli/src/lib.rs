//! The `aec` command line, as a library so that a binary of your own can run
//! it with your plugin crates linked in:
//!
//! ```no_run
//! fn main() -> std::process::ExitCode {
//!     // my_plugins::link();  // keep your crate's registrations
//!     aec_cli::run(std::env::args_os())
//! }
//! ```

pub mod commands;
pub mod experiments;
pub mod reference;

use std::ffi::OsString;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// The embedded default run: AECSAC on the native `point_run` task.
pub const DEFAULT_CONFIG: &str = include_str!("../../../examples/configs/point_run/aecsac.yaml");

/// The preset name of [`DEFAULT_CONFIG`], which default run names start with.
pub const DEFAULT_CONFIG_NAME: &str = "aecsac";

/// References every built-in plugin crate, so the linker keeps their
/// registrations (a crate nothing references is dropped, and its plugins with
/// it): the default plugins ([`aec_plugins::link_all`]) and the gymnasium
/// bridge.
pub fn link_builtin_plugins() {
    aec_plugins::link_all();
    aec_gym::link();
}

#[derive(Debug, Parser)]
#[command(
    name = "aec",
    version,
    about = "Constrained off-policy RL: AEC, FCB, SAC and friends"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Train an agent; without CONFIG, the embedded default (AECSAC on point_run).
    Train {
        /// A run config (YAML).
        config: Option<PathBuf>,
        /// Override a key: `--set agent.gamma=0.98` (the value is YAML).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        overrides: Vec<String>,
        /// The run directory (default: runs/<preset>-<env>-<UTC time>, with a -2, -3, … suffix if taken).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Print the resolved config and exit without training.
        #[arg(long)]
        dry_run: bool,
        /// No progress output.
        #[arg(long)]
        quiet: bool,
        /// Write a checkpoint after this many steps and stop, as Ctrl-C
        /// does; `aec resume` continues.
        #[arg(long, value_name = "STEP")]
        pause_at: Option<u64>,
    },
    /// Continue an interrupted run from its newest valid checkpoint.
    Resume {
        /// The run directory.
        run_dir: PathBuf,
        /// Change a key that does not affect the saved state, e.g.
        /// `--set train.steps=200000` to extend a finished run.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        overrides: Vec<String>,
        /// No progress output.
        #[arg(long)]
        quiet: bool,
        /// Stop again, with a checkpoint, after this many steps in total.
        #[arg(long, value_name = "STEP")]
        pause_at: Option<u64>,
    },
    /// Evaluate the policy of a run's checkpoint (the newest by default); prints JSON.
    Eval {
        /// The run directory.
        run_dir: PathBuf,
        /// Episodes (default: the run's train.eval_episodes); at least 1.
        #[arg(long)]
        episodes: Option<usize>,
        /// The checkpoint of this step instead of the newest.
        #[arg(long, value_name = "STEP")]
        checkpoint: Option<u64>,
        /// Sample the stochastic policy's actions instead of taking its mode.
        #[arg(long)]
        stochastic: bool,
    },
    /// List every registered plugin by role, with summary and default config.
    Plugins {
        /// Machine-readable output.
        #[arg(long)]
        json: bool,
    },
    /// The final evaluation of several runs (e.g. seeds), with mean ± std.
    Summarize {
        /// Run directories, each holding a summary.json.
        #[arg(required = true)]
        runs: Vec<PathBuf>,
        /// Machine-readable output.
        #[arg(long)]
        json: bool,
    },
    /// Run a grid of runs (tasks × algorithms × seeds × override axes) on
    /// worker processes here or as a Slurm job array; again, it skips
    /// finished runs and resumes interrupted ones.
    #[command(args_conflicts_with_subcommands = true)]
    Grid {
        #[command(subcommand)]
        action: Option<GridAction>,
        /// The grid file (YAML).
        file: Option<PathBuf>,
        /// Override a key of every run, after the grid file's `set`:
        /// `--set train.steps=5000` for a quick pass over a grid.
        #[arg(long = "set", value_name = "KEY=VALUE")]
        overrides: Vec<String>,
        /// The grid's folder (default: the file's `out`, else grids/<name>).
        #[arg(long)]
        out: Option<PathBuf>,
        /// List the runs and their states; run nothing.
        #[arg(long)]
        dry_run: bool,
        /// Where the runs go.
        #[arg(long, value_enum, default_value_t = commands::grid::Backend::Local)]
        backend: commands::grid::Backend,
        /// Local runs at once (default: cores / train.threads).
        #[arg(long)]
        workers: Option<usize>,
        /// Run more threads than cores (workers × train.threads).
        #[arg(long)]
        oversubscribe: bool,
        /// Slurm partition.
        #[arg(long)]
        partition: Option<String>,
        /// Slurm time limit per run (`HH:MM:SS`, `D-HH:MM`).
        #[arg(long)]
        time: Option<String>,
        /// Slurm CPUs per run (default: train.threads).
        #[arg(long)]
        cpus_per_run: Option<usize>,
        /// At most this many Slurm array tasks at once.
        #[arg(long)]
        throttle: Option<usize>,
        /// Write the sbatch script without submitting it.
        #[arg(long)]
        no_submit: bool,
    },
    /// Learning curves of runs or grids: mean ± std over seeds, the limit
    /// dashed on the cost panel (PNG or SVG).
    Plot {
        /// Grid folders, run folders or folders holding runs.
        #[arg(required = true)]
        inputs: Vec<PathBuf>,
        /// The image (`.png` or `.svg`).
        #[arg(long, default_value = "curves.png")]
        out: PathBuf,
        /// More rows of panels, e.g. `--metrics cost_critic/aec/k,constraint/beta,probe/c_bias`.
        #[arg(long, value_delimiter = ',')]
        metrics: Vec<String>,
        /// Moving average over this many logged points of each run.
        #[arg(long, default_value_t = 1)]
        smooth: usize,
        /// `WIDTHxHEIGHT` (default: 460 per task by 300 per row).
        #[arg(long, value_parser = commands::plot::parse_size)]
        size: Option<(u32, u32)>,
        /// Plot the stochastic policy's evaluations.
        #[arg(long)]
        stochastic: bool,
        /// A TrueType font file (default: DejaVu Sans from the system).
        #[arg(long)]
        font: Option<PathBuf>,
        #[command(flatten)]
        selection: experiments::curves::Selection,
    },
    /// The paper's table: algorithms × tasks, reward and cost mean ± std
    /// over seeds of the final evaluations, limits in the headers.
    Table {
        /// Grid folders, or folders holding runs.
        #[arg(required = true)]
        inputs: Vec<PathBuf>,
        /// Output format (default: from --out's extension, else md).
        #[arg(long, value_enum)]
        format: Option<commands::table::Format>,
        /// Add the interquartile mean with a 95% bootstrap interval.
        #[arg(long)]
        iqm: bool,
        /// Which policy's final evaluation.
        #[arg(long, value_enum, default_value_t = experiments::table::Policy::Deterministic)]
        policy: experiments::table::Policy,
        /// Also tabulate a metrics.csv column: its last logged value, mean ±
        /// std over seeds (`--metric probe/c_bias --metric loss/reward_critic`);
        /// a name without `/` is a number of summary.json (`--metric wall_s`).
        #[arg(long = "metric", value_name = "NAME")]
        metrics: Vec<String>,
        /// Each run's evaluation at this step instead of its final one:
        /// runs compared at equal steps, unfinished ones included; a run
        /// that has not reached it counts as a missing seed.
        #[arg(long, value_name = "STEP")]
        at_step: Option<u64>,
        /// Write to this file instead of stdout.
        #[arg(long)]
        out: Option<PathBuf>,
        #[command(flatten)]
        selection: experiments::curves::Selection,
    },
    /// Monte-Carlo check of Theorem 1: E[Z^{N,K}] for every K, as JSON.
    Theory {
        /// N, the number of critics.
        #[arg(long, default_value_t = 10)]
        n: usize,
        /// M, the number of next actions with equal true values.
        #[arg(long, default_value_t = 10)]
        m: usize,
        /// τ: the errors are U(−τ, τ).
        #[arg(long, default_value_t = 1.0)]
        tau: f64,
        /// γ, the discount.
        #[arg(long, default_value_t = 0.99)]
        gamma: f64,
        /// How a' is chosen: `independent` (β = 0) or `min_cost` (β → ∞).
        #[arg(long, value_enum, default_value_t = TheoryMode::Independent)]
        mode: TheoryMode,
        /// Monte-Carlo samples.
        #[arg(long, default_value_t = 200_000)]
        samples: usize,
        /// Seed of the samples.
        #[arg(long, default_value_t = 0)]
        seed: u64,
    },
    /// Measure env steps/s, replay sampling and update times.
    Bench {
        /// Few repetitions (a smoke test, not a measurement).
        #[arg(long)]
        quick: bool,
        /// Print the report as JSON instead of a table.
        #[arg(long)]
        json: bool,
    },
}

/// `aec grid status`, and the worker verb.
#[derive(Debug, Subcommand)]
enum GridAction {
    /// What is done, running, queued, interrupted, pending and failed.
    Status {
        /// The grid's folder.
        grid_dir: PathBuf,
        /// Machine-readable output.
        #[arg(long)]
        json: bool,
    },
    /// Copy a grid's runs to a folder to commit: configs, summaries and
    /// metrics thinned to the evaluation steps, unfinished runs as far as
    /// they got; no checkpoints. `aec table` and `aec plot` read the copy
    /// as they read the grid.
    Export {
        /// The grid's folder.
        grid_dir: PathBuf,
        /// The copy's folder: new, empty, or an earlier export of this grid.
        #[arg(long)]
        to: PathBuf,
        /// Which rows of each metrics.csv to keep.
        #[arg(long, value_enum, default_value_t = experiments::export::Rows::Eval)]
        rows: experiments::export::Rows,
    },
    /// Run one run of a grid (what each local worker and Slurm array task runs).
    #[command(hide = true)]
    Exec { grid_dir: PathBuf, run_id: String },
}

/// `aec theory --mode`.
#[derive(Clone, Copy, Debug, clap::ValueEnum)]
enum TheoryMode {
    Independent,
    #[value(name = "min_cost")]
    MinCost,
}

impl From<TheoryMode> for aec_plugin_aec::theory::SelectionMode {
    fn from(mode: TheoryMode) -> Self {
        match mode {
            TheoryMode::Independent => Self::Independent,
            TheoryMode::MinCost => Self::MinCost,
        }
    }
}

/// Parses `args` and runs the command; errors are printed with their causes.
pub fn run<I, T>(args: I) -> ExitCode
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    link_builtin_plugins();
    let cli = match Cli::try_parse_from(args) {
        Ok(cli) => cli,
        Err(e) => {
            let _ = e.print();
            return if e.use_stderr() {
                ExitCode::from(2)
            } else {
                ExitCode::SUCCESS
            };
        }
    };
    let result = aec_core::registry::check_unique()
        .map_err(anyhow::Error::from)
        .and_then(|()| match cli.command {
            Command::Train {
                config,
                overrides,
                out,
                dry_run,
                quiet,
                pause_at,
            } => commands::train::run(
                config.as_deref(),
                &overrides,
                out,
                dry_run,
                commands::train::Session { quiet, pause_at },
            ),
            Command::Resume {
                run_dir,
                overrides,
                quiet,
                pause_at,
            } => commands::train::resume(
                run_dir,
                &overrides,
                commands::train::Session { quiet, pause_at },
            ),
            Command::Eval {
                run_dir,
                episodes,
                checkpoint,
                stochastic,
            } => commands::train::eval(
                &run_dir,
                aec_train::EvalRequest {
                    episodes,
                    checkpoint,
                    stochastic,
                },
            ),
            Command::Plugins { json } => commands::plugins::run(json),
            Command::Summarize { runs, json } => commands::summarize::run(&runs, json),
            Command::Grid {
                action: Some(GridAction::Status { grid_dir, json }),
                ..
            } => commands::grid::status(&grid_dir, json),
            Command::Grid {
                action: Some(GridAction::Export { grid_dir, to, rows }),
                ..
            } => commands::grid::export(&grid_dir, &to, rows),
            Command::Grid {
                action: Some(GridAction::Exec { grid_dir, run_id }),
                ..
            } => commands::grid::exec(&grid_dir, &run_id),
            Command::Grid { file: None, .. } => Err(anyhow::anyhow!(
                "aec grid: give a grid file (`aec grid examples/grids/native.yaml`) or `aec grid status GRID_DIR`"
            )),
            Command::Grid {
                action: None,
                file: Some(file),
                overrides,
                out,
                dry_run,
                backend,
                workers,
                oversubscribe,
                partition,
                time,
                cpus_per_run,
                throttle,
                no_submit,
            } => commands::grid::run(commands::grid::GridRequest {
                file,
                overrides,
                out,
                dry_run,
                backend,
                pool: experiments::local::PoolOptions {
                    workers,
                    oversubscribe,
                },
                slurm: experiments::slurm::SlurmOptions {
                    partition,
                    time,
                    cpus_per_run,
                    throttle,
                    no_submit,
                },
            }),
            Command::Plot {
                inputs,
                out,
                metrics,
                smooth,
                size,
                stochastic,
                font,
                selection,
            } => commands::plot::run(
                &inputs,
                &selection,
                &experiments::plot::PlotRequest {
                    out,
                    metrics,
                    smooth,
                    size,
                    stochastic,
                    font,
                },
            ),
            Command::Table {
                inputs,
                format,
                iqm,
                policy,
                metrics,
                at_step,
                out,
                selection,
            } => commands::table::run(
                &inputs,
                &selection,
                format,
                &experiments::table::Options {
                    policy,
                    iqm,
                    metrics,
                    at_step,
                },
                out.as_deref(),
            ),
            Command::Bench { quick, json } => commands::bench::run(quick, json),
            Command::Theory {
                n,
                m,
                tau,
                gamma,
                mode,
                samples,
                seed,
            } => commands::theory::run(&aec_plugin_aec::theory::TheorySetup {
                n,
                m,
                tau,
                gamma,
                mode: mode.into(),
                samples,
                seed,
            }),
        });
    match result {
        Ok(()) => ExitCode::SUCCESS,
        // The reader of our stdout went away (`aec plugins | head`): stop
        // quietly, as other command-line tools do.
        Err(e)
            if e.downcast_ref::<std::io::Error>()
                .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe) =>
        {
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: {e:#}");
            // A grid's exit status is the number of its runs that failed.
            match e.downcast_ref::<commands::grid::FailedRuns>() {
                Some(failed) => ExitCode::from(failed.ids.len().clamp(1, 125) as u8),
                None => ExitCode::FAILURE,
            }
        }
    }
}
