//! The run directory: `config.yaml`, `metrics.csv`, `tb/`, `summary.json`,
//! and `videos/` when `train.video_every` asks for them.

use std::io::Write;
use std::path::{Path, PathBuf};

use aec_core::{Error, Result};

/// The resolved config a run was trained with.
pub const CONFIG: &str = "config.yaml";

/// The metrics log, one row per logged step.
pub const METRICS: &str = "metrics.csv";

/// What a finished run reports ([`crate::Summary`]).
pub const SUMMARY: &str = "summary.json";

/// The folder of checkpoints.
pub const CHECKPOINTS: &str = crate::checkpoint::FOLDER;

/// The folder of TensorBoard event files.
pub const TENSORBOARD: &str = "tb";

/// The folder of `train.video_every`'s videos.
pub const VIDEOS: &str = "videos";

/// The video `train.video_every` writes at step `step`:
/// `videos/step-<step>.gif`.
pub fn video(run_dir: &Path, step: u64) -> PathBuf {
    run_dir.join(VIDEOS).join(format!("step-{step}.gif"))
}

/// The log of a grid's run, kept in its folder by `aec grid` (the run's
/// output, appended to across resumptions).
pub const GRID_LOG: &str = "train.log";

/// The lock `aec grid` holds in a run's folder while it trains it.
pub const GRID_LOCK: &str = "run.lock";

/// Creates `dir` for a new run; refuses one that already holds files (other
/// than a grid's [`GRID_LOG`] and [`GRID_LOCK`]), so an earlier run is
/// never overwritten.
pub fn create(dir: &Path) -> Result<PathBuf> {
    if dir.exists() {
        let entries = std::fs::read_dir(dir).map_err(|e| Error::io(dir, e))?;
        let mut others = entries.filter(|e| {
            e.as_ref().map_or(true, |e| {
                e.file_name() != GRID_LOG && e.file_name() != GRID_LOCK
            })
        });
        if others.next().is_some() {
            return Err(Error::io(
                dir,
                std::io::Error::new(
                    std::io::ErrorKind::AlreadyExists,
                    "already holds files; choose another --out or remove it",
                ),
            ));
        }
    }
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    Ok(dir.to_path_buf())
}

/// Creates and returns the first free folder of `base`, `base-2`,
/// `base-3`, …: each `create_dir` either makes the folder or fails because
/// another run has it, so two runs started at once never share one. The
/// folder is empty, which [`create`] accepts.
pub fn claim(base: &Path) -> Result<PathBuf> {
    if let Some(parent) = base.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
    }
    for n in 1u32.. {
        let candidate = match n {
            1 => base.to_path_buf(),
            n => PathBuf::from(format!("{}-{n}", base.display())),
        };
        match std::fs::create_dir(&candidate) {
            Ok(()) => return Ok(candidate),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(Error::io(&candidate, e)),
        }
    }
    unreachable!("some suffix is free")
}

/// The `config.yaml` of the run directory `dir`; an error saying which
/// when `dir` does not exist or is no run directory. `aec resume` and
/// `aec eval` word the problem alike.
pub fn existing(dir: &Path) -> Result<PathBuf> {
    let reason = if !dir.exists() {
        "it does not exist"
    } else if !dir.is_dir() {
        "it is a file, not a folder"
    } else if !dir.join(CONFIG).is_file() {
        "it has no config.yaml (a run directory holds config.yaml, metrics.csv and checkpoints/)"
    } else {
        return Ok(dir.join(CONFIG));
    };
    Err(Error::NotARunDirectory {
        path: dir.to_path_buf(),
        reason,
    })
}

/// Writes `contents` to `path` atomically: a temporary file in the same
/// folder, flushed to disk, then renamed over `path`.
pub fn write_atomic(path: &Path, contents: &[u8]) -> Result<()> {
    // `<name>.tmp`, the whole name kept: `table.md` and `table.svg` written
    // at once never share a temporary file.
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".tmp");
    let tmp = path.with_file_name(name);
    let mut file = std::fs::File::create(&tmp).map_err(|e| Error::io(&tmp, e))?;
    file.write_all(contents).map_err(|e| Error::io(&tmp, e))?;
    file.sync_all().map_err(|e| Error::io(&tmp, e))?;
    std::fs::rename(&tmp, path).map_err(|e| Error::io(path, e))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_directory_with_files_is_refused_and_an_empty_one_accepted() {
        let dir = tempfile::tempdir().unwrap();
        let run = dir.path().join("run");
        create(&run).unwrap();
        write_atomic(&run.join("summary.json"), b"{}").unwrap();
        assert_eq!(std::fs::read(run.join("summary.json")).unwrap(), b"{}");
        let err = create(&run).unwrap_err().to_string();
        assert!(err.contains("already holds files"), "{err}");
        assert!(!run.join("summary.json.tmp").exists());
    }

    #[test]
    fn claims_take_the_first_free_suffix() {
        let dir = tempfile::tempdir().unwrap();
        let base = dir.path().join("runs/sac");
        assert_eq!(claim(&base).unwrap(), base);
        assert_eq!(claim(&base).unwrap(), dir.path().join("runs/sac-2"));
        assert_eq!(claim(&base).unwrap(), dir.path().join("runs/sac-3"));
        create(&base).unwrap();
    }

    #[test]
    fn a_missing_path_a_file_and_a_folder_without_config_are_told_apart() {
        let dir = tempfile::tempdir().unwrap();
        let missing = existing(&dir.path().join("nope")).unwrap_err().to_string();
        assert!(missing.contains("does not exist"), "{missing}");
        std::fs::write(dir.path().join("file"), b"").unwrap();
        let file = existing(&dir.path().join("file")).unwrap_err().to_string();
        assert!(file.contains("is a file"), "{file}");
        let empty = existing(dir.path()).unwrap_err().to_string();
        assert!(empty.contains("has no config.yaml"), "{empty}");
        std::fs::write(dir.path().join("config.yaml"), b"seed: 0").unwrap();
        assert_eq!(
            existing(dir.path()).unwrap(),
            dir.path().join("config.yaml")
        );
    }
}
