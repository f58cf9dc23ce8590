//! Loading: the YAML source, the `--set` overrides layered on it by the
//! `config` crate, and the conversions between the two value models.
//!
//! The source is parsed by `serde_yaml_ng`, not by the `config` crate's own
//! YAML reader, so that what the file says reaches the typed config exactly:
//! integers up to `u64::MAX` stay integers, and YAML tags (`!tag value`)
//! survive. The `config` crate layers the overrides on the parsed tree (its
//! key paths, `a.b[0]`, and its merge rules); a tagged value crosses its
//! value model as a two-key table and is rebuilt on the way back.

use std::path::Path;

use serde::Serialize;
use serde_yaml_ng::Value as Yaml;

use super::errors::deserialize_at_path;
use super::schema::RunConfig;
use crate::error::{Error, Result};

/// Where a config comes from.
#[derive(Clone, Copy, Debug)]
pub enum Source<'a> {
    /// A YAML file on disk.
    File(&'a Path),
    /// YAML text, e.g. the embedded default; `name` is used in messages.
    Text {
        /// The name messages give it.
        name: &'a str,
        /// The YAML.
        text: &'a str,
    },
}

/// Loads a run config from `source`, applies `overrides` (`key.path=value`,
/// the value parsed as YAML, so `[64, 64]` and `{type: min}` work), fills in
/// defaults and validates ranges.
///
/// Each override is applied to the config as resolved by the ones before
/// it, defaults filled in, so that `--set 'agent.cost_critic={}'` followed
/// by `--set agent.cost_critic.multiplier.kp=1` changes the default
/// multiplier's gain. An override that reaches into a block the resolved
/// config does not have (`agent.cost_critic.multiplier.kp` on an
/// unconstrained preset) is refused, naming the block: it would otherwise
/// fail on a half block or silently build a whole default block around it.
pub fn load(source: Source<'_>, overrides: &[String]) -> Result<RunConfig> {
    let (name, mut tree) = read_source(source)?;
    for (i, given) in overrides.iter().enumerate() {
        let resolved = match deserialize_at_path::<RunConfig>(tree.clone()) {
            Ok(config) => serde_yaml_ng::to_value(&config).expect("run configs serialise"),
            Err(_) => {
                // The config does not resolve (yet): apply the rest as they
                // are, and let typing report what is wrong.
                tree = merge(&name, tree, &overrides[i..])?;
                break;
            }
        };
        let (key, _) = parse_override(given)?;
        if let Some(block) = missing_block(&resolved, key) {
            return Err(Error::NoSuchBlock {
                key: key.to_string(),
                block,
            });
        }
        tree = merge(&name, resolved, std::slice::from_ref(given))?;
    }
    let config: RunConfig = deserialize_at_path(tree)?;
    config.validate()?;
    Ok(config)
}

/// The first block on the way to `key` that `resolved` lacks, if any.
fn missing_block(resolved: &Yaml, key: &str) -> Option<String> {
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.contains('[')) {
        return None;
    }
    let mut node = resolved;
    for (depth, part) in parts[..parts.len().saturating_sub(1)].iter().enumerate() {
        node = match node.get(*part) {
            Some(child) => child,
            None => return Some(parts[..=depth].join(".")),
        };
    }
    None
}

/// The merged YAML tree of `source` and `overrides`, before typing.
pub fn load_tree(source: Source<'_>, overrides: &[String]) -> Result<Yaml> {
    let (name, tree) = read_source(source)?;
    merge(&name, tree, overrides)
}

