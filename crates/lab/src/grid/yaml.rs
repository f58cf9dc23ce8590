//! YAML as the grid's messages and overrides write it: a value on one
//! line, a mapping key read as a `--set` key path. Both the grid file's
//! checks ([`super::file`]) and its expansion ([`super::plan`]) use them.

use serde_yaml_ng::Value as Yaml;

/// `value` as one line of flow-style YAML: `5`, `min`, `[64, 64]`,
/// `{type: min}`.
pub fn yaml_inline(value: &Yaml) -> String {
    match value {
        Yaml::Sequence(items) => format!(
            "[{}]",
            items.iter().map(yaml_inline).collect::<Vec<_>>().join(", ")
        ),
        Yaml::Mapping(map) => format!(
            "{{{}}}",
            map.iter()
                .map(|(k, v)| format!("{}: {}", yaml_inline(k), yaml_inline(v)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        Yaml::Tagged(tagged) => format!("{} {}", tagged.tag, yaml_inline(&tagged.value)),
        scalar => serde_yaml_ng::to_string(scalar)
            .map(|s| s.trim_end().to_string())
            .unwrap_or_default(),
    }
}

/// A mapping key that must be a `--set` path.
pub fn key_text(block: &str, key: &Yaml) -> anyhow::Result<String> {
    match key.as_str() {
        Some(text) if !text.is_empty() && !text.contains('=') && !text.contains(' ') => {
            Ok(text.to_string())
        }
        _ => anyhow::bail!(
            "`{block}`: the key {} is not a key path like `agent.gamma`",
            yaml_inline(key)
        ),
    }
}
