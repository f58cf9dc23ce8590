//! What the agents crate's integration tests on the native presets share.

use std::path::PathBuf;

/// References every plugin crate the presets use, so the linker keeps their
/// registrations in the test binary.
pub fn link_plugins() {
    aec_plugin_basic::link();
    aec_plugin_aec::link();
    aec_plugin_pid::link();
    aec_plugin_fcb::link();
    aec_plugin_tqc::link();
    aec_envs::link();
}

/// The `point_run` preset of `algorithm`.
pub fn preset(algorithm: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/configs/point_run")
        .join(format!("{algorithm}.yaml"))
}
