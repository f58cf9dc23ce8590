//! `aec grid GRID.yaml [--backend local|slurm]`, `aec grid status
//! GRID_DIR`, `aec grid export GRID_DIR --to DIR` and the worker verb
//! `aec grid exec GRID_DIR RUN_ID`.

use std::path::{Path, PathBuf};

use aec_lab::grid::local::PoolOptions;
use aec_lab::grid::manifest::RunState;
use aec_lab::grid::slurm::{SlurmOptions, Submission};
use aec_lab::grid::{self, export, status, worker, FailedRuns, WorkerProgram};

use super::Overrides;

/// `aec grid`.
#[derive(Debug, clap::Args)]
#[command(args_conflicts_with_subcommands = true)]
pub struct GridArgs {
    #[command(subcommand)]
    pub action: Option<GridAction>,
    /// The grid file (YAML).
    pub file: Option<PathBuf>,
    #[command(flatten)]
    pub overrides: Overrides,
    /// The grid's folder (default: the file's `out`, else grids/<name>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// List the runs and their states; run nothing.
    #[arg(long)]
    pub dry_run: bool,
    /// Where the runs go.
    #[arg(long, value_enum, default_value_t = Backend::Local)]
    pub backend: Backend,
    /// Local runs at once (default: cores / train.threads).
    #[arg(long)]
    pub workers: Option<usize>,
    /// Run more threads than cores (workers × train.threads).
    #[arg(long)]
    pub oversubscribe: bool,
    /// Slurm partition.
    #[arg(long)]
    pub partition: Option<String>,
    /// Slurm time limit per run (`HH:MM:SS`, `D-HH:MM`).
    #[arg(long)]
    pub time: Option<String>,
    /// Slurm CPUs per run (default: train.threads).
    #[arg(long)]
    pub cpus_per_run: Option<usize>,
    /// At most this many Slurm array tasks at once.
    #[arg(long)]
    pub throttle: Option<usize>,
    /// Write the sbatch script without submitting it.
    #[arg(long)]
    pub no_submit: bool,
}

/// `aec grid status`, `aec grid export`, and the worker verb.
#[derive(Debug, clap::Subcommand)]
pub enum GridAction {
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
        #[arg(long, value_enum, default_value_t = Rows::Eval)]
        rows: Rows,
    },
    /// Run one run of a grid (what each local worker and Slurm array task runs).
    #[command(hide = true)]
    Exec { grid_dir: PathBuf, run_id: String },
}

/// Where the runs go.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Backend {
    /// Worker processes on this machine.
    Local,
    /// One sbatch job array.
    Slurm,
}

/// Which rows of each `metrics.csv` an export keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Rows {
    /// The rows at the steps that hold an evaluation (the final training
    /// row included): what `aec table` and the return and cost curves read.
    Eval,
    /// Every row: for curves of training metrics such as `probe/c_bias`.
    All,
}

/// Runs the verb.
pub fn run(args: GridArgs) -> anyhow::Result<()> {
    match args.action {
        Some(GridAction::Status { grid_dir, json }) => print_status(&grid_dir, json),
        Some(GridAction::Export { grid_dir, to, rows }) => print_export(
            &grid_dir,
            &to,
            match rows {
                Rows::Eval => export::Rows::Eval,
                Rows::All => export::Rows::All,
            },
        ),
        Some(GridAction::Exec { grid_dir, run_id }) => {
            match worker::run(&grid_dir, &run_id)? {
                Some(outcome) => super::train::report(&grid_dir.join(&run_id), &outcome),
                None => Ok(()),
            }
        }
        None => match args.file.clone() {
            None => Err(anyhow::anyhow!(
                "aec grid: give a grid file (`aec grid examples/grids/native.yaml`) or `aec grid status GRID_DIR`"
            )),
            Some(file) => run_grid(&file, args),
        },
    }
}

