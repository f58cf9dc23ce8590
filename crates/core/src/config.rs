//! Loading a run's YAML config: the `config` crate layers the file and the
//! `--set` overrides, serde turns the result into typed configs, and every
//! failure becomes an [`Error`] naming the key path.
//!
//! ```
//! use aec_core::config::{load, Source};
//!
//! // With no plugin crates linked, `env.type` cannot resolve; the error says
//! // which key and which names exist.
//! let err = load(Source::Text { name: "inline", text: "env: { type: nowhere }" }, &[]).unwrap_err();
//! assert!(err.to_string().contains("`env.type`"), "{err}");
//! ```

use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::agent::AgentConfig;
use crate::check;
use crate::env::EnvConfig;
use crate::error::{Error, Result};
use crate::registry::{self, Role};

/// A whole run: the YAML file `aec train` reads.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunConfig {
    /// Seed of every random stream of the run (networks, exploration,
    /// sampling, environments). Default 0.
    #[serde(default)]
    pub seed: u64,
    /// The task. Default: the native `point_run`.
    #[serde(default = "default_env")]
    pub env: Box<dyn EnvConfig>,
    /// The learner. Default: `sac` with its defaults.
    #[serde(default = "default_agent")]
    pub agent: Box<dyn AgentConfig>,
    /// The training loop.
    #[serde(default)]
    pub train: TrainConfig,
}

fn default_env() -> Box<dyn EnvConfig> {
    registry::required_default(Role::Env, "point_run")
}

fn default_agent() -> Box<dyn AgentConfig> {
    registry::required_default(Role::Agent, "sac")
}

// ANCHOR: train_config
/// The training loop's settings (`train:`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrainConfig {
    /// Environment steps in total.
    pub steps: usize,
    /// Steps of uniformly random actions before learning starts.
    pub warmup_steps: usize,
    /// Gradient updates after each environment step once warm.
    pub updates_per_step: usize,
    /// Replay buffer capacity in transitions.
    pub replay_capacity: usize,
    /// Steps between evaluations (0: only the final one).
    pub eval_every: usize,
    /// Episodes per evaluation, with the deterministic policy.
    pub eval_episodes: usize,
    /// Steps between rows of `metrics.csv`.
    pub log_every: usize,
    /// libtorch intra-op threads. 1 is the safe choice on a small machine:
    /// with 2 threads and the other core busy, a step ran about 100x slower.
    pub threads: usize,
    /// Steps between checkpoints in `checkpoints/` (0: none during the run).
    /// A checkpoint is also written at the end and when the run is
    /// interrupted (Ctrl-C, SIGTERM).
    pub checkpoint_every: usize,
    /// How many of the newest checkpoints to keep; older ones are removed
    /// once a newer one is complete.
    pub checkpoint_keep: usize,
}

impl Default for TrainConfig {
    fn default() -> Self {
        TrainConfig {
            steps: 100_000,
            warmup_steps: 5_000,
            updates_per_step: 1,
            replay_capacity: 1_000_000,
            eval_every: 10_000,
            eval_episodes: 10,
            log_every: 1_000,
            threads: 1,
            checkpoint_every: 50_000,
            checkpoint_keep: 2,
        }
    }
}
// ANCHOR_END: train_config

impl TrainConfig {
    /// Checks value ranges under `path` (`train`).
    pub fn validate(&self, path: &str) -> Result<()> {
        check::at_least(path, "steps", self.steps, 1)?;
        check::at_least(path, "replay_capacity", self.replay_capacity, 1)?;
        check::at_least(path, "eval_episodes", self.eval_episodes, 1)?;
        check::at_least(path, "log_every", self.log_every, 1)?;
        check::at_least(path, "threads", self.threads, 1)?;
        check::at_least(path, "checkpoint_keep", self.checkpoint_keep, 1)?;
        Ok(())
    }
}

impl RunConfig {
    /// Checks every value range, naming the full key of the first bad one.
    pub fn validate(&self) -> Result<()> {
        self.env.validate("env")?;
        self.agent.validate("agent")?;
        self.train.validate("train")
    }

    /// The resolved config as YAML, defaults filled in: enough to reproduce
    /// the run.
    pub fn to_yaml(&self) -> String {
        serde_yaml::to_string(self).expect("run configs serialise to YAML")
    }
}

