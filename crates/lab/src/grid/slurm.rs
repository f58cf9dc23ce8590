//! The Slurm backend: one sbatch job array per submission, one array task
//! per unfinished run, each running the grid's worker program (`aec grid
//! exec`) into its run's folder.
//! `squeue` (and `sacct`, where accounting is on) tell `aec grid status`
//! what is queued and running.

use std::collections::HashMap;
use std::path::Path;
use std::process::Command;

use super::manifest::{Manifest, RunState};
use super::{run_state, WorkerProgram};

/// How the job array is asked for.
#[derive(Clone, Debug, Default)]
pub struct SlurmOptions {
    /// The partition (`#SBATCH --partition`).
    pub partition: Option<String>,
    /// The time limit per run (`HH:MM:SS`, `D-HH:MM`).
    pub time: Option<String>,
    /// CPUs per array task (default: the runs' `train.threads`).
    pub cpus_per_run: Option<usize>,
    /// At most this many array tasks at once (sbatch's `%`).
    pub throttle: Option<usize>,
    /// Write the script only.
    pub no_submit: bool,
}

/// What a submission did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Submission {
    /// Every run is done, or queued or running on Slurm.
    Nothing {
        /// Runs done.
        done: usize,
        /// Runs queued or running.
        busy: usize,
    },
    /// The script was written and not submitted.
    Written {
        /// The sbatch script.
        script: std::path::PathBuf,
        /// Its array tasks.
        tasks: usize,
    },
    /// The script was submitted as job `job`.
    Submitted {
        /// Slurm's job id.
        job: String,
        /// The sbatch script.
        script: std::path::PathBuf,
        /// Its array tasks.
        tasks: usize,
    },
}

/// What a Slurm array task is doing, by `<job>_<index>`.
pub type Live = HashMap<String, RunState>;

/// The live array tasks of this user, from `squeue`; `None` where squeue
/// is not installed.
pub fn live_tasks() -> Option<Live> {
    let output = Command::new("squeue")
        .args(["--noheader", "--array", "--me", "--format=%i %T"])
        .output()
        .ok()?;
    if !output.status.success() {
        return None;
    }
    let mut live = HashMap::new();
    for line in String::from_utf8_lossy(&output.stdout).lines() {
        let mut parts = line.split_whitespace();
        let (Some(id), Some(state)) = (parts.next(), parts.next()) else {
            continue;
        };
        let state = match state {
            "PENDING" | "REQUEUED" | "SUSPENDED" => RunState::Queued,
            _ => RunState::Running,
        };
        live.insert(id.to_string(), state);
    }
    Some(live)
}

/// Final states of array tasks from `sacct`, where accounting is on:
/// `FAILED`, `CANCELLED`, `TIMEOUT`, `OUT_OF_MEMORY`, … by `<job>_<index>`.
pub fn finished_tasks(jobs: &[&str]) -> HashMap<String, String> {
    if jobs.is_empty() {
        return HashMap::new();
    }
    let output = Command::new("sacct")
        .args([
            "--noheader",
            "--parsable2",
            "--format=JobID,State",
            "--jobs",
        ])
        .arg(jobs.join(","))
        .output();
    let Ok(output) = output else {
        return HashMap::new();
    };
    if !output.status.success() {
        return HashMap::new();
    }
    String::from_utf8_lossy(&output.stdout)
        .lines()
        .filter_map(|line| {
            let (id, state) = line.split_once('|')?;
            (!id.contains('.')).then(|| (id.to_string(), state.to_string()))
        })
        .collect()
}

