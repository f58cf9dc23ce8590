//! What a run's folder says about it: finished, failed, resumable, or not
//! (yet) started. Both backends and `aec grid status` read runs this way.

use std::path::Path;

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
        let resolved = aec_core::config::load(
            aec_core::config::Source::Text {
                name: "config.yaml",
                text: &config,
            },
            &[],
        )
        .map_or(config, |c| c.to_yaml());
        let found = super::plan::config_hash(&resolved);
        if found != planned_hash && written != planned_hash {
            return failed(format!(
                "its config.yaml (hash {found}) is not the grid's (hash {planned_hash}): the grid \
                 file or its preset changed since it ran; restore them, or remove {} to run it anew",
                dir.display()
            ), true);
        }
    }
    if dir.join("summary.json").is_file() {
        return Observation {
            state: RunState::Done,
            step,
            detail: None,
            config_changed: false,
        };
    }
    if let Ok(text) = std::fs::read_to_string(dir.join(FAILURE_FILE)) {
        return failed(text.trim().to_string(), false);
    }
    let state = if has_checkpoint(dir) {
        RunState::Interrupted
    } else {
        RunState::Pending
    };
    Observation {
        state,
        step,
        detail: None,
        config_changed: false,
    }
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
        std::fs::write(dir.path().join("summary.json"), "{}").unwrap();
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
