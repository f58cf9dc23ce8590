//! What the end-to-end tests share: the `aec` binary of this build, its
//! output, a run's metrics without timing, a grid's status, the native
//! presets, and the lock around libtorch's global generator.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The `aec` binary of this build and profile: `target/<profile>/aec`,
/// beside the folder of this test binary (`target/<profile>/deps/`).
/// `cargo test --workspace` (and nextest) build it, for `aec-cli`'s own
/// tests; `cargo test -p aec-tests` alone does not, and this says so.
pub fn aec_binary() -> PathBuf {
    let exe = std::env::current_exe().expect("the test binary's path");
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .expect("a test binary lives in target/<profile>/deps");
    let binary = profile_dir.join("aec");
    assert!(
        binary.is_file(),
        "{} is missing: build it first (`cargo build -p aec-cli`, or run the tests with \
         `cargo test --workspace`)",
        binary.display()
    );
    binary
}

/// This build's `aec`.
pub fn aec() -> Command {
    Command::new(aec_binary())
}

/// References every plugin crate the presets use, so the linker keeps their
/// registrations in the test binary.
pub fn link_plugins() {
    aec_plugins::link_all();
}

pub use aec_testing::{preset, task_preset, torch_generator};

/// stdout then stderr, for assertions and their messages.
pub fn text(output: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&output.stdout),
        String::from_utf8_lossy(&output.stderr)
    )
}

/// The lines of a run's `metrics.csv` without the timing column, which
/// differs from run to run.
pub fn metrics_without_timing(run: &Path) -> Vec<String> {
    let body = std::fs::read_to_string(run.join("metrics.csv")).unwrap();
    let header: Vec<&str> = body.lines().next().unwrap().split(',').collect();
    let timing = header
        .iter()
        .position(|c| *c == "perf/steps_per_s")
        .unwrap();
    body.lines()
        .map(|line| {
            let mut cells: Vec<&str> = line.split(',').collect();
            cells.remove(timing);
            cells.join(",")
        })
        .collect()
}

/// `aec grid status --json GRID_DIR`.
pub fn grid_status(dir: &Path) -> serde_json::Value {
    let out = aec()
        .args(["grid", "status", "--json"])
        .arg(dir)
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", text(&out));
    serde_json::from_slice(&out.stdout).unwrap()
}
