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
