//! The registered plugins, as `aec plugins` and `aec.plugins()` list them.

use aec_core::registry::{self, Role};
use serde::Serialize;

/// One registered plugin, as `aec plugins --json` lists it.
#[derive(Debug, Serialize)]
pub struct Listed {
    pub role: Role,
    pub name: &'static str,
    pub summary: &'static str,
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
