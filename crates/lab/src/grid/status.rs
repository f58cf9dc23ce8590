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
            } else if entry.state == RunState::Running && entry.pid.is_some_and(is_live_worker) {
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

/// Whether `pid` is a live `aec grid exec` worker: not gone, not a zombie
/// waiting to be reaped, and not another program that took the pid since.
/// Read from `/proc` only: probing the run's lock could make a worker that
/// starts at that moment find it taken.
fn is_live_worker(pid: u32) -> bool {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).unwrap_or_default();
    // `pid (comm) state …`: the state follows the last `)`.
    let zombie = stat
        .rsplit_once(')')
        .is_some_and(|(_, rest)| rest.trim_start().starts_with('Z'));
    let command = std::fs::read(format!("/proc/{pid}/cmdline")).unwrap_or_default();
    let words: Vec<&[u8]> = command.split(|&b| b == 0).collect();
    let worker = words.windows(2).any(|w| w[0] == b"grid" && w[1] == b"exec");
    !stat.is_empty() && !zombie && worker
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

#[cfg(test)]
mod worker_tests {
    use super::is_live_worker;

    #[test]
    fn only_a_live_grid_exec_process_counts_as_a_running_worker() {
        // A process whose arguments read `grid exec`, as a worker's do.
        // (`; true`: so that the shell stays, rather than exec'ing sleep.)
        let mut child = std::process::Command::new("sh")
            .args(["-c", "sleep 20; true", "grid", "exec"])
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::null())
            .spawn()
            .unwrap();
        // Between fork and exec the child is still a copy of this test.
        let deadline = std::time::Instant::now() + std::time::Duration::from_secs(10);
        while !is_live_worker(child.id()) {
            assert!(
                std::time::Instant::now() < deadline,
                "never seen as a worker"
            );
            std::thread::sleep(std::time::Duration::from_millis(10));
        }
        // This test's own process is no worker.
        assert!(!is_live_worker(std::process::id()));
        child.kill().unwrap();
        // Killed but not yet reaped: a zombie, no worker.
        std::thread::sleep(std::time::Duration::from_millis(100));
        assert!(!is_live_worker(child.id()));
        child.wait().unwrap();
        assert!(!is_live_worker(child.id()));
    }
}
