//! Error text for configs: serde's messages, classified into the errors a
//! user can act on, each naming the full key path.

use crate::check;
use crate::error::{Error, Result};

/// Deserialises `tree` as `T`, turning serde's message into an [`Error`]
/// that names the full key path.
pub fn deserialize_at_path<T: serde::de::DeserializeOwned>(
    tree: serde_yaml_ng::Value,
) -> Result<T> {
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
        let expected = message
            .split_once(", expected ")
            .map(|(_, rest)| rest.to_string())
            .unwrap_or_default();
        // Every plugin role's names include the stand-in of unlinked
        // defaults; a plain enum's (a limit's `kind`, say) do not.
        let stand_in = format!("`{}`", crate::plugin::UNLINKED);
        if !expected.contains(&stand_in) {
            return Error::InvalidValue {
                key: path,
                message: format!("unknown value `{value}`; expected {expected}"),
            };
        }
        let registered = expected
            .strip_prefix("one of ")
            .map(without_stand_in)
            .filter(|rest| !rest.is_empty())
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

/// serde's list of names without the stand-in of unlinked defaults, which is
/// no plugin a user could choose.
fn without_stand_in(names: &str) -> String {
    let stand_in = format!("`{}`", crate::plugin::UNLINKED);
    names
        .split(", ")
        .filter(|name| name.trim() != stand_in)
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::schema::TrainConfig;
    use crate::config::{load_tree, Source};
    use serde::Deserialize;

    fn tree(text: &str) -> serde_yaml_ng::Value {
        load_tree(Source::Text { name: "test", text }, &[]).unwrap()
    }

    #[test]
    fn unknown_train_key_is_named_with_its_full_path() {
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct Only {
            train: TrainConfig,
        }
        let err = deserialize_at_path::<Only>(tree("train: { stepz: 10 }")).unwrap_err();
        assert!(err.to_string().contains("`train.stepz`"), "{err}");
    }

    #[test]
    fn wrong_type_is_named_with_its_full_path() {
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct Only {
            train: TrainConfig,
        }
        let err = deserialize_at_path::<Only>(tree("train: { steps: many }")).unwrap_err();
        let text = err.to_string();
        assert!(text.contains("`train.steps`"), "{text}");
        assert!(text.contains("many"), "{text}");
    }

    #[test]
    fn a_misspelled_enum_value_names_its_key_and_the_valid_values() {
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct Only {
            env: Cost,
        }
        #[derive(Debug, Deserialize)]
        #[allow(dead_code)]
        struct Cost {
            cost: crate::env::CostLimit,
        }
        let err =
            deserialize_at_path::<Only>(tree("env: { cost: { limit: 25, kind: per_epsiode } }"))
                .unwrap_err()
                .to_string();
        assert!(
            err.starts_with("`env.cost.kind`: unknown value `per_epsiode`"),
            "{err}"
        );
        assert!(err.contains("`per_episode`"), "{err}");
        assert!(!err.contains("kind.type"), "{err}");
    }

    #[test]
    fn the_stand_in_of_unlinked_defaults_is_never_listed() {
        assert_eq!(
            without_stand_in("`min`, `unlinked_default`, `max`"),
            "`min`, `max`"
        );
        assert_eq!(without_stand_in("`unlinked_default`"), "");
    }
}