/// The source's name for messages and its parsed mapping.
fn read_source(source: Source<'_>) -> Result<(String, Yaml)> {
    let (name, text) = match source {
        Source::File(path) => {
            if path.is_dir() {
                let hint = if path.join("config.yaml").is_file() {
                    format!(
                        " (it holds a run: `aec resume {0}` continues it, `aec eval {0}` evaluates it)",
                        path.display()
                    )
                } else {
                    String::new()
                };
                return Err(Error::ConfigIsFolder {
                    path: path.to_path_buf(),
                    hint,
                });
            }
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
    let tree: Yaml = serde_yaml_ng::from_str(&text).map_err(|e| Error::MalformedYaml {
        source_name: name.clone(),
        message: e.to_string(),
    })?;
    let tree = match tree {
        Yaml::Null => Yaml::Mapping(serde_yaml_ng::Mapping::new()),
        Yaml::Mapping(mapping) => Yaml::Mapping(mapping),
        other => {
            return Err(Error::InvalidValue {
                key: name,
                message: format!(
                    "a config is a mapping of keys (seed, env, agent, train), not {}",
                    describe_kind(&other)
                ),
            })
        }
    };
    Ok((name, tree))
}

/// `tree` with `overrides` layered on it by the `config` crate.
fn merge(name: &str, mut tree: Yaml, overrides: &[String]) -> Result<Yaml> {
    let parsed: Vec<(&str, Yaml)> = overrides
        .iter()
        .map(|given| parse_override(given))
        .collect::<Result<_>>()?;
    drop_replaced_plugins(&mut tree, &parsed);
    let config::ValueKind::Table(table) = from_yaml_tree(tree).kind else {
        unreachable!("a config is a mapping")
    };
    let mut builder = config::Config::builder().add_source(ParsedYaml(table));
    for (key, value) in parsed {
        builder = builder
            .set_override(key, from_yaml_tree(value))
            .map_err(|e| Error::InvalidValue {
                key: key.to_string(),
                message: e.to_string(),
            })?;
    }
    let merged = builder.build().map_err(|e| Error::InvalidValue {
        key: name.to_string(),
        message: e.to_string(),
    })?;
    // The merged table as it is: deserialising it through serde would lose
    // integers above i64::MAX.
    let root = config::Source::collect(&merged).map_err(|e| Error::InvalidValue {
        key: name.to_string(),
        message: e.to_string(),
    })?;
    to_yaml_tree(config::ValueKind::Table(root).into())
}

/// The parsed source as a layer of the `config` crate.
#[derive(Clone, Debug)]
struct ParsedYaml(config::Map<String, config::Value>);

impl config::Source for ParsedYaml {
    fn clone_into_box(&self) -> Box<dyn config::Source + Send + Sync> {
        Box::new(self.clone())
    }

    fn collect(
        &self,
    ) -> std::result::Result<config::Map<String, config::Value>, config::ConfigError> {
        Ok(self.0.clone())
    }
}

fn describe_kind(value: &Yaml) -> &'static str {
    match value {
        Yaml::Null => "nothing",
        Yaml::Bool(_) => "a boolean",
        Yaml::Number(_) => "a number",
        Yaml::String(_) => "a string",
        Yaml::Sequence(_) => "a list",
        Yaml::Mapping(_) => "a mapping",
        Yaml::Tagged(_) => "a tagged value",
    }
}

/// An override that sets a plugin block of another `type`
/// (`--set agent.cost_critic.reducer={type: mean}`), at its key or anywhere
/// inside the mapping it sets, replaces that block: the old plugin's keys
/// mean nothing to the new one. The config crate merges mappings, so the old
/// block is removed from the source first.
fn drop_replaced_plugins(tree: &mut Yaml, overrides: &[(&str, Yaml)]) {
    for (key, value) in overrides {
        let mut path: Vec<&str> = key.split('.').collect();
        let Some(last) = path.pop() else { continue };
        let mut parent = Some(&mut *tree);
        for part in path {
            parent = parent.and_then(|node| node.get_mut(part));
        }
        if let Some(Yaml::Mapping(parent)) = parent {
            drop_conflicting(parent, last, value);
        }
    }
}

/// Removes `parent[key]` where `new` is a plugin block of another `type`,
/// else recurses into the mappings both hold.
fn drop_conflicting(parent: &mut serde_yaml_ng::Mapping, key: &str, new: &Yaml) {
    let (Some(old), Some(new_map)) = (parent.get_mut(key), new.as_mapping()) else {
        return;
    };
    if let (Some(old_type), Some(new_type)) = (old.get("type"), new.get("type")) {
        if old_type != new_type {
            parent.remove(key);
            return;
        }
    }
    let Some(old_map) = old.as_mapping_mut() else {
        return;
    };
    for (k, v) in new_map {
        if let Some(k) = k.as_str() {
            drop_conflicting(old_map, k, v);
        }
    }
}

fn parse_override(given: &str) -> Result<(&str, Yaml)> {
    let (key, raw) = given
        .split_once('=')
        .filter(|(k, _)| !k.trim().is_empty())
        .ok_or_else(|| Error::BadOverride {
            given: given.to_string(),
        })?;
    // A value that is not valid YAML on its own is taken as a plain string.
    let parsed =
        serde_yaml_ng::from_str::<Yaml>(raw).unwrap_or_else(|_| Yaml::String(raw.to_string()));
    Ok((key.trim(), parsed))
}

/// The keys a tagged value's table has while it crosses the config crate.
const TAG_KEY: &str = "__yaml_tag";
const TAGGED_VALUE_KEY: &str = "__yaml_value";

fn from_yaml_tree(value: Yaml) -> config::Value {
    use config::ValueKind as K;
    let kind = match value {
        Yaml::Null => K::Nil,
        Yaml::Bool(b) => K::Boolean(b),
        Yaml::Number(n) => match (n.as_i64(), n.as_u64(), n.as_f64()) {
            (Some(i), _, _) => K::I64(i),
            (None, Some(u), _) => K::U64(u),
            (None, None, Some(f)) => K::Float(f),
            (None, None, None) => unreachable!("a YAML number is an i64, a u64 or an f64"),
        },
        Yaml::String(s) => K::String(s),
        Yaml::Sequence(items) => K::Array(items.into_iter().map(from_yaml_tree).collect()),
        Yaml::Mapping(map) => K::Table(
            map.into_iter()
                .map(|(k, v)| (yaml_key(k), from_yaml_tree(v)))
                .collect(),
        ),
        Yaml::Tagged(tagged) => {
            let mut table = config::Map::new();
            table.insert(
                TAG_KEY.to_string(),
                K::String(tagged.tag.to_string()).into(),
            );
            table.insert(TAGGED_VALUE_KEY.to_string(), from_yaml_tree(tagged.value));
            K::Table(table)
        }
    };
    kind.into()
}

fn yaml_key(key: Yaml) -> String {
    match key {
        Yaml::String(s) => s,
        other => serde_yaml_ng::to_string(&other)
            .unwrap_or_default()
            .trim()
            .to_string(),
    }
}

/// Converts the merged tree for serde, putting every `type` key first: with
/// the tag first, typetag deserialises the rest of the mapping in place instead
/// of buffering it, so error paths reach inside plugin configs. An integer
/// beyond the 64-bit range is refused rather than rounded.
fn to_yaml_tree(value: config::Value) -> Result<Yaml> {
    use config::ValueKind as K;
    let origin = value.origin().map(str::to_string);
    let too_large = |shown: String| Error::InvalidValue {
        key: origin.clone().unwrap_or_else(|| "config".into()),
        message: format!("the integer {shown} does not fit in 64 bits"),
    };
    Ok(match value.kind {
        K::Nil => Yaml::Null,
        K::Boolean(b) => Yaml::Bool(b),
        K::I64(i) => Yaml::Number(i.into()),
        K::U64(u) => Yaml::Number(u.into()),
        K::I128(i) => match (i64::try_from(i), u64::try_from(i)) {
            (Ok(i), _) => Yaml::Number(i.into()),
            (_, Ok(u)) => Yaml::Number(u.into()),
            _ => return Err(too_large(i.to_string())),
        },
        K::U128(u) => Yaml::Number(
            u64::try_from(u)
                .map_err(|_| too_large(u.to_string()))?
                .into(),
        ),
        K::Float(f) => Yaml::Number(f.into()),
        K::String(s) => Yaml::String(s),
        K::Array(items) => {
            Yaml::Sequence(items.into_iter().map(to_yaml_tree).collect::<Result<_>>()?)
        }
        K::Table(mut table) => {
            if table.len() == 2 && table.contains_key(TAG_KEY) {
                if let Some(value) = table.shift_remove(TAGGED_VALUE_KEY) {
                    let tag = table
                        .shift_remove(TAG_KEY)
                        .and_then(|t| t.into_string().ok())
                        .unwrap_or_default();
                    return Ok(Yaml::Tagged(Box::new(serde_yaml_ng::value::TaggedValue {
                        tag: serde_yaml_ng::value::Tag::new(tag),
                        value: to_yaml_tree(value)?,
                    })));
                }
            }
            let mut mapping = serde_yaml_ng::Mapping::new();
            let (tags, rest): (Vec<_>, Vec<_>) = table.into_iter().partition(|(k, _)| k == "type");
            for (k, v) in tags.into_iter().chain(rest) {
                mapping.insert(Yaml::String(k), to_yaml_tree(v)?);
            }
            Yaml::Mapping(mapping)
        }
    })
}

/// A copy of a config through its YAML form: plugin configs are trait
/// objects without `Clone`, and every config round-trips by contract.
pub fn clone_via_yaml<T: Serialize + serde::de::DeserializeOwned>(value: &T) -> T {
    let yaml = serde_yaml_ng::to_value(value).expect("configs serialise to YAML");
    serde_yaml_ng::from_value(yaml).expect("configs round-trip through YAML")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tree(text: &str, overrides: &[&str]) -> Result<Yaml> {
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
            serde_yaml_ng::from_str::<Yaml>("[8, 8]").unwrap()
        );
        assert_eq!(t["agent"]["gamma"].as_f64(), Some(0.9));
        assert_eq!(t["seed"].as_i64(), Some(3));
    }

    #[test]
    fn large_integers_and_yaml_tags_survive_loading() {
        let t = tree(
            "seed: 18446744073709551615\nenv: { id: !custom Walker2d-v4, big: -9223372036854775808 }\n",
            &["agent.steps=18446744073709551614"],
        )
        .unwrap();
        assert_eq!(t["seed"].as_u64(), Some(u64::MAX));
        assert_eq!(t["env"]["big"].as_i64(), Some(i64::MIN));
        assert_eq!(t["agent"]["steps"].as_u64(), Some(u64::MAX - 1));
        let Yaml::Tagged(tagged) = &t["env"]["id"] else {
            panic!("the tag was lost: {:?}", t["env"]["id"]);
        };
        assert_eq!(tagged.tag, serde_yaml_ng::value::Tag::new("custom"));
        assert_eq!(tagged.value.as_str(), Some("Walker2d-v4"));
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
        let want: Yaml = serde_yaml_ng::from_str("{type: mean}").unwrap();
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
            serde_yaml_ng::from_str::<Yaml>("{type: max}").unwrap()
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
    fn a_config_that_is_not_a_mapping_is_refused() {
        let err = tree("- 1\n- 2\n", &[]).unwrap_err();
        assert!(err.to_string().contains("not a list"), "{err}");
        assert!(tree("", &[]).unwrap().as_mapping().unwrap().is_empty());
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
}
