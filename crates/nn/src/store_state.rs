//! Saving and restoring the variables of a `VarStore` inside a
//! [`PluginState`], under a name prefix.

use aec_core::{PluginState, Result};
use tch::{nn, Tensor};

/// The variables of `store` sorted by name, so that two stores built the
/// same way (online and target) pair up.
pub fn sorted_variables(store: &nn::VarStore) -> Vec<(String, Tensor)> {
    let mut vars: Vec<_> = store.variables().into_iter().collect();
    vars.sort_by(|a, b| a.0.cmp(&b.0));
    vars
}

/// Appends every variable of `store` to `state` as `{prefix}.{name}`
/// (shallow: the tensors share storage with the store).
pub fn save_store(state: &mut PluginState, prefix: &str, store: &nn::VarStore) {
    for (name, t) in sorted_variables(store) {
        state.put_tensor(&format!("{prefix}.{name}"), &t);
    }
}

/// Copies `{prefix}.{name}` from `state` into every variable of `store`.
pub fn load_store(state: &PluginState, prefix: &str, store: &nn::VarStore) -> Result<()> {
    tch::no_grad(|| {
        for (name, mut t) in sorted_variables(store) {
            t.copy_(state.tensor(&format!("{prefix}.{name}"))?);
        }
        Ok(())
    })
}

/// A network and a frozen copy of it (a target network, or an old policy),
/// each in its own store: `build` makes the network in a store, and the
/// copy starts with the network's weights.
pub fn with_frozen_copy<T>(
    build: impl Fn(&nn::VarStore) -> T,
) -> ((nn::VarStore, T), (nn::VarStore, T)) {
    let store = nn::VarStore::new(tch::Device::Cpu);
    let network = build(&store);
    let mut copy_store = nn::VarStore::new(tch::Device::Cpu);
    let copy = build(&copy_store);
    copy_store
        .copy(&store)
        .expect("a network and its copy have the same variables");
    copy_store.freeze();
    ((store, network), (copy_store, copy))
}
