//! What a run's folder says about it: finished, failed, resumable, or not
//! (yet) started. Both backends and `aec grid status` read runs this way.

use std::path::{Path, PathBuf};

use super::manifest::RunState;

/// The file a grid run leaves when it fails: the error, for `aec grid
/// status`; removed when the run is tried again.
pub const FAILURE_FILE: &str = "failed.txt";

/// A run folder as seen now.
#[derive(Clone, Debug, PartialEq)]
pub struct Observation {
    /// `Pending`, `Interrupted`, `Done` or `Failed`: what the folder shows;
    /// whether it is running is for the caller to say.
    pub state: RunState,
    /// The last logged step.
    pub step: Option<u64>,
    /// Why it failed.
    pub detail: Option<String>,
    /// Its `config.yaml` is not the one the grid plans: never overwritten.
    pub config_changed: bool,
}

/// Reads `dir`, the folder of a run whose resolved config hashes to
/// `planned_hash`.
pub fn observe(dir: &Path, planned_hash: &str) -> Observation {
    let step = last_logged_step(dir);
    let failed = |detail: String, config_changed: bool| Observation {
        state: RunState::Failed,
        step,
        detail: Some(detail),
        config_changed,
    };
    if let Ok(config) = std::fs::read_to_string(dir.join("config.yaml")) {
        // As written, for a plan made by the build that wrote it; resolved
        // by this build, so that a key added since the run was written
        // (with the default that keeps the old behaviour) does not set a
        // finished run apart from a plan made now.
        let written = super::plan::config_hash(&config);
        let resolved = resolved_by_this_build(config);
        let found = super::plan::config_hash(&resolved);
        if found != planned_hash && written != planned_hash {
            return failed(format!(
                "its config.yaml (hash {found}) is not the grid's (hash {planned_hash}): the grid \
                 file or its preset changed since it ran; restore them, or remove {} to run it anew",
                dir.display()
            ), true);
        }
    }
    match aec_train::Summary::read(dir) {
        Ok(Some(summary)) => {
            return Observation {
                state: RunState::Done,
                step: Some(summary.steps),
                detail: None,
                config_changed: false,
            }
        }
        // A summary that does not read is no finished run: reported, never
        // counted as done (nor tabulated).
        Err(e) => {
            return failed(
                format!(
                    "{e}; the run is not counted as done: running the grid again moves \
                     the file aside and evaluates the run anew from its final checkpoint"
                ),
                false,
            )
        }
        Ok(None) => {}
    }
    if let Ok(text) = std::fs::read_to_string(dir.join(FAILURE_FILE)) {
        return failed(text.trim().to_string(), false);
    }
    // An interrupted run continues from its newest checkpoint, which may be
    // ahead of its last logged row: that is the step it stopped at.
    match latest_checkpoint(dir) {
        Some(at) => Observation {
            state: RunState::Interrupted,
            step: Some(at),
            detail: None,
            config_changed: false,
        },
        None => Observation {
            state: RunState::Pending,
            step,
            detail: None,
            config_changed: false,
        },
    }
}

/// A `config.yaml` as this build resolves it, defaults filled in (so that a
/// key added since the run was written, whose default keeps the old
/// behaviour, does not set it apart); as written where it does not load.
pub fn resolved_by_this_build(written: String) -> String {
    load_written(&written).map_or(written, |c| c.to_yaml())
}

/// A run folder's `config.yaml` text, loaded by this build.
fn load_written(text: &str) -> aec_core::Result<aec_core::config::RunConfig> {
    aec_core::config::load(
        aec_core::config::Source::Text {
            name: "config.yaml",
            text,
        },
        &[],
    )
}

/// A run folder that a grid extends: its config differs from the plan only
/// in keys a resumed run may change ([`aec_train::RESUMABLE_KEYS`]), such
/// as a larger `train.steps`.
#[derive(Debug)]
pub struct Extension {
    dir: PathBuf,
    id: String,
    /// The planned config, as `config.yaml` holds it after the extension.
    planned_yaml: String,
    /// The keys that change, `key (was → is)`.
    pub changes: Vec<String>,
}

impl Extension {
    /// The run's id.
    pub fn id(&self) -> &str {
        &self.id
    }

    /// Writes the planned config into the folder and moves a finished
    /// run's `summary.json` aside (to `summary-step<N>.json`): the run is
    /// then an interrupted one that resumes to the new budget, and its
    /// earlier final evaluation is kept.
    pub fn apply(self) -> anyhow::Result<()> {
        // Never under a process that still trains the run (a Slurm task, a
        // worker a killed pool left): it would end at the old budget.
        let _lock = super::lock::PidLock::take(
            &self.dir.join(aec_train::run_dir::GRID_LOCK),
            &format!(
                "{} is being trained by another process; it is extended once it stops",
                self.id
            ),
        )?;
        let summary = self.dir.join(aec_train::run_dir::SUMMARY);
        if let Ok(Some(finished)) = aec_train::Summary::read(&self.dir) {
            let kept = self
                .dir
                .join(format!("summary-step{}.json", finished.steps));
            std::fs::rename(&summary, &kept)
                .map_err(|e| anyhow::anyhow!("{}: {e}", summary.display()))?;
        }
        aec_train::run_dir::write_atomic(
            &self.dir.join(aec_train::run_dir::CONFIG),
            self.planned_yaml.as_bytes(),
        )?;
        eprintln!("{}: extended ({})", self.id, self.changes.join(", "));
        Ok(())
    }
}

