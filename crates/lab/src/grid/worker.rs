//! One run of a grid, as a local worker or a Slurm array task runs it
//! (`aec grid exec GRID_DIR RUN_ID`). A finished run is left alone, one
//! with a checkpoint resumes, any other starts from its preset and
//! overrides (anything a start without a checkpoint left is cleared first:
//! it has nothing to resume from). Both go through the run façade
//! ([`crate::run`]), as `aec train` and `aec resume` do.

use std::path::Path;

use super::manifest::{Manifest, RunState};
use super::run_state::{self, FAILURE_FILE};
use crate::run::{self, ConfigSource, Session};
use aec_train::Outcome;

/// Runs `id` of the grid in `grid_dir`; its progress goes to the caller's
/// stderr, which both backends send to the run's `train.log`. Returns how
/// the run ended, or `None` when it had finished already.
pub fn run(grid_dir: &Path, id: &str) -> anyhow::Result<Option<Outcome>> {
    let manifest = Manifest::read(grid_dir)?;
    let entry = manifest.entry(id)?;
    let dir = grid_dir.join(id);
    let seen = run_state::observe(&dir, &entry.config_hash);
    match seen.state {
        RunState::Done => {
            eprintln!("{id}: finished already");
            return Ok(None);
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
    // A summary that does not read is no finished run: set aside, and the
    // run resumed from its final checkpoint evaluates it anew.
    if let Err(e) = aec_train::Summary::read(&dir) {
        let summary = dir.join(aec_train::run_dir::SUMMARY);
        let aside = dir.join("summary.json.unreadable");
        std::fs::rename(&summary, &aside)?;
        eprintln!(
            "{id}: {e}; moved to {}, the run is evaluated anew from its final checkpoint",
            aside.display()
        );
    }
    let session = Session {
        quiet: false,
        pause_at: None,
    };
    let options = |dir: &Path| {
        let mut options = run::options(dir, session);
        options.tracking = tracking_defaults(&manifest.name, entry);
        options
    };
    let result = if run_state::has_checkpoint(&dir) {
        eprintln!("{id}: resuming (aec resume {})", dir.display());
        run::resume(options(&dir), &[])
    } else {
        clear_unfinished_start(&dir)?;
        eprintln!(
            "{id}: starting (aec train {} --out {})",
            entry.config.display(),
            dir.display()
        );
        run::train(
            ConfigSource::File(&entry.config),
            &entry.overrides,
            Some(dir.clone()),
            options,
        )
        .map(|(_, outcome)| outcome)
    };
    if let Err(e) = &result {
        let _ = aec_train::run_dir::write_atomic(
            &dir.join(FAILURE_FILE),
            format!("{e:#}\n").as_bytes(),
        );
    }
    result.map(Some)
}

/// A grid's run is tracked in the grid's experiment under its id, tagged
/// with what it is a run of.
fn tracking_defaults(grid: &str, entry: &super::manifest::RunEntry) -> aec_train::TrackingDefaults {
    aec_train::TrackingDefaults {
        experiment: Some(grid.to_string()),
        run_name: Some(entry.id.clone()),
        tags: vec![
            ("aec.grid".into(), grid.to_string()),
            ("aec.task".into(), entry.task.clone()),
            ("aec.algorithm".into(), entry.algorithm.clone()),
            ("aec.variant".into(), entry.variant.clone()),
            ("aec.seed".into(), entry.seed.to_string()),
        ],
    }
}

/// Removes what a start that never reached a checkpoint wrote, keeping the
/// grid's log: the run starts again from step 0.
fn clear_unfinished_start(dir: &Path) -> anyhow::Result<()> {
    for file in [
        "config.yaml",
        "metrics.csv",
        "mlflow.json",
        "mlflow.json.tmp",
    ] {
        match std::fs::remove_file(dir.join(file)) {
            Ok(()) => {}
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(e.into()),
        }
    }
    for folder in ["tb", "checkpoints", "videos"] {
        if dir.join(folder).is_dir() {
            std::fs::remove_dir_all(dir.join(folder))?;
        }
    }
    Ok(())
}