/// Writes the job-array script for every run of `manifest` that is neither
/// done nor queued or running on Slurm, and submits it (unless
/// `no_submit`). Records each run's array task in the manifest.
pub fn submit(
    grid_dir: &Path,
    manifest: &mut Manifest,
    worker: &WorkerProgram,
    options: &SlurmOptions,
) -> anyhow::Result<Submission> {
    let live = live_tasks();
    if live.is_none() && !options.no_submit {
        anyhow::bail!(
            "`squeue` does not answer here, so this is not a Slurm login node (or Slurm is down); \
             writing the job script without submitting it (`no_submit`) needs no Slurm"
        );
    }
    let live = live.unwrap_or_default();
    let mut todo = Vec::new();
    let mut busy = 0;
    for (i, entry) in manifest.runs.iter_mut().enumerate() {
        let seen = run_state::observe(&grid_dir.join(&entry.id), &entry.config_hash);
        entry.state = seen.state;
        if seen.state == RunState::Done {
            continue;
        }
        if let Some(state) = entry.slurm_task.as_ref().and_then(|t| live.get(t)) {
            entry.state = *state;
            busy += 1;
            continue;
        }
        todo.push(i);
    }
    if todo.is_empty() {
        manifest.write(grid_dir)?;
        return Ok(Submission::Nothing {
            done: manifest.runs.len() - busy,
            busy,
        });
    }
    let threads = todo
        .iter()
        .map(|&i| manifest.runs[i].threads)
        .max()
        .unwrap_or(1);
    let cpus = options.cpus_per_run.unwrap_or(threads);
    if cpus < threads {
        anyhow::bail!(
            "cpus_per_run {cpus} is fewer than the runs' train.threads ({threads}); give \
             cpus_per_run {threads} or lower train.threads in the grid's `set`"
        );
    }
    let ids: Vec<String> = todo.iter().map(|&i| manifest.runs[i].id.clone()).collect();
    let folder = grid_dir.join("slurm");
    std::fs::create_dir_all(&folder)?;
    let number = std::fs::read_dir(&folder)?
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".sbatch"))
        .count()
        + 1;
    let script_path = folder.join(format!("submit-{number}.sbatch"));
    let script = script(&manifest.name, grid_dir, worker, &ids, cpus, options);
    std::fs::write(&script_path, script)?;
    if options.no_submit {
        manifest.write(grid_dir)?;
        return Ok(Submission::Written {
            script: script_path,
            tasks: ids.len(),
        });
    }
    // A submission that fails leaves the folder as it was before, but for
    // grid.json (every run pending), so `aec grid status` reads it.
    let refused = |why: String| -> anyhow::Error {
        let _ = std::fs::remove_file(&script_path);
        if let Err(e) = manifest.write(grid_dir) {
            return anyhow::anyhow!("{why}; writing grid.json failed too: {e}");
        }
        anyhow::anyhow!("{why}")
    };
    let output = match Command::new("sbatch")
        .arg("--parsable")
        .arg(&script_path)
        .output()
    {
        Ok(output) => output,
        Err(e) => return Err(refused(format!("running sbatch: {e}"))),
    };
    if !output.status.success() {
        let answer = String::from_utf8_lossy(&output.stderr).trim().to_string();
        let hint = if answer.to_lowercase().contains("partition") {
            " (`sinfo --summarize` lists this cluster's partitions; give one with `partition`)"
        } else {
            ""
        };
        return Err(refused(format!(
            "sbatch refused the grid's job script: {answer}{hint}; nothing was submitted"
        )));
    }
    let answer = String::from_utf8_lossy(&output.stdout);
    let job = answer
        .trim()
        .split(';')
        .next()
        .unwrap_or_default()
        .to_string();
    if job.is_empty() || !job.chars().all(|c| c.is_ascii_digit()) {
        return Err(refused(format!(
            "sbatch answered `{}`, not a job id; whether a job was queued is unknown \
             (`squeue --me` shows it)",
            answer.trim()
        )));
    }
    for (index, &i) in todo.iter().enumerate() {
        let entry = &mut manifest.runs[i];
        entry.slurm_task = Some(format!("{job}_{index}"));
        entry.state = RunState::Queued;
    }
    manifest.write(grid_dir)?;
    Ok(Submission::Submitted {
        job,
        script: script_path,
        tasks: ids.len(),
    })
}

/// The sbatch script: an array over `ids`, each task running `worker`
/// with its output appended to the run's `train.log`.
pub fn script(
    name: &str,
    grid_dir: &Path,
    worker: &WorkerProgram,
    ids: &[String],
    cpus: usize,
    options: &SlurmOptions,
) -> String {
    let throttle = options.throttle.unwrap_or(ids.len()).max(1);
    let mut s = String::from("#!/usr/bin/env bash\n");
    s.push_str(&format!("#SBATCH --job-name=aec-{name}\n"));
    s.push_str(&format!("#SBATCH --array=0-{}%{throttle}\n", ids.len() - 1));
    s.push_str(&format!("#SBATCH --cpus-per-task={cpus}\n"));
    s.push_str("#SBATCH --ntasks=1\n");
    if let Some(partition) = &options.partition {
        s.push_str(&format!("#SBATCH --partition={partition}\n"));
    }
    if let Some(time) = &options.time {
        s.push_str(&format!("#SBATCH --time={time}\n"));
    }
    // Slurm's own messages (before the run's log opens) go beside the
    // script. An #SBATCH path cannot be quoted: `aec grid` refuses grid
    // folders with spaces.
    s.push_str(&format!(
        "#SBATCH --output={}\n",
        grid_dir.join("slurm").join("%A_%a.out").display()
    ));
    s.push_str(
        "# Written by `aec grid --backend slurm`; resubmitting the grid resumes and skips.\n",
    );
    s.push_str("set -euo pipefail\n");
    s.push_str(&format!(
        "grid={}\n",
        shell_quote(&grid_dir.display().to_string())
    ));
    let program = std::iter::once(worker.program.as_os_str())
        .chain(worker.args.iter().map(|a| a.as_os_str()))
        .map(|a| shell_quote(&a.to_string_lossy()))
        .collect::<Vec<_>>();
    s.push_str(&format!("worker=({})\n", program.join(" ")));
    s.push_str("runs=(\n");
    for id in ids {
        s.push_str(&format!("    {}\n", shell_quote(id)));
    }
    s.push_str(")\n");
    s.push_str("run=\"${runs[$SLURM_ARRAY_TASK_ID]}\"\n");
    s.push_str("mkdir -p \"$grid/$run\"\n");
    s.push_str("echo \"== slurm job ${SLURM_ARRAY_JOB_ID}_${SLURM_ARRAY_TASK_ID} on $(hostname)\" >>\"$grid/$run/train.log\"\n");
    s.push_str("exec \"${worker[@]}\" \"$grid\" \"$run\" >>\"$grid/$run/train.log\" 2>&1\n");
    s
}

/// `'text'` with embedded quotes escaped, for bash.
fn shell_quote(text: &str) -> String {
    format!("'{}'", text.replace('\'', r"'\''"))
}
