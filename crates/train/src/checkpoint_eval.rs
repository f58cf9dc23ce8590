//! `aec eval`: the policy of a run's newest checkpoint, evaluated on the
//! run's own evaluation seeds.

use std::path::{Path, PathBuf};

use aec_core::config::{self, Source};
use aec_core::Result;
use serde::Serialize;

use crate::checkpoint;
use crate::run::Run;
use crate::summary::EvalSummary;

/// The final evaluation of a run's newest checkpoint, for `aec eval`.
#[derive(Clone, Debug, Serialize)]
pub struct CheckpointEvaluation {
    pub checkpoint: PathBuf,
    pub step: u64,
    pub eval: EvalSummary,
}

/// Evaluates the policy of the newest valid checkpoint in `run_dir` on the
/// run's own evaluation seeds, with `episodes` (default: the run's
/// `train.eval_episodes`).
pub fn evaluate_checkpoint(
    run_dir: &Path,
    episodes: Option<usize>,
) -> Result<CheckpointEvaluation> {
    let config_path = run_dir.join("config.yaml");
    let config = config::load(Source::File(&config_path), &[])?;
    let (saved, skipped) = checkpoint::load_newest(run_dir)?;
    for line in &skipped {
        eprintln!("warning: {line}; trying the one before");
    }
    let mut run = Run::build(config, run_dir)?;
    run.agent.load_state(&saved.agent)?;
    let mut plan = run.eval_plan;
    if let Some(episodes) = episodes {
        plan.episodes = episodes.max(1);
    }
    let e = plan.run(run.agent.as_mut(), run.eval_env.as_mut())?;
    Ok(CheckpointEvaluation {
        checkpoint: saved.path,
        step: saved.trainer.cursor.step,
        eval: EvalSummary::from(&e),
    })
}
