//! Paths of the preset configs, for examples and tests.

use std::path::PathBuf;

/// `examples/configs/<task>/<algorithm>.yaml`.
pub fn preset(task: &str, algorithm: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("configs")
        .join(task)
        .join(format!("{algorithm}.yaml"))
}
