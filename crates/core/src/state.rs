//! Saving and restoring the state of stateful parts (plugins, agents).
//!
//! A [`PluginState`] holds scalars and small structures as JSON values and
//! large arrays as named tensors. Its fields are private: values go in with
//! [`PluginState::put`] and come out with [`PluginState::get`], parts with
//! [`PluginState::with_part`] and [`PluginState::part`]. Every getter fails
//! with [`Error::MissingState`] naming the key, so a checkpoint that lacks
//! something is refused rather than half loaded.

use serde::de::DeserializeOwned;
use serde::Serialize;
use tch::Tensor;

use crate::error::{Error, Result};

/// The state of one stateful object.
#[derive(Debug, Default)]
pub struct PluginState {
    values: serde_json::Map<String, serde_json::Value>,
    tensors: Vec<(String, Tensor)>,
}

impl PluginState {
    /// An empty state.
    pub fn new() -> Self {
        Self::default()
    }

    /// Stores `value` under `key` (replacing an earlier one).
    ///
    /// # Panics
    /// When `value` does not serialise to JSON, which no state type of the
    /// toolkit does (numbers, strings, RNGs, vectors of them).
    pub fn put(&mut self, key: &str, value: impl Serialize) -> &mut Self {
        let value = serde_json::to_value(value)
            .unwrap_or_else(|e| panic!("state value `{key}` does not serialise: {e}"));
        self.values.insert(key.to_string(), value);
        self
    }

    /// The value saved under `key`, deserialised; a missing key or a
    /// malformed value is an error naming the key.
    pub fn get<T: DeserializeOwned>(&self, key: &str) -> Result<T> {
        let value = self.values.get(key).ok_or_else(|| Error::MissingState {
            key: key.to_string(),
        })?;
        serde_json::from_value(value.clone()).map_err(|e| Error::MalformedState {
            key: key.to_string(),
            message: e.to_string(),
        })
    }

    /// Stores `tensor` under `name` (shared, not copied).
    pub fn put_tensor(&mut self, name: &str, tensor: &Tensor) -> &mut Self {
        self.tensors
            .push((name.to_string(), tensor.shallow_clone()));
        self
    }

    /// The tensor saved under `name`.
    pub fn tensor(&self, name: &str) -> Result<&Tensor> {
        self.tensors
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, t)| t)
            .ok_or_else(|| Error::MissingState {
                key: name.to_string(),
            })
    }

    /// The tensors, in the order they were stored, with their names.
    pub fn tensors(&self) -> &[(String, Tensor)] {
        &self.tensors
    }

    /// The JSON values as one object.
    pub fn values(&self) -> serde_json::Value {
        serde_json::Value::Object(self.values.clone())
    }

    /// A state holding `value`'s fields as its values: for plugins whose
    /// whole runtime struct is their state.
    pub fn of(value: &impl Serialize) -> Result<Self> {
        let json = serde_json::to_value(value).map_err(|e| Error::MalformedState {
            key: "(root)".into(),
            message: e.to_string(),
        })?;
        Self::from_saved(json, Vec::new())
    }

    /// The values as one `T`, the inverse of [`PluginState::of`].
    pub fn read<T: DeserializeOwned>(&self) -> Result<T> {
        serde_json::from_value(self.values()).map_err(|e| Error::MalformedState {
            key: "(root)".into(),
            message: e.to_string(),
        })
    }

    /// A state from saved JSON values (an object) and tensors, as a
    /// checkpoint reads them back.
    pub fn from_saved(values: serde_json::Value, tensors: Vec<(String, Tensor)>) -> Result<Self> {
        match values {
            serde_json::Value::Object(values) => Ok(PluginState { values, tensors }),
            other => Err(Error::MalformedState {
                key: "(root)".into(),
                message: format!("expected a JSON object, found {other}"),
            }),
        }
    }

    /// A copy whose tensors own their storage, as a checkpoint read back
    /// from disk does (the tensors of [`Stateful::state`] share theirs with
    /// the live networks).
    pub fn deep_copy(&self) -> PluginState {
        PluginState {
            values: self.values.clone(),
            tensors: self
                .tensors
                .iter()
                .map(|(n, t)| (n.clone(), t.copy()))
                .collect(),
        }
    }

    /// The values (an object) and the tensors, for tools that rewrite a
    /// saved state.
    pub fn into_parts(self) -> (serde_json::Value, Vec<(String, Tensor)>) {
        (serde_json::Value::Object(self.values), self.tensors)
    }

    /// Adds `part` under `name`: its values as the object `name`, its
    /// tensors renamed `name.tensor`.
    pub fn with_part(&mut self, name: &str, part: PluginState) -> &mut Self {
        self.values
            .insert(name.to_string(), serde_json::Value::Object(part.values));
        self.tensors.extend(
            part.tensors
                .into_iter()
                .map(|(n, t)| (format!("{name}.{n}"), t)),
        );
        self
    }

    /// The part saved under `name` by [`PluginState::with_part`] (tensors
    /// are shared, not copied); an error naming `name` when it is missing.
    pub fn part(&self, name: &str) -> Result<PluginState> {
        let values = match self.values.get(name) {
            Some(serde_json::Value::Object(values)) => values.clone(),
            Some(other) => {
                return Err(Error::MalformedState {
                    key: name.to_string(),
                    message: format!("expected a saved part, found {other}"),
                })
            }
            None => {
                return Err(Error::MissingState {
                    key: name.to_string(),
                })
            }
        };
        let tensors = self
            .tensors
            .iter()
            .filter_map(|(n, t)| {
                n.strip_prefix(name)
                    .and_then(|n| n.strip_prefix('.'))
                    .map(|n| (n.to_string(), t.shallow_clone()))
            })
            .collect();
        Ok(PluginState { values, tensors })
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
        let mut inner = PluginState::new();
        inner
            .put("k", 3)
            .put_tensor("w", &Tensor::from_slice(&[1.0f32, 2.0]));
        let mut outer = PluginState::new();
        outer.put("steps", 7).with_part("critic", inner);
        assert_eq!(outer.get::<u64>("steps").unwrap(), 7);
        assert_eq!(outer.tensors()[0].0, "critic.w");
        let back = outer.part("critic").unwrap();
        assert_eq!(back.get::<i64>("k").unwrap(), 3);
        assert_eq!(
            Vec::<f32>::try_from(back.tensor("w").unwrap()).unwrap(),
            vec![1.0, 2.0]
        );
    }

    #[test]
    fn a_missing_key_part_or_tensor_is_an_error_naming_it() {
        let mut state = PluginState::new();
        state.put("updates", 4);
        for (err, key) in [
            (state.get::<u64>("integral").unwrap_err(), "integral"),
            (state.part("critics").unwrap_err(), "critics"),
            (state.tensor("log_alpha").unwrap_err(), "log_alpha"),
        ] {
            assert!(
                matches!(&err, Error::MissingState { key: k } if k == key),
                "{err}"
            );
            assert!(err.to_string().contains(&format!("`{key}`")), "{err}");
        }
        let err = state.get::<String>("updates").unwrap_err();
        assert!(matches!(err, Error::MalformedState { .. }), "{err}");
    }
}
