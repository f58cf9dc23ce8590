//! `aec grid GRID.yaml [--backend local|slurm]`, `aec grid status
//! GRID_DIR` and the worker verb `aec grid exec GRID_DIR RUN_ID`.

use std::path::{Path, PathBuf};

use crate::experiments::grid_file::GridFile;
use crate::experiments::local::{self, PoolOptions};
use crate::experiments::manifest::{Manifest, RunState};
use crate::experiments::slurm::{self, SlurmOptions};
use crate::experiments::{exec, plan, run_state, status};

/// Where the runs go.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Backend {
    /// Worker processes on this machine.
    Local,
    /// One sbatch job array.
    Slurm,
}

/// `aec grid GRID.yaml …`, from the command line.
#[derive(Debug)]
pub struct GridRequest {
    pub file: PathBuf,
    /// `--set` overrides for every run, after the grid file's `set`.
    pub overrides: Vec<String>,
    pub out: Option<PathBuf>,
    pub dry_run: bool,
    pub backend: Backend,
    pub pool: PoolOptions,
    pub slurm: SlurmOptions,
}

/// The exit status of a grid whose runs failed: their number.
#[derive(Debug)]
pub struct FailedRuns {
    pub ids: Vec<String>,
}

impl std::fmt::Display for FailedRuns {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} run(s) of the grid failed: {} (each folder's train.log says why; running the grid \
             again retries them)",
            self.ids.len(),
            self.ids.join(", ")
        )
    }
}

impl std::error::Error for FailedRuns {}

/// A grid file read, expanded, every run resolved, and its manifest.
struct Prepared {
    dir: PathBuf,
    manifest: Manifest,
    shared: usize,
}

fn prepare(file: &Path, overrides: &[String], out: Option<&Path>) -> anyhow::Result<Prepared> {
    let grid = GridFile::load(file)?;
    let mut expansion = plan::expand(&grid, file)?;
    for run in &mut expansion.runs {
        let at = grid.set.len();
        run.overrides.splice(at..at, overrides.iter().cloned());
    }
    for warning in &expansion.warnings {
        eprintln!("warning: {}: {warning}", file.display());
    }
    let name = grid.name.clone().unwrap_or_else(|| {
        file.file_stem()
            .map_or("grid".into(), |s| s.to_string_lossy().into_owned())
    });
    let dir = match (out, &grid.out) {
        (Some(out), _) => out.to_path_buf(),
        (None, Some(out)) => out.clone(),
        (None, None) => PathBuf::from("grids").join(&name),
    };
    // Absolute, so that workers and Slurm tasks started elsewhere find it.
    let dir = std::path::absolute(&dir)?;
    if dir.display().to_string().contains(char::is_whitespace) {
        anyhow::bail!(
            "{}: a grid folder's path may not hold spaces (Slurm's --output cannot quote them)",
            dir.display()
        );
    }
    let mut resolved = Vec::with_capacity(expansion.runs.len());
    for run in &expansion.runs {
        let r = run.resolve()?;
        resolved.push((
            run.clone(),
            r.hash,
            r.config.train.steps as u64,
            r.config.train.threads,
        ));
    }
    let grid_file = std::fs::canonicalize(file)?;
    let previous = Manifest::read_if_any(&dir)?;
    if let Some(previous) = &previous {
        if previous.grid_file != grid_file {
            anyhow::bail!(
                "{} holds the grid of {}, not of {}; give another --out",
                dir.display(),
                previous.grid_file.display(),
                grid_file.display()
            );
        }
    }
    let manifest = Manifest::plan(&name, &grid_file, &resolved, previous.as_ref());
    let changed: Vec<String> = manifest
        .runs
        .iter()
        .filter_map(|e| {
            let seen = run_state::observe(&dir.join(&e.id), &e.config_hash);
            seen.config_changed.then(|| format!("  {}", e.id))
        })
        .collect();
    if !changed.is_empty() {
        anyhow::bail!(
            "{} run folder(s) hold a config that differs from what the grid file now makes; \
             nothing was started, and nothing is overwritten. Restore the grid file and presets, \
             write the grid to another --out, or remove these folders:\n{}",
            changed.len(),
            changed.join("\n")
        );
    }
    Ok(Prepared {
        dir,
        manifest,
        shared: grid.set.len() + overrides.len(),
    })
}

/// `aec grid GRID.yaml`.
pub fn run(request: GridRequest) -> anyhow::Result<()> {
    let Prepared {
        dir,
        mut manifest,
        shared,
    } = prepare(&request.file, &request.overrides, request.out.as_deref())?;
    if request.dry_run {
        return dry_run(&dir, &manifest, shared);
    }
    match request.backend {
        Backend::Slurm => slurm::submit(&dir, &mut manifest, &request.slurm),
        Backend::Local => {
            let outcome = local::run(&dir, &mut manifest, request.pool)?;
            let total = manifest.runs.len();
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

fn dry_run(dir: &Path, manifest: &Manifest, shared: usize) -> anyhow::Result<()> {
    out!(
        "grid {} -> {} ({} runs)",
        manifest.name,
        dir.display(),
        manifest.runs.len()
    );
    if let Some(first) = manifest.runs.first() {
        if shared > 0 {
            out!(
                "every run: --set {}",
                first.overrides[..shared].join(" --set ")
            );
        }
    }
    for entry in &manifest.runs {
        let seen = run_state::observe(&dir.join(&entry.id), &entry.config_hash);
        let own = &entry.overrides[shared..];
        out!(
            "{:<12} {:<44} {} --set {}",
            seen.state.word(),
            entry.id,
            entry.config.display(),
            own.join(" --set ")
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
pub fn status(grid_dir: &Path, json: bool) -> anyhow::Result<()> {
    let (manifest, runs) = status::collect(grid_dir)?;
    let tally = status::tally(&runs);
    if json {
        out!(
            "{}",
            serde_json::to_string_pretty(&serde_json::json!({
                "grid": manifest.name,
                "dir": grid_dir,
                "counts": tally.iter().map(|(s, n)| (s.word(), *n)).collect::<std::collections::BTreeMap<_, _>>(),
                "runs": runs,
            }))?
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

/// `aec grid exec GRID_DIR RUN_ID`.
pub fn exec(grid_dir: &Path, id: &str) -> anyhow::Result<()> {
    exec::run(grid_dir, id)
}

/// `aec grid export GRID_DIR --to DIR`.
pub fn export(
    grid_dir: &Path,
    to: &Path,
    rows: crate::experiments::export::Rows,
) -> anyhow::Result<()> {
    let done = crate::experiments::export::export(grid_dir, to, rows)?;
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
