//! The plugin registry: every plugin announces its role, name, summary,
//! metrics and default config through `inventory` (by the
//! [`plugin!`](crate::plugin!) macro), and the registry is what
//! `aec plugins` prints and what error messages quote.
//!
//! typetag resolves YAML `type` names on its own; this registry adds what it
//! lacks: roles, summaries, default configs, and duplicate detection.

use std::collections::BTreeMap;
use std::fmt;

use serde::{Deserialize, Serialize};

use crate::error::{Error, Result};

/// The roles (and the two non-role registries) a plugin can fill.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Role {
    /// N critics evaluated in one call.
    CriticEnsemble,
    /// Reduces the members' target values to the TD target.
    TargetReducer,
    /// Updates the Lagrange multiplier β.
    MultiplierController,
    /// Holds the states Ĵc is estimated on.
    StartStateBuffer,
    /// An environment.
    Env,
    /// A learner.
    Agent,
    /// The gymnasium bridge's cost wrappers (`env.cost`).
    CostWrapper,
}

impl Role {
    /// Every role, in display order.
    pub const ALL: [Role; 7] = [
        Role::CriticEnsemble,
        Role::TargetReducer,
        Role::MultiplierController,
        Role::StartStateBuffer,
        Role::Env,
        Role::Agent,
        Role::CostWrapper,
    ];
}

impl fmt::Display for Role {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}

/// One registered plugin.
#[derive(Debug)]
pub struct PluginEntry {
    /// The role it fills.
    pub role: Role,
    /// The YAML `type` (also its typetag name).
    pub name: &'static str,
    /// One line for `aec plugins`.
    pub summary: &'static str,
    /// The metrics the plugin reports, `(name, what it measures)`, before
    /// the slot's prefix (`aec/k`, logged as `cost_critic/aec/k`).
    pub metrics: &'static [(&'static str, &'static str)],
    /// The default config, `type` first, derived from the config's `Default`.
    pub default_config: fn() -> serde_yaml_ng::Value,
}

inventory::collect!(PluginEntry);

/// `T::default()` as a YAML mapping with `type: name` first.
pub fn tagged_default<T: Default + Serialize>(name: &str) -> serde_yaml_ng::Value {
    let fields = serde_yaml_ng::to_value(T::default()).expect("config types serialise to YAML");
    let mut mapping = serde_yaml_ng::Mapping::new();
    mapping.insert("type".into(), name.into());
    if let serde_yaml_ng::Value::Mapping(fields) = fields {
        mapping.extend(fields);
    }
    serde_yaml_ng::Value::Mapping(mapping)
}

/// Every registered plugin, sorted by role then name.
pub fn entries() -> Vec<&'static PluginEntry> {
    let mut all: Vec<_> = inventory::iter::<PluginEntry>.into_iter().collect();
    all.sort_by_key(|e| (e.role, e.name));
    all
}

/// The names registered for `role`, sorted.
pub fn names(role: Role) -> Vec<&'static str> {
    entries()
        .into_iter()
        .filter(|e| e.role == role)
        .map(|e| e.name)
        .collect()
}

/// The entry for `(role, name)`.
pub fn find(role: Role, name: &str) -> Result<&'static PluginEntry> {
    entries()
        .into_iter()
        .find(|e| e.role == role && e.name == name)
        .ok_or_else(|| Error::NotRegistered {
            role: role.to_string(),
            name: name.to_string(),
            registered: quoted_list(&names(role)),
        })
}

/// Fails on a `(role, name)` registered twice.
pub fn check_unique() -> Result<()> {
    let mut seen = BTreeMap::new();
    for e in entries() {
        if seen.insert((e.role, e.name), ()).is_some() {
            return Err(Error::DuplicatePlugin {
                role: e.role.to_string(),
                name: e.name.to_string(),
            });
        }
    }
    Ok(())
}

/// The default config of `(role, name)`, deserialised as the role's config
/// trait object `T` (e.g. `dyn TargetReducerConfig`).
pub fn default_config<T>(role: Role, name: &str) -> Result<Box<T>>
where
    T: ?Sized,
    Box<T>: serde::de::DeserializeOwned,
{
    let entry = find(role, name)?;
    serde_yaml_ng::from_value((entry.default_config)()).map_err(|e| Error::InvalidValue {
        key: format!("default config of {role} `{name}`"),
        message: e.to_string(),
    })
}

/// Deserialises `entry`'s default config as its role's trait object and
/// serialises it again: the config round trip every plugin must survive.
pub fn round_trip_default(entry: &PluginEntry) -> Result<serde_yaml_ng::Value> {
    use crate::roles::*;
    fn through<T: ?Sized>(
        value: serde_yaml_ng::Value,
    ) -> Result<serde_yaml_ng::Value, serde_yaml_ng::Error>
    where
        Box<T>: serde::de::DeserializeOwned + Serialize,
    {
        let object: Box<T> = serde_yaml_ng::from_value(value)?;
        serde_yaml_ng::to_value(&object)
    }
    let value = (entry.default_config)();
    let result = match entry.role {
        Role::CriticEnsemble => through::<dyn CriticEnsembleConfig>(value),
        Role::TargetReducer => through::<dyn TargetReducerConfig>(value),
        Role::MultiplierController => through::<dyn MultiplierControllerConfig>(value),
        Role::StartStateBuffer => through::<dyn StartStateBufferConfig>(value),
        Role::Env => through::<dyn crate::env::EnvConfig>(value),
        Role::Agent => through::<dyn crate::agent::AgentConfig>(value),
        Role::CostWrapper => through::<dyn crate::cost_wrapper::CostWrapperConfig>(value),
    };
    result.map_err(|e| Error::InvalidValue {
        key: format!("default config of {} `{}`", entry.role, entry.name),
        message: e.to_string(),
    })
}

/// Checks the contract of `(role, name)`'s default config: it is registered,
/// names itself in `type`, and survives the round trip through its role's
/// trait object unchanged. Each plugin crate's tests call this for its own
/// plugins.
pub fn check_default_round_trip(role: Role, name: &str) -> Result<()> {
    let entry = find(role, name)?;
    let original = (entry.default_config)();
    let again = round_trip_default(entry)?;
    let mismatch = |message: String| Error::InvalidValue {
        key: format!("default config of {role} `{name}`"),
        message,
    };
    if original["type"].as_str() != Some(name) {
        return Err(mismatch(format!("its `type` is {:?}", original["type"])));
    }
    if original != again {
        return Err(mismatch(format!("{original:?} came back as {again:?}")));
    }
    Ok(())
}

/// `` `a`, `b`, `c` `` (or `(none)`).
pub fn quoted_list(names: &[&str]) -> String {
    if names.is_empty() {
        "(none)".to_string()
    } else {
        names
            .iter()
            .map(|n| format!("`{n}`"))
            .collect::<Vec<_>>()
            .join(", ")
    }
}
