//! What the training crate's integration tests on the native presets
//! share. Each test binary uses some of it.
#![allow(dead_code)]

/// References every plugin crate the presets use, so the linker keeps their
/// registrations in the test binary.
pub fn link_plugins() {
    aec_plugins::link_all();
}

// Each test binary uses some of them.
#[allow(unused_imports)]
pub use aec_testing::{preset, task_preset, torch_generator};
