//! How to run a training session, and how it ended.

use std::path::{Path, PathBuf};
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use aec_core::{Error, Result};

use crate::summary::Summary;

/// Where and how to train.
#[derive(Clone, Debug)]
pub struct TrainOptions {
    /// The run directory. [`crate::train`] creates it and refuses one that
    /// already holds files; [`crate::resume`] continues the run in it.
    pub run_dir: PathBuf,
    /// Show progress (a bar on a terminal, a line per log row otherwise).
    pub progress: bool,
    /// When set (by a signal handler, say), the run writes a checkpoint at
    /// the end of the current step and returns [`Outcome::Stopped`].
    pub stop: Option<Arc<AtomicBool>>,
    /// Stop the same way once this many steps are done: a run can be split
    /// into sessions, and tests stop runs at an exact step.
    pub pause_at: Option<u64>,
}

impl TrainOptions {
    /// Options for `run_dir` with progress shown, no stop flag and no pause.
    pub fn new(run_dir: impl Into<PathBuf>) -> Self {
        TrainOptions {
            run_dir: run_dir.into(),
            progress: true,
            stop: None,
            pause_at: None,
        }
    }

    /// Refuses a pause that could never happen, before anything is written.
    pub(crate) fn check_pause(&self, step: u64) -> Result<()> {
        match self.pause_at {
            Some(pause) if pause <= step => Err(Error::InvalidValue {
                key: "--pause-at".into(),
                message: format!("{pause} is not after the run's step {step}"),
            }),
            _ => Ok(()),
        }
    }
}

/// How a call to [`crate::train`] or [`crate::resume`] ended.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// Every step ran; `summary.json` is written.
    Finished(Summary),
    /// Stopped early with a checkpoint; `aec resume` continues it.
    Stopped {
        /// Steps done.
        step: u64,
        /// The checkpoint written on stopping.
        checkpoint: PathBuf,
    },
}

impl Outcome {
    /// The summary of a finished run.
    pub fn summary(&self) -> Option<&Summary> {
        match self {
            Outcome::Finished(summary) => Some(summary),
            Outcome::Stopped { .. } => None,
        }
    }

    /// For a run that stopped early: where its checkpoint is and the
    /// command that continues the run in `run_dir`.
    pub fn how_to_continue(&self, run_dir: &Path) -> Option<String> {
        match self {
            Outcome::Finished(_) => None,
            Outcome::Stopped { step, checkpoint } => Some(format!(
                "stopped at step {step}; checkpoint {}\ncontinue with: aec resume {}",
                checkpoint.display(),
                run_dir.display()
            )),
        }
    }

    /// The summary; an error for a run that stopped early, saying where it
    /// can be continued from.
    pub fn into_summary(self) -> Result<Summary> {
        match self {
            Outcome::Finished(summary) => Ok(summary),
            Outcome::Stopped { step, checkpoint } => Err(Error::Stopped { step, checkpoint }),
        }
    }
}
