//! The differences between two config trees, key path by key path: what
//! `aec resume` quotes when a config no longer fits its checkpoint.

use crate::check;

/// Whether the key path `key` is one of `roots` or lies under one
/// (`train.mlflow.tags.team` under `train.mlflow`): how a list of keys that
/// may differ names whole blocks.
pub fn is_at_or_under(key: &str, roots: &[&str]) -> bool {
    roots.iter().any(|root| {
        key == *root
            || key
                .strip_prefix(root)
                .is_some_and(|rest| rest.starts_with('.'))
    })
}

/// Every key path at which two config trees differ, with both values as
/// YAML (`null` where a key is absent), in key order. Mappings are compared key
/// by key; any other values as wholes.
pub fn differences(
    before: &serde_yaml_ng::Value,
    after: &serde_yaml_ng::Value,
) -> Vec<(String, String, String)> {
    let mut found = Vec::new();
    diff_at("", before, after, &mut found);
    found
}

fn diff_at(
    path: &str,
    before: &serde_yaml_ng::Value,
    after: &serde_yaml_ng::Value,
    found: &mut Vec<(String, String, String)>,
) {
    use serde_yaml_ng::Value;
    let show = |v: &Value| {
        serde_yaml_ng::to_string(v)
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
                let get = |m: &serde_yaml_ng::Mapping| {
                    m.get(key.as_str()).cloned().unwrap_or(Value::Null)
                };
                diff_at(&child, &get(a), &get(b), found);
            }
        }
        (a, b) if a != b => found.push((path.to_string(), show(a), show(b))),
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_key_is_at_or_under_a_root_only_across_a_dot() {
        let roots = ["train.mlflow", "seed"];
        assert!(is_at_or_under("train.mlflow", &roots));
        assert!(is_at_or_under("train.mlflow.tags.team", &roots));
        assert!(is_at_or_under("seed", &roots));
        assert!(!is_at_or_under("train.mlflow_x", &roots));
        assert!(!is_at_or_under("seeds", &roots));
        assert!(!is_at_or_under("train", &roots));
    }

    #[test]
    fn differences_name_every_changed_leaf_by_its_full_path() {
        let a: serde_yaml_ng::Value = serde_yaml_ng::from_str(
            "agent: {gamma: 0.99, actor: {hidden: [64, 64]}}\ntrain: {steps: 10}",
        )
        .unwrap();
        let b: serde_yaml_ng::Value = serde_yaml_ng::from_str(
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
}