/// Whether the run in `dir`, whose config differs from `planned`, can be
/// extended to it (run `id` of its grid): only resumable keys differ, and it has a checkpoint to
/// resume from. The error names the keys that differ (`key: was → is`).
pub fn extension(
    dir: &Path,
    id: &str,
    planned: &aec_core::config::RunConfig,
) -> Result<Extension, String> {
    let text = std::fs::read_to_string(dir.join(aec_train::run_dir::CONFIG))
        .map_err(|e| format!("its config.yaml does not read: {e}"))?;
    let found = load_written(&text).map_err(|e| format!("its config.yaml does not load: {e}"))?;
    let (resumable, fixed) = aec_train::resumable_split(&found, planned);
    let describe = |changes: Vec<aec_train::Change>| {
        changes
            .into_iter()
            .map(|(key, was, is)| format!("{key} ({was} → {is})"))
            .collect::<Vec<_>>()
    };
    if !fixed.is_empty() {
        return Err(format!("differs in {}", describe(fixed).join(", ")));
    }
    let Some(at) = latest_checkpoint(dir) else {
        return Err(format!(
            "differs in {}, which a resumed run may change, but it has no checkpoint to resume from",
            describe(resumable).join(", ")
        ));
    };
    if at > planned.train.steps as u64 {
        return Err(format!(
            "its checkpoint is at step {at}, beyond the planned train.steps {}",
            planned.train.steps
        ));
    }
    Ok(Extension {
        id: id.to_string(),
        dir: dir.to_path_buf(),
        planned_yaml: planned.to_yaml(),
        changes: describe(resumable),
    })
}

/// The step of the newest complete checkpoint of the run in `dir`.
pub fn latest_checkpoint(dir: &Path) -> Option<u64> {
    aec_train::checkpoint::steps(dir)
        .ok()
        .and_then(|steps| steps.into_iter().max())
}

/// Whether the run in `dir` holds a complete checkpoint folder.
pub fn has_checkpoint(dir: &Path) -> bool {
    aec_train::checkpoint::steps(dir).is_ok_and(|steps| !steps.is_empty())
}

/// The first column of the last row of `dir/metrics.csv`.
pub fn last_logged_step(dir: &Path) -> Option<u64> {
    let row = last_metrics_row(dir)?;
    row.get("step")?.parse().ok()
}

/// The last row of `dir/metrics.csv` as (column, value) pairs, reading only
/// the file's tail: the progress display calls it every second.
pub fn last_metrics_row(dir: &Path) -> Option<std::collections::HashMap<String, String>> {
    use std::io::{Read, Seek, SeekFrom};
    let mut file = std::fs::File::open(dir.join("metrics.csv")).ok()?;
    let mut header = String::new();
    {
        let mut reader = std::io::BufReader::new(&mut file);
        std::io::BufRead::read_line(&mut reader, &mut header).ok()?;
    }
    let len = file.metadata().ok()?.len();
    let tail_start = len.saturating_sub(16 * 1024);
    file.seek(SeekFrom::Start(tail_start)).ok()?;
    let mut tail = String::new();
    file.read_to_string(&mut tail).ok()?;
    // Only whole lines: the last one may be half written.
    let complete = tail.rsplit_once('\n').map(|(done, _)| done)?;
    let last = complete.lines().last()?;
    if last == header.trim_end() || last.starts_with("step,") {
        return None;
    }
    let names = header.trim_end().split(',');
    Some(
        names
            .zip(last.split(','))
            .map(|(n, v)| (n.to_string(), v.to_string()))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The embedded default config as this build resolves it, and its hash.
    fn planned() -> (String, String) {
        crate::link_builtin_plugins();
        let config = aec_core::config::load(
            aec_core::config::Source::Text {
                name: "default",
                text: crate::DEFAULT_CONFIG,
            },
            &[],
        )
        .unwrap()
        .to_yaml();
        let hash = super::super::plan::config_hash(&config);
        (config, hash)
    }

    fn finished_run(config: &str) -> tempfile::TempDir {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("config.yaml"), config).unwrap();
        // The fields every summary has; the rest read with defaults.
        let eval = r#"{"return_mean": 1.0, "cost_mean": 0.0}"#;
        std::fs::write(
            dir.path().join("summary.json"),
            format!(r#"{{"steps": 10, "eval": {eval}}}"#),
        )
        .unwrap();
        dir
    }

    #[test]
    fn a_run_written_before_a_key_existed_is_still_the_grids() {
        let (config, hash) = planned();
        // A build without `train.precision` wrote no such line.
        let older: String = config
            .lines()
            .filter(|l| l.trim() != "precision: fp32")
            .map(|l| format!("{l}\n"))
            .collect();
        assert_ne!(older, config, "the default config has no precision line");
        let dir = finished_run(&older);
        let seen = observe(dir.path(), &hash);
        assert_eq!(seen.state, RunState::Done, "{:?}", seen.detail);
    }

    #[test]
    fn a_run_with_another_value_is_not_the_grids() {
        let (config, hash) = planned();
        let other = config.replace("precision: fp32", "precision: bf16");
        let dir = finished_run(&other);
        let seen = observe(dir.path(), &hash);
        assert_eq!(seen.state, RunState::Failed);
        assert!(seen.config_changed);
    }
}
