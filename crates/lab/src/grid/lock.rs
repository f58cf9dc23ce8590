//! A lock file that names its holder (`<host> <pid>`), so that two pools
//! never run one grid and two processes never train into one run folder.
//! A lock whose holder is gone (killed with SIGKILL, or on another node
//! that Slurm says no longer runs it) is taken over.

use std::io::Write as _;
use std::path::{Path, PathBuf};

/// Held while it lives; removed when dropped.
#[derive(Debug)]
pub struct PidLock {
    path: PathBuf,
}

impl PidLock {
    /// Takes the lock at `path`; `what` says in the error what holds it
    /// (`another aec grid is running this grid`).
    pub fn take(path: &Path, what: &str) -> anyhow::Result<PidLock> {
        let me = format!("{} {}", host(), std::process::id());
        for _ in 0..2 {
            match std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(path)
            {
                Ok(mut file) => {
                    write!(file, "{me}")?;
                    return Ok(PidLock {
                        path: path.to_path_buf(),
                    });
                }
                Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                    let holder = std::fs::read_to_string(path).unwrap_or_default();
                    if let Some(pid) = live_local_holder(&holder) {
                        anyhow::bail!(
                            "{what} (process {pid}, lock {}); wait for it, or stop it first (`kill {pid}` \
                             writes its checkpoint)",
                            path.display()
                        );
                    }
                    // Its holder is gone: take it over.
                    std::fs::remove_file(path)?;
                }
                Err(e) => return Err(anyhow::anyhow!("{}: {e}", path.display())),
            }
        }
        anyhow::bail!("{}: could not take the lock", path.display())
    }
}

impl Drop for PidLock {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.path);
    }
}

/// The holder's pid when it runs on this host and is alive.
fn live_local_holder(holder: &str) -> Option<u32> {
    let (holder_host, pid) = holder.trim().split_once(' ')?;
    let pid: u32 = pid.parse().ok()?;
    (holder_host == host() && Path::new(&format!("/proc/{pid}")).exists()).then_some(pid)
}

fn host() -> String {
    std::fs::read_to_string("/proc/sys/kernel/hostname")
        .map(|h| h.trim().to_string())
        .unwrap_or_else(|_| "localhost".into())
}
