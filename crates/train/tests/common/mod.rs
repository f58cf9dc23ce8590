//! What the training crate's integration tests on the native presets
//! share. Each test binary uses some of it.
#![allow(dead_code)]

use std::path::PathBuf;

/// References every plugin crate the presets use, so the linker keeps their
/// registrations in the test binary.
pub fn link_plugins() {
    aec_plugins::link_all();
}

/// The `point_run` preset of `algorithm`.
pub fn preset(algorithm: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/configs/point_run")
        .join(format!("{algorithm}.yaml"))
}

/// The preset of `algorithm` for the native task `task`.
pub fn task_preset(task: &str, algorithm: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/configs")
        .join(task)
        .join(format!("{algorithm}.yaml"))
}