/// Every key path at which two config trees differ, with both values as
/// YAML (`null` where a key is absent), in key order. Mappings are compared key
/// by key; any other values as wholes.
pub fn differences(
    before: &serde_yaml::Value,
    after: &serde_yaml::Value,
) -> Vec<(String, String, String)> {
    let mut found = Vec::new();
    diff_at("", before, after, &mut found);
    found
}

fn diff_at(
    path: &str,
    before: &serde_yaml::Value,
    after: &serde_yaml::Value,
    found: &mut Vec<(String, String, String)>,
) {
    use serde_yaml::Value;
    let show = |v: &Value| {
        serde_yaml::to_string(v)
            .map(|s| s.trim_end().replace('\n', " "))
            .unwrap_or_default()
    };
    match (before, after) {
        (Value::Mapping(a), Value::Mapping(b)) => {
            let mut keys: Vec<String> = a
                .keys()
                .chain(b.keys())
                .map(|k| k.as_str().map_or_else(|| show(k), str::to_string))
                .collect();
            keys.sort();
            keys.dedup();
            for key in keys {
                let child = check::join(path, &key);
                let get =
                    |m: &serde_yaml::Mapping| m.get(key.as_str()).cloned().unwrap_or(Value::Null);
                diff_at(&child, &get(a), &get(b), found);
            }
        }
        (a, b) if a != b => found.push((path.to_string(), show(a), show(b))),
        _ => {}
    }
}

/// Where a config comes from.
#[derive(Clone, Copy, Debug)]
pub enum Source<'a> {
    /// A YAML file on disk.
    File(&'a Path),
    /// YAML text, e.g. the embedded default; `name` is used in messages.
    Text { name: &'a str, text: &'a str },
}

/// Loads a run config from `source`, applies `overrides` (`key.path=value`,
/// the value parsed as YAML, so `[64, 64]` and `{type: min}` work), fills in
/// defaults and validates ranges.
pub fn load(source: Source<'_>, overrides: &[String]) -> Result<RunConfig> {
    let tree = load_tree(source, overrides)?;
    let config: RunConfig = deserialize_at_path(tree)?;
    config.validate()?;
    Ok(config)
}

/// The merged YAML tree of `source` and `overrides`, before typing.
pub fn load_tree(source: Source<'_>, overrides: &[String]) -> Result<serde_yaml::Value> {
    let (name, text) = match source {
        Source::File(path) => {
            if !path.is_file() {
                return Err(Error::ConfigNotFound {
                    path: path.to_path_buf(),
                });
            }
            let text = std::fs::read_to_string(path).map_err(|e| Error::io(path, e))?;
            (path.display().to_string(), text)
        }
        Source::Text { name, text } => (name.to_string(), text.to_string()),
    };
    let parsed: Vec<(&str, serde_yaml::Value)> = overrides
        .iter()
        .map(|given| parse_override(given))
        .collect::<Result<_>>()?;
    let text = drop_replaced_plugins(&text, &parsed).unwrap_or(text);
    let mut builder = config::Config::builder()
        .add_source(config::File::from_str(&text, config::FileFormat::Yaml));
    for (key, value) in parsed {
        builder = builder
            .set_override(key, from_yaml_tree(value))
            .map_err(|e| Error::InvalidValue {
                key: key.to_string(),
                message: e.to_string(),
            })?;
    }
    let merged = builder.build().map_err(|e| match e {
        config::ConfigError::FileParse { cause, .. } => Error::MalformedYaml {
            source_name: name.clone(),
            message: cause.to_string(),
        },
        other => Error::InvalidValue {
            key: name.clone(),
            message: other.to_string(),
        },
    })?;
    let root: config::Value = merged.try_deserialize().map_err(|e| Error::InvalidValue {
        key: name.clone(),
        message: e.to_string(),
    })?;
    Ok(to_yaml_tree(root))
}

