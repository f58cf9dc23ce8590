//! The basic plugins.
//!
//! | role | YAML `type` | what it does |
//! |---|---|---|
//! | CriticEnsemble | `mlp` | N scalar MLP critics in one batched call |
//! | TargetReducer | `min` | minimum over members (clipped double Q) |
//! | TargetReducer | `max` | maximum over members |
//! | TargetReducer | `mean` | mean over members |

pub mod mlp_ensemble;
pub mod reducers;

pub use mlp_ensemble::{MlpEnsemble, MlpEnsembleConfig};
pub use reducers::{MaxReducerConfig, MeanReducerConfig, MinReducerConfig, Reduction};

/// Call from a binary to make sure the linker keeps this crate's plugin
/// registrations (a crate nothing references is dropped with them).
pub fn link() {}