/// `aec grid GRID.yaml`.
fn run_grid(file: &Path, args: GridArgs) -> anyhow::Result<()> {
    let mut prepared = grid::prepare(file, &args.overrides.set, args.out.as_deref())?;
    for warning in &prepared.warnings {
        eprintln!("warning: {}: {warning}", file.display());
    }
    if args.dry_run {
        return print_dry_run(&prepared);
    }
    // Every run is this binary's `aec grid exec`.
    let worker = WorkerProgram::aec(std::env::current_exe()?);
    match args.backend {
        Backend::Slurm => {
            let options = SlurmOptions {
                partition: args.partition,
                time: args.time,
                cpus_per_run: args.cpus_per_run,
                throttle: args.throttle,
                no_submit: args.no_submit,
            };
            let submission = prepared.submit_slurm(&worker, &options)?;
            match submission {
                Submission::Nothing { done, busy } => {
                    eprintln!("nothing to submit: {done} runs done, {busy} queued or running")
                }
                Submission::Written { script, tasks } => eprintln!(
                    "wrote {} ({}); submit it with `sbatch {}`",
                    script.display(),
                    array_tasks(tasks),
                    script.display()
                ),
                Submission::Submitted { job, script, tasks } => eprintln!(
                    "submitted job {job}: {} ({}); `aec grid status {}` follows them",
                    array_tasks(tasks),
                    script.display(),
                    prepared.dir.display()
                ),
            }
            Ok(())
        }
        Backend::Local => {
            let options = PoolOptions {
                workers: args.workers,
                oversubscribe: args.oversubscribe,
            };
            let mut progress = super::progress::for_stderr();
            let outcome = prepared.run_local(&worker, options, progress.as_mut())?;
            let total = prepared.manifest.runs.len();
            let dir = &prepared.dir;
            if outcome.interrupted + outcome.not_started > 0 {
                eprintln!(
                    "stopped: {} of {total} runs done, {} stopped with a checkpoint, {} not started, {} failed.\n\
                     Continue with the same command; finished runs are skipped and stopped ones resume:\n  {}",
                    outcome.done,
                    outcome.interrupted,
                    outcome.not_started,
                    outcome.failed.len(),
                    this_command()
                );
                return Ok(());
            }
            if !outcome.failed.is_empty() {
                return Err(FailedRuns {
                    ids: outcome.failed,
                }
                .into());
            }
            eprintln!(
                "{}: {total} runs in {}; `aec table {1}` and `aec plot {1}` summarise them",
                if outcome.ran == 0 {
                    "all runs of the grid are done"
                } else {
                    "grid done"
                },
                dir.display()
            );
            Ok(())
        }
    }
}

fn print_dry_run(prepared: &grid::Prepared) -> anyhow::Result<()> {
    out!(
        "grid {} -> {} ({} runs)",
        prepared.manifest.name,
        prepared.dir.display(),
        prepared.manifest.runs.len()
    );
    let shared = prepared.shared_overrides();
    if !shared.is_empty() {
        out!("every run: --set {}", shared.join(" --set "));
    }
    for line in prepared.listing() {
        out!(
            "{:<12} {:<44} {} --set {}",
            line.state,
            line.id,
            line.config.display(),
            line.overrides.join(" --set ")
        );
    }
    Ok(())
}

/// The command line of this process, quoted for a shell: how to continue.
fn this_command() -> String {
    std::env::args()
        .map(|a| {
            if a.is_empty() || a.contains(|c: char| c.is_whitespace() || "'\"$\\".contains(c)) {
                format!("'{}'", a.replace('\'', r"'\''"))
            } else {
                a
            }
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// `aec grid status GRID_DIR [--json]`.
fn print_status(grid_dir: &Path, json: bool) -> anyhow::Result<()> {
    let (manifest, runs) = status::collect(grid_dir)?;
    let tally = status::tally(&runs);
    if json {
        out!(
            "{}",
            serde_json::to_string_pretty(&status::json(&manifest, grid_dir, &runs))?
        );
        return Ok(());
    }
    out!(
        "grid {} ({}): {} runs: {}",
        manifest.name,
        grid_dir.display(),
        runs.len(),
        tally
            .iter()
            .filter(|(_, n)| *n > 0)
            .map(|(s, n)| format!("{n} {}", s.word()))
            .collect::<Vec<_>>()
            .join(", ")
    );
    for run in runs.iter().filter(|r| r.state != RunState::Done) {
        let step = run
            .step
            .map_or("-".to_string(), |s| format!("{s}/{}", run.steps));
        out!(
            "  {:<12} {:<44} step {:<16} {}{}",
            run.state.word(),
            run.id,
            step,
            run.slurm_task
                .as_ref()
                .map_or(String::new(), |t| format!("slurm {t} ")),
            run.detail.as_deref().unwrap_or("")
        );
    }
    Ok(())
}

/// `aec grid export GRID_DIR --to DIR`.
fn print_export(grid_dir: &Path, to: &Path, rows: export::Rows) -> anyhow::Result<()> {
    let done = export::export(grid_dir, to, rows)?;
    eprintln!(
        "exported {} finished run(s) of {} to {} ({:.1} KiB); `aec table {2}` and `aec plot {2}` read it",
        done.finished,
        grid_dir.display(),
        to.display(),
        done.bytes as f64 / 1024.0
    );
    if !done.unfinished.is_empty() {
        let runs: Vec<String> = done
            .unfinished
            .iter()
            .map(|(id, step)| match step {
                Some(step) => format!("{id} (step {step})"),
                None => id.clone(),
            })
            .collect();
        eprintln!(
            "{} unfinished run(s) came as far as they got (no final evaluation): {}",
            runs.len(),
            runs.join(", ")
        );
    }
    if done.not_started > 0 {
        eprintln!(
            "{} run(s) had not started: named in the manifest only",
            done.not_started
        );
    }
    Ok(())
}

/// `1 array task`, `3 array tasks`.
fn array_tasks(tasks: usize) -> String {
    if tasks == 1 {
        "1 array task".to_string()
    } else {
        format!("{tasks} array tasks")
    }
}
