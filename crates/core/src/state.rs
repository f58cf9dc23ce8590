//! Saving and restoring the state of stateful parts (plugins, agents).

use tch::Tensor;

use crate::error::Result;

/// The state of one stateful object: scalars and small structures as JSON,
/// large arrays as named tensors.
#[derive(Debug, Default)]
pub struct PluginState {
    pub values: serde_json::Value,
    pub tensors: Vec<(String, Tensor)>,
}

impl PluginState {
    /// A state holding only JSON values.
    pub fn from_values(values: serde_json::Value) -> Self {
        PluginState {
            values,
            tensors: Vec::new(),
        }
    }

    /// A state made of named parts: each part's values go under its name,
    /// each of its tensors is renamed `name.tensor`. `base` holds the
    /// composite's own values (a JSON object).
    pub fn nested(base: serde_json::Value, parts: Vec<(&str, PluginState)>) -> Self {
        let mut values = base;
        let mut tensors = Vec::new();
        for (name, part) in parts {
            values[name] = part.values;
            tensors.extend(
                part.tensors
                    .into_iter()
                    .map(|(n, t)| (format!("{name}.{n}"), t)),
            );
        }
        PluginState { values, tensors }
    }

    /// The part saved under `name` by [`PluginState::nested`] (tensors are
    /// shared, not copied).
    pub fn part(&self, name: &str) -> PluginState {
        PluginState {
            values: self.values[name].clone(),
            tensors: self
                .tensors
                .iter()
                .filter_map(|(n, t)| {
                    n.strip_prefix(name)
                        .and_then(|n| n.strip_prefix('.'))
                        .map(|n| (n.to_string(), t.shallow_clone()))
                })
                .collect(),
        }
    }

    /// The JSON value saved under `key`, deserialised; a missing or
    /// malformed value is an error naming the key.
    pub fn value<T: serde::de::DeserializeOwned>(&self, key: &str) -> Result<T> {
        let value = self
            .values
            .get(key)
            .ok_or_else(|| crate::Error::State(format!("saved state lacks `{key}`")))?;
        serde_json::from_value(value.clone())
            .map_err(|e| crate::Error::State(format!("saved `{key}`: {e}")))
    }

    /// The tensor saved under `name`.
    pub fn tensor(&self, name: &str) -> Result<&Tensor> {
        self.tensors
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, t)| t)
            .ok_or_else(|| crate::Error::State(format!("missing tensor `{name}`")))
    }
}

/// Something whose state can be saved and restored exactly, so that a resumed
/// run continues as if it had never stopped. Stateless objects keep the
/// defaults, which save nothing and accept the empty state.
pub trait Stateful {
    /// A snapshot of the current state.
    fn state(&self) -> Result<PluginState> {
        Ok(PluginState::default())
    }

    /// Restores a snapshot made by [`Stateful::state`].
    fn load_state(&mut self, _state: &PluginState) -> Result<()> {
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nested_parts_come_back_out_by_name() {
        let inner = PluginState {
            values: serde_json::json!({ "k": 3 }),
            tensors: vec![("w".into(), Tensor::from_slice(&[1.0f32, 2.0]))],
        };
        let outer = PluginState::nested(serde_json::json!({ "steps": 7 }), vec![("critic", inner)]);
        assert_eq!(outer.values["steps"], 7);
        assert_eq!(outer.tensors[0].0, "critic.w");
        let back = outer.part("critic");
        assert_eq!(back.values["k"], 3);
        assert_eq!(
            Vec::<f32>::try_from(back.tensor("w").unwrap()).unwrap(),
            vec![1.0, 2.0]
        );
        assert!(outer.part("critics").tensors.is_empty());
    }
}
