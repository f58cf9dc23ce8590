//! `aec grid exec GRID_DIR RUN_ID`: runs one run of a grid, as a local
//! worker or a Slurm array task does. A finished run is left alone, one
//! with a checkpoint continues through `aec resume`, any other starts
//! through `aec train` (anything a start without a checkpoint left is
//! cleared first: it has nothing to resume from).

use std::path::Path;

use super::manifest::{Manifest, RunState};
use super::run_state::{self, FAILURE_FILE};
use crate::commands::train::{self, Session};

/// Runs `id` of the grid in `grid_dir`; its output goes to the caller's
/// stdout and stderr, which both backends send to the run's `train.log`.
pub fn run(grid_dir: &Path, id: &str) -> anyhow::Result<()> {
    let manifest = Manifest::read(grid_dir)?;
    let entry = manifest.entry(id)?;
    let dir = grid_dir.join(id);
    let seen = run_state::observe(&dir, &entry.config_hash);
    match seen.state {
        RunState::Done => {
            eprintln!("{id}: finished already");
            return Ok(());
        }
        RunState::Failed if seen.config_changed => {
            anyhow::bail!("{id}: {}", seen.detail.unwrap_or_default());
        }
        _ => {}
    }
    std::fs::create_dir_all(&dir)?;
    // Workers a killed pool left behind, or a run sent to Slurm and run
    // here too, must not train into one folder at once.
    let _lock = super::lock::PidLock::take(
        &dir.join(aec_train::run_dir::GRID_LOCK),
        &format!("{id} is being trained by another process"),
    )?;
    let _ = std::fs::remove_file(dir.join(FAILURE_FILE));
    let session = Session {
        quiet: false,
        pause_at: None,
    };
    let result = if run_state::has_checkpoint(&dir) {
        eprintln!("{id}: resuming (aec resume {})", dir.display());
        train::resume(dir.clone(), &[], session)
    } else {
        clear_unfinished_start(&dir)?;
        eprintln!(
            "{id}: starting (aec train {} --out {})",
            entry.config.display(),
            dir.display()
        );
        train::run(
            Some(&entry.config),
            &entry.overrides,
            Some(dir.clone()),
            false,
            session,
        )
    };
    if let Err(e) = &result {
        let _ = std::fs::write(dir.join(FAILURE_FILE), format!("{e:#}\n"));
    }
    result
}

/// Removes what a start that never reached a checkpoint wrote, keeping the
/// grid's log: the run starts again from step 0.
fn clear_unfinished_start(dir: &Path) -> anyhow::Result<()> {
    for file in ["config.yaml", "metrics.csv"] {
        match std::fs::remove_file(dir.join(file)) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(e.into()),
        }
    }
    for folder in ["tb", "checkpoints"] {
        if dir.join(folder).is_dir() {
            std::fs::remove_dir_all(dir.join(folder))?;
        }
    }
    Ok(())
}