/// An override that sets a plugin block of another `type`
/// (`--set agent.cost_critic.reducer={type: mean}`), at its key or anywhere
/// inside the mapping it sets, replaces that block: the old plugin's keys
/// mean nothing to the new one. The config crate merges mappings, so the old
/// block is removed from the source first. Returns the rewritten source, or
/// `None` when nothing is replaced (or the source does not parse, which the
/// config crate then reports).
fn drop_replaced_plugins(text: &str, overrides: &[(&str, serde_yaml::Value)]) -> Option<String> {
    let mut tree: serde_yaml::Value = serde_yaml::from_str(text).ok()?;
    let mut replaced = false;
    for (key, value) in overrides {
        let mut path: Vec<&str> = key.split('.').collect();
        let Some(last) = path.pop() else { continue };
        let mut parent = Some(&mut tree);
        for part in path {
            parent = parent.and_then(|node| node.get_mut(part));
        }
        if let Some(serde_yaml::Value::Mapping(parent)) = parent {
            replaced |= drop_conflicting(parent, last, value);
        }
    }
    replaced.then(|| serde_yaml::to_string(&tree).expect("a parsed tree serialises"))
}

/// Removes `parent[key]` where `new` is a plugin block of another `type`,
/// else recurses into the mappings both hold. Returns whether it removed
/// anything.
fn drop_conflicting(parent: &mut serde_yaml::Mapping, key: &str, new: &serde_yaml::Value) -> bool {
    let (Some(old), Some(new_map)) = (parent.get_mut(key), new.as_mapping()) else {
        return false;
    };
    if let (Some(old_type), Some(new_type)) = (old.get("type"), new.get("type")) {
        if old_type != new_type {
            parent.remove(key);
            return true;
        }
    }
    let Some(old_map) = old.as_mapping_mut() else {
        return false;
    };
    let mut removed = false;
    for (k, v) in new_map {
        if let Some(k) = k.as_str() {
            removed |= drop_conflicting(old_map, k, v);
        }
    }
    removed
}

fn parse_override(given: &str) -> Result<(&str, serde_yaml::Value)> {
    let (key, raw) = given
        .split_once('=')
        .filter(|(k, _)| !k.trim().is_empty())
        .ok_or_else(|| Error::BadOverride {
            given: given.to_string(),
        })?;
    // A value that is not valid YAML on its own is taken as a plain string.
    let parsed = serde_yaml::from_str::<serde_yaml::Value>(raw)
        .unwrap_or_else(|_| serde_yaml::Value::String(raw.to_string()));
    Ok((key.trim(), parsed))
}

fn from_yaml_tree(value: serde_yaml::Value) -> config::Value {
    use config::ValueKind as K;
    use serde_yaml::Value as Y;
    let kind = match value {
        Y::Null => K::Nil,
        Y::Bool(b) => K::Boolean(b),
        Y::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) => K::I64(i),
            (None, Some(u)) => K::U64(u),
            _ => K::Float(n.as_f64().unwrap_or(f64::NAN)),
        },
        Y::String(s) => K::String(s),
        Y::Sequence(items) => K::Array(items.into_iter().map(from_yaml_tree).collect()),
        Y::Mapping(map) => K::Table(
            map.into_iter()
                .map(|(k, v)| (yaml_key(k), from_yaml_tree(v)))
                .collect(),
        ),
        Y::Tagged(tagged) => return from_yaml_tree(tagged.value),
    };
    kind.into()
}

fn yaml_key(key: serde_yaml::Value) -> String {
    match key {
        serde_yaml::Value::String(s) => s,
        other => serde_yaml::to_string(&other)
            .unwrap_or_default()
            .trim()
            .to_string(),
    }
}

/// Converts the merged tree for serde, putting every `type` key first: with
/// the tag first, typetag deserialises the rest of the mapping in place instead
/// of buffering it, so error paths reach inside plugin configs.
fn to_yaml_tree(value: config::Value) -> serde_yaml::Value {
    use config::ValueKind as K;
    use serde_yaml::Value as Y;
    match value.kind {
        K::Nil => Y::Null,
        K::Boolean(b) => Y::Bool(b),
        K::I64(i) => Y::Number(i.into()),
        K::I128(i) => Y::Number((i as f64).into()),
        K::U64(u) => Y::Number(u.into()),
        K::U128(u) => Y::Number((u as f64).into()),
        K::Float(f) => Y::Number(f.into()),
        K::String(s) => Y::String(s),
        K::Array(items) => Y::Sequence(items.into_iter().map(to_yaml_tree).collect()),
        K::Table(table) => {
            let mut mapping = serde_yaml::Mapping::new();
            let (tags, rest): (Vec<_>, Vec<_>) = table.into_iter().partition(|(k, _)| k == "type");
            for (k, v) in tags.into_iter().chain(rest) {
                mapping.insert(Y::String(k), to_yaml_tree(v));
            }
            Y::Mapping(mapping)
        }
    }
}

