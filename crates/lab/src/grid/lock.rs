//! A lock that dies with its holder, so that two pools never run one grid
//! and two processes never train into one run folder.
//!
//! The lock is the kernel's advisory lock on the file (`flock`, through
//! [`std::fs::File::try_lock`]): the kernel releases it when its holder
//! exits, however it exits (SIGKILL included), so a lock is never taken
//! as held by a dead process, a zombie or an unrelated process that reused
//! its pid. The file itself stays; it holds `<host> <pid>` of the last
//! holder, only for the message that names who holds it.
//!
//! On a shared file system, a lock is only as good as the file system's
//! locking across nodes (NFSv4 and Lustre honour it; a mount with `nolock`
//! does not). A Slurm grid does not depend on it alone: a run whose array
//! task `squeue` still lists is never submitted again.

use std::fs::{File, TryLockError};
use std::io::{Read as _, Seek as _, Write as _};
use std::path::{Path, PathBuf};

/// Held while it lives: the open file whose lock the kernel holds.
#[derive(Debug)]
pub struct PidLock {
    // Closing the file releases the lock.
    _file: File,
    path: PathBuf,
}

impl PidLock {
    /// Takes the lock at `path`; `what` says in the error what holds it
    /// (`another aec grid is running this grid`).
    pub fn take(path: &Path, what: &str) -> anyhow::Result<PidLock> {
        let error = |e: std::io::Error| anyhow::anyhow!("{}: {e}", path.display());
        let mut file = std::fs::OpenOptions::new()
            .read(true)
            .write(true)
            .create(true)
            .truncate(false)
            .open(path)
            .map_err(error)?;
        match file.try_lock() {
            Ok(()) => {}
            Err(TryLockError::WouldBlock) => {
                let mut holder = String::new();
                let _ = file.read_to_string(&mut holder);
                let holder = holder.trim();
                let (who, stop) = match holder.split_once(' ') {
                    Some((host, pid)) => (
                        format!("process {pid} on {host}"),
                        format!(
                            "; wait for it, or stop it first (`kill {pid}` writes its checkpoint)"
                        ),
                    ),
                    None => ("a process".to_string(), "; wait for it".to_string()),
                };
                anyhow::bail!("{what} ({who}, lock {}){stop}", path.display());
            }
            Err(TryLockError::Error(e)) => return Err(error(e)),
        }
        file.set_len(0).map_err(error)?;
        file.rewind().map_err(error)?;
        write!(file, "{} {}", host(), std::process::id()).map_err(error)?;
        file.flush().map_err(error)?;
        Ok(PidLock {
            _file: file,
            path: path.to_path_buf(),
        })
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

fn host() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .map(|h| h.trim().to_string())
        .unwrap_or_else(|_| "localhost".into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_held_lock_refuses_a_second_holder_and_names_the_first() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("run.lock");
        let held = PidLock::take(&path, "busy").unwrap();
        let err = PidLock::take(&path, "busy").unwrap_err().to_string();
        assert!(
            err.contains(&format!("process {}", std::process::id())),
            "{err}"
        );
        drop(held);
        PidLock::take(&path, "busy").unwrap();
    }

    #[test]
    fn a_lock_whose_holder_was_killed_is_free_at_once() {
        // A child that takes the lock with flock(1) and is killed with
        // SIGKILL: the kernel releases the lock as the child dies, while
        // the file still names a holder.
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("run.lock");
        std::fs::write(&path, "somewhere 1").unwrap();
        // The shell opens the file without truncating it, takes the lock on
        // that descriptor with flock(1), says so, and becomes `sleep`, which
        // keeps the descriptor: the lock lives exactly as long as the child.
        let mut child = std::process::Command::new("sh")
            .args([
                "-c",
                r#"exec 9>>"$0"; flock --exclusive 9; echo locked; exec sleep 20"#,
            ])
            .arg(&path)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::null())
            .spawn()
            .expect("sh and flock(1) from util-linux");
        let mut said = String::new();
        std::io::BufRead::read_line(
            &mut std::io::BufReader::new(child.stdout.take().unwrap()),
            &mut said,
        )
        .unwrap();
        assert_eq!(said.trim(), "locked");
        assert!(
            PidLock::take(&path, "busy").is_err(),
            "the child holds the lock"
        );
        child.kill().unwrap();
        child.wait().unwrap();
        let lock = PidLock::take(&path, "busy").unwrap();
        let text = std::fs::read_to_string(lock.path()).unwrap();
        assert!(
            text.ends_with(&format!(" {}", std::process::id())),
            "{text}"
        );
    }
}
