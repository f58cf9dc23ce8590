//! An example plugin crate: two plugins for two roles, registered with the
//! toolkit's registry from outside it.
//!
//! | role | YAML `type` | what it does |
//! |---|---|---|
//! | TargetReducer | `trimmed_mean` | drops the `trim` lowest and highest members, averages the rest |
//! | MultiplierController | `augmented_lagrangian` | β steps by a penalty weight ρ that grows each update |
//!
//! A binary that should know these plugins calls [`link`] once, so the
//! linker keeps this crate and its registrations (see `src/main.rs`).

pub mod augmented_lagrangian;
pub mod trimmed_mean;

pub use augmented_lagrangian::{AugmentedLagrangian, AugmentedLagrangianConfig};
pub use trimmed_mean::{TrimmedMean, TrimmedMeanConfig};

/// Keeps this crate's plugin registrations in the binary that calls it.
pub fn link() {}
