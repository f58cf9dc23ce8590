//! Helpers the grid, plot and table tests share: the binary, its output,
//! a run's metrics without timing, a grid's status.
#![allow(dead_code)] // each test file uses a part

use std::path::Path;
use std::process::{Command, Output};

/// This build's `aec`.
pub fn aec() -> Command {
    Command::new(env!("CARGO_BIN_EXE_aec"))
}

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
