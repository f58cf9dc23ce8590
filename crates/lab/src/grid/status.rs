//! `aec grid status GRID_DIR`: the manifest, the run folders, and what
//! Slurm or the local workers say, as one list.

use std::path::Path;

use serde::Serialize;

use super::manifest::{Manifest, RunState};
use super::{run_state, slurm};

/// One run's state as `aec grid status` reports it.
#[derive(Debug, Serialize)]
pub struct RunStatus {
    /// The run's id, `<task>/<variant>/seed<k>`.
    pub id: String,
    /// Its state now.
    pub state: RunState,
    /// Where it stands: a finished run's steps, an interrupted one's
    /// checkpoint (where it continues), else the last step its
    /// `metrics.csv` logged.
    pub step: Option<u64>,
    /// `train.steps`.
    pub steps: u64,
    #[serde(skip_serializing_if = "Option::is_none")]
    /// The Slurm array task it was last submitted as.
    pub slurm_task: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    /// Why it failed, or where to look.
    pub detail: Option<String>,
}

/// Every run of the grid in `grid_dir`, as seen now.
pub fn collect(grid_dir: &Path) -> anyhow::Result<(Manifest, Vec<RunStatus>)> {
    let manifest = Manifest::read(grid_dir)?;
    let on_slurm = manifest.runs.iter().any(|e| e.slurm_task.is_some());
    let live = if on_slurm { slurm::live_tasks() } else { None };
    let jobs: Vec<String> = {
        let mut jobs: Vec<String> = manifest
            .runs
            .iter()
            .filter_map(|e| e.slurm_task.as_ref()?.split('_').next().map(str::to_string))
            .collect();
        jobs.sort();
        jobs.dedup();
        jobs
    };
    let ended = if on_slurm {
        slurm::finished_tasks(&jobs.iter().map(String::as_str).collect::<Vec<_>>())
    } else {
        Default::default()
    };
    let mut runs = Vec::new();
    for entry in &manifest.runs {
        let dir = grid_dir.join(&entry.id);
        let seen = run_state::observe(&dir, &entry.config_hash);
        let mut state = seen.state;
        let mut detail = seen.detail;
        if state != RunState::Done && state != RunState::Failed {
            if let Some(live_state) = entry
                .slurm_task
                .as_ref()
                .and_then(|t| live.as_ref()?.get(t))
            {
                state = *live_state;
            } else if entry.state == RunState::Running
                && entry
                    .pid
                    .is_some_and(|pid| Path::new(&format!("/proc/{pid}")).exists())
            {
                state = RunState::Running;
            } else if let Some(end) = entry.slurm_task.as_ref().and_then(|t| ended.get(t)) {
                if end != "COMPLETED" {
                    detail = Some(format!("Slurm: {end}"));
                    if state == RunState::Pending {
                        state = RunState::Failed;
                    }
                }
            }
        }
        if state == RunState::Failed && detail.is_none() {
            detail = Some(format!(
                "see {}",
                dir.join(aec_train::run_dir::GRID_LOG).display()
            ));
        }
        // A running run is as far as it has logged; a stopped one, where its
        // checkpoint is.
        let step = if state == RunState::Running {
            run_state::last_logged_step(&dir).or(seen.step)
        } else {
            seen.step
        };
        runs.push(RunStatus {
            id: entry.id.clone(),
            state,
            step,
            steps: entry.steps,
            slurm_task: entry.slurm_task.clone(),
            detail,
        });
    }
    Ok((manifest, runs))
}

/// Counts in a fixed order: done, running, queued, interrupted, pending,
/// failed.
pub fn tally(runs: &[RunStatus]) -> Vec<(RunState, usize)> {
    [
        RunState::Done,
        RunState::Running,
        RunState::Queued,
        RunState::Interrupted,
        RunState::Pending,
        RunState::Failed,
    ]
    .into_iter()
    .map(|s| (s, runs.iter().filter(|r| r.state == s).count()))
    .collect()
}

/// What `aec grid status --json` prints and `aec.grid_status` returns.
pub fn json(manifest: &Manifest, grid_dir: &Path, runs: &[RunStatus]) -> serde_json::Value {
    serde_json::json!({
        "grid": manifest.name,
        "dir": grid_dir,
        "counts": tally(runs).iter().map(|(s, n)| (s.word(), *n)).collect::<std::collections::BTreeMap<_, _>>(),
        "runs": runs,
    })
}