/// A copy of a config through its YAML form: plugin configs are trait
/// objects without `Clone`, and every config round-trips by contract.
pub fn clone_via_yaml<T: Serialize + serde::de::DeserializeOwned>(value: &T) -> T {
    let yaml = serde_yaml::to_value(value).expect("configs serialise to YAML");
    serde_yaml::from_value(yaml).expect("configs round-trip through YAML")
}

/// Deserialises `tree` as `T`, turning serde's message into an [`Error`]
/// that names the full key path.
pub fn deserialize_at_path<T: serde::de::DeserializeOwned>(tree: serde_yaml::Value) -> Result<T> {
    serde_path_to_error::deserialize(tree).map_err(|e| {
        let path = e.path().to_string();
        let path = if path == "." { String::new() } else { path };
        describe(path, e.into_inner().to_string())
    })
}

/// Classifies a serde message at `path` into the error a user can act on.
fn describe(path: String, message: String) -> Error {
    if let Some(field) = backticked_after(&message, "unknown field ") {
        let expected = message
            .split_once(", ")
            .map(|(_, rest)| rest.to_string())
            .unwrap_or_default();
        return Error::UnknownKey {
            key: join_once(&path, &field),
            expected,
        };
    }
    if let Some(value) = backticked_after(&message, "unknown variant ") {
        let registered = message
            .split_once("expected one of ")
            .map(|(_, rest)| rest.to_string())
            .unwrap_or_else(|| "(none)".to_string());
        return Error::UnknownType {
            key: join_once(&path, "type"),
            value,
            registered,
        };
    }
    if let Some(field) = backticked_after(&message, "missing field ") {
        return Error::InvalidValue {
            key: join_once(&path, &field),
            message: "missing".to_string(),
        };
    }
    Error::InvalidValue { key: path, message }
}

/// `path.field`, unless the path already ends in `field` (serde_path_to_error
/// includes the offending key for some errors and not for others).
fn join_once(path: &str, field: &str) -> String {
    if path == field || path.ends_with(&format!(".{field}")) {
        path.to_string()
    } else {
        check::join(path, field)
    }
}

fn backticked_after(message: &str, prefix: &str) -> Option<String> {
    let rest = message.strip_prefix(prefix)?.strip_prefix('`')?;
    rest.split_once('`').map(|(name, _)| name.to_string())
}

#[cfg(test)]
mod tests {
    #[test]
    fn differences_name_every_changed_leaf_by_its_full_path() {
        let a: serde_yaml::Value = serde_yaml::from_str(
            "agent: {gamma: 0.99, actor: {hidden: [64, 64]}}\ntrain: {steps: 10}",
        )
        .unwrap();
        let b: serde_yaml::Value = serde_yaml::from_str(
            "agent: {gamma: 0.9, actor: {hidden: [64, 64]}, extra: 1}\ntrain: {steps: 20}",
        )
        .unwrap();
        let found = differences(&a, &b);
        let paths: Vec<&str> = found.iter().map(|(p, _, _)| p.as_str()).collect();
        assert_eq!(paths, vec!["agent.extra", "agent.gamma", "train.steps"]);
        assert_eq!(
            found[1],
            ("agent.gamma".into(), "0.99".into(), "0.9".into())
        );
        assert_eq!(found[0].1, "null");
        assert!(differences(&a, &a).is_empty());
    }

    use super::*;

    fn tree(text: &str, overrides: &[&str]) -> Result<serde_yaml::Value> {
        let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
        load_tree(Source::Text { name: "test", text }, &overrides)
    }

