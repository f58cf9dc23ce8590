//! The registered plugins, as `aec plugins` and `aec.plugins()` list them.

use aec_core::registry::{self, Role};
use serde::Serialize;

/// One registered plugin, as `aec plugins --json` lists it.
#[derive(Debug, Serialize)]
pub struct Listed {
    /// The role it fills.
    pub role: Role,
    /// The `type` name in YAML.
    pub name: &'static str,
    /// One line on what it does.
    pub summary: &'static str,
    /// Its default config, as YAML.
    pub default_yaml: String,
}

/// Every registered plugin, in the registry's order.
pub fn listing() -> Vec<Listed> {
    registry::entries()
        .into_iter()
        .map(|e| Listed {
            role: e.role,
            name: e.name,
            summary: e.summary,
            default_yaml: serde_yaml_ng::to_string(&(e.default_config)()).unwrap_or_default(),
        })
        .collect()
}
