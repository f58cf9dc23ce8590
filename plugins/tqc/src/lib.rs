//! The plugins of Truncated Quantile Critics (Kuznetsov et al. 2020).
//!
//! | role | YAML `type` | what it does |
//! |---|---|---|
//! | CriticEnsemble | `quantile` | N1 networks, each with N2 quantile atoms: `[N1, B, N2]` |
//! | TargetReducer | `tqc_truncation` | pools the N1·N2 atoms and keeps the smallest N1·(N2 − d) |
#![warn(missing_docs)]

pub mod quantile_ensemble;
pub mod truncation;

pub use quantile_ensemble::{QuantileEnsemble, QuantileEnsembleConfig};
pub use truncation::{TruncationReducer, TruncationReducerConfig};

/// Call from a binary to make sure the linker keeps this crate's plugin
/// registrations (a crate nothing references is dropped with them).
pub fn link() {}
