//! `aec plugins [--json]`.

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

/// Prints every registered plugin, grouped by role.
pub fn run(json: bool) -> anyhow::Result<()> {
    let listed = listing();
    if json {
        out!("{}", serde_json::to_string_pretty(&listed)?);
        return Ok(());
    }
    // Names from a user's crate may be longer than the built-in ones.
    let width = listed.iter().map(|p| p.name.len()).max().unwrap_or(0);
    for role in Role::ALL {
        out!("{role}");
        for p in listed.iter().filter(|p| p.role == role) {
            out!("  {:<width$} {}", p.name, p.summary);
            for line in p.default_yaml.lines() {
                out!("  {:<width$}   {line}", "");
            }
        }
        out!();
    }
    Ok(())
}
