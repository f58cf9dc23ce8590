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

/// libtorch's generator is global, and the tests of a binary run in
/// parallel threads: a test that seeds it and draws networks (every
/// `aec_train::train` does) holds this lock, so that one run's seed and its
/// draws are not interleaved with another's and each run is the same on
/// every try.
static TORCH_GENERATOR: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Takes [`TORCH_GENERATOR`]; a test that panicked while holding it does not
/// poison it for the others.
pub fn torch_generator() -> std::sync::MutexGuard<'static, ()> {
    TORCH_GENERATOR
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}
