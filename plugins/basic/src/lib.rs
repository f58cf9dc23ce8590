//! The basic plugins.
//!
//! | role | YAML `type` | what it does |
//! |---|---|---|
//! | CriticEnsemble | `mlp` | N scalar MLP critics in one batched call |
//! | TargetReducer | `min` | minimum over members (clipped double Q) |
//! | TargetReducer | `max` | maximum over members |
//! | TargetReducer | `mean` | mean over members |
//! | TargetReducer | `ucb` | mean + k · std over members (CAL) |
//! | MultiplierController | `fixed` | a constant β |
//! | MultiplierController | `lagrangian` | gradient ascent on β or log β |
//! | MultiplierController | `cal_lagrangian` | CAL's β = max(0, λ + c (Ĵc − b)) |
//! | StartStateBuffer | `replay` | replay states (the "w/o FCB" baseline) |
#![warn(missing_docs)]

pub mod cal_lagrangian;
pub mod mlp_ensemble;
pub mod multipliers;
pub mod reducers;
pub mod start_states;

pub use cal_lagrangian::{CalLagrangian, CalLagrangianConfig};
pub use mlp_ensemble::{MlpEnsemble, MlpEnsembleConfig};
pub use multipliers::{FixedMultiplierConfig, LagrangianMultiplierConfig, Parametrization};
pub use reducers::{
    MaxReducerConfig, MeanReducerConfig, MinReducerConfig, Reduction, UcbReducerConfig,
    UpperConfidenceBound,
};
pub use start_states::ReplayStartStatesConfig;

/// Call from a binary to make sure the linker keeps this crate's plugin
/// registrations (a crate nothing references is dropped with them).
pub fn link() {}