    #[test]
    fn overrides_are_parsed_as_yaml_and_replace_nested_keys() {
        let t = tree(
            "agent:\n  type: sac\n  actor: { hidden: [256, 256] }\n",
            &["agent.actor.hidden=[8, 8]", "agent.gamma=0.9", "seed=3"],
        )
        .unwrap();
        assert_eq!(
            t["agent"]["actor"]["hidden"],
            serde_yaml::from_str::<serde_yaml::Value>("[8, 8]").unwrap()
        );
        assert_eq!(t["agent"]["gamma"].as_f64(), Some(0.9));
        assert_eq!(t["seed"].as_i64(), Some(3));
    }

    #[test]
    fn a_block_of_another_plugin_type_replaces_the_old_block() {
        let base = "agent:\n  critic:\n    reducer: { type: aec, k_init: 2 }\n    ensemble: { type: mlp, members: 4 }\n";
        let t = tree(
            base,
            &[
                "agent.critic.reducer={type: mean}",
                "agent.critic.ensemble={type: mlp, hidden: [8]}",
            ],
        )
        .unwrap();
        let want: serde_yaml::Value = serde_yaml::from_str("{type: mean}").unwrap();
        assert_eq!(
            t["agent"]["critic"]["reducer"], want,
            "aec's k_init survived"
        );
        // The same type merges: members stays, hidden is added.
        assert_eq!(
            t["agent"]["critic"]["ensemble"]["members"].as_i64(),
            Some(4)
        );
        assert_eq!(
            t["agent"]["critic"]["ensemble"]["hidden"][0].as_i64(),
            Some(8)
        );
        // A nested block of another type is replaced too.
        let t = tree(base, &["agent.critic={reducer: {type: max}}"]).unwrap();
        assert_eq!(
            t["agent"]["critic"]["reducer"],
            serde_yaml::from_str::<serde_yaml::Value>("{type: max}").unwrap()
        );
        assert_eq!(
            t["agent"]["critic"]["ensemble"]["members"].as_i64(),
            Some(4)
        );
        // Later overrides still refine the new block.
        let t = tree(
            base,
            &[
                "agent.critic.reducer={type: min}",
                "agent.critic.reducer.extra=1",
            ],
        )
        .unwrap();
        assert_eq!(t["agent"]["critic"]["reducer"]["extra"].as_i64(), Some(1));
        assert!(t["agent"]["critic"]["reducer"].get("k_init").is_none());
    }

    #[test]
    fn type_keys_are_moved_first() {
        let t = tree("agent:\n  gamma: 0.9\n  type: sac\n", &[]).unwrap();
        let keys: Vec<_> = t["agent"]
            .as_mapping()
            .unwrap()
            .keys()
            .map(|k| k.as_str().unwrap().to_string())
            .collect();
        assert_eq!(keys, vec!["type", "gamma"]);
    }

    #[test]
    fn malformed_yaml_reports_the_line() {
        let err = tree("seed: 1\nagent: [unclosed\ntrain: {}\n", &[]).unwrap_err();
        let text = err.to_string();
        assert!(matches!(err, Error::MalformedYaml { .. }), "{text}");
        assert!(text.contains("line"), "{text}");
    }

    #[test]
    fn a_missing_file_is_named() {
        let err = load(Source::File(Path::new("/no/such/run.yaml")), &[]).unwrap_err();
        assert!(err.to_string().contains("/no/such/run.yaml"), "{err}");
    }

    #[test]
    fn an_override_without_equals_is_rejected() {
        let err = tree("seed: 1", &["agent.gamma"]).unwrap_err();
        assert!(matches!(err, Error::BadOverride { .. }), "{err}");
    }

    #[test]
    fn unknown_train_key_is_named_with_its_full_path() {
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct Only {
            train: TrainConfig,
        }
        let t = tree("train: { stepz: 10 }", &[]).unwrap();
        let err = deserialize_at_path::<Only>(t).unwrap_err();
        assert!(err.to_string().contains("`train.stepz`"), "{err}");
    }

    #[test]
    fn wrong_type_is_named_with_its_full_path() {
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct Only {
            train: TrainConfig,
        }
        let t = tree("train: { steps: many }", &[]).unwrap();
        let err = deserialize_at_path::<Only>(t).unwrap_err();
        let text = err.to_string();
        assert!(text.contains("`train.steps`"), "{text}");
        assert!(text.contains("many"), "{text}");
    }
}
