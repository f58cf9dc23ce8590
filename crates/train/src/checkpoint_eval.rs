//! `aec eval`: the policy of one of a run's checkpoints, evaluated on the
//! run's own evaluation seeds, deterministic or stochastic.

use std::path::{Path, PathBuf};

use aec_core::config::{self, Source};
use aec_core::{Error, Result};
use serde::Serialize;

use crate::checkpoint;
use crate::evaluation::{evaluate_policy, EvalPlan, EvalPolicy};
use crate::run::Run;
use crate::run_dir;
use crate::summary::EvalSummary;

/// What `aec eval` evaluates.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct EvalRequest {
    /// Episodes (default: the run's `train.eval_episodes`); at least 1.
    pub episodes: Option<usize>,
    /// The checkpoint of this step (default: the newest that verifies).
    pub checkpoint: Option<u64>,
    /// Sample actions from the stochastic policy instead of taking its mode.
    pub stochastic: bool,
}

/// A checkpoint's evaluation, as `aec eval` prints it.
#[derive(Clone, Debug, Serialize)]
pub struct CheckpointEvaluation {
    /// The checkpoint evaluated.
    pub checkpoint: PathBuf,
    /// Its step.
    pub step: u64,
    /// `deterministic` or `stochastic`.
    pub policy: &'static str,
    /// The evaluation.
    pub eval: EvalSummary,
}

/// Evaluates the policy of a checkpoint in `run_dir` (the newest that
/// verifies, or the one `request` names) on the run's own evaluation seeds.
pub fn evaluate_checkpoint(run_dir: &Path, request: EvalRequest) -> Result<CheckpointEvaluation> {
    if request.episodes == Some(0) {
        return Err(Error::OutOfRange {
            key: "--episodes".into(),
            value: "0".into(),
            expected: "at least 1".into(),
        });
    }
    let config_path = run_dir::existing(run_dir)?;
    let config = config::load(Source::File(&config_path), &[])?;
    let saved = match request.checkpoint {
        Some(step) => checkpoint::load_step(run_dir, step)?,
        None => {
            let (saved, skipped) = checkpoint::load_newest(run_dir)?;
            for line in &skipped {
                eprintln!("warning: {line}; trying the one before");
            }
            saved
        }
    };
    let mut run = Run::build(config, run_dir)?;
    run.agent.load_state(&saved.agent)?;
    let plan = EvalPlan {
        episodes: request.episodes.unwrap_or(run.eval_plan.episodes),
        ..run.eval_plan
    };
    let (mode, policy) = if request.stochastic {
        (
            EvalPolicy::Stochastic {
                noise_seed: plan.seed,
            },
            "stochastic",
        )
    } else {
        (EvalPolicy::Deterministic, "deterministic")
    };
    let e = evaluate_policy(run.agent.as_mut(), run.eval_env.as_mut(), &plan, mode)?;
    Ok(CheckpointEvaluation {
        checkpoint: saved.path,
        step: saved.trainer.cursor.step,
        policy,
        eval: EvalSummary::from(&e),
    })
}
