//! Adaptive Ensemble C-learning (AEC), the paper's "Adaptive Ensemble
//! C-learning" section.
//!
//! - [`reducer`]: the `aec` TargetReducer. It pools the members' values and
//!   keeps the N − |K| highest (K > 0) or the N + K lowest (K < 0), with K set
//!   by the controller on the Monte-Carlo bias δ (eqs. 7–8).
//! - [`controller`]: that controller, a PID with the sign corrected so that
//!   an over-estimate lowers K, its units and its anti-windup.
//! - [`theory`]: a Monte-Carlo check of Theorem 1 and the closed forms that
//!   replace its printed bounds.
#![warn(missing_docs)]

pub mod controller;
pub mod reducer;
pub mod theory;

pub use reducer::{
    dead_banded, AecReducer, AecReducerConfig, AntiWindup, BiasScale, ControlUnits, KController,
    KGains, TargetForm,
};

/// Call from a binary to make sure the linker keeps this crate's plugin
/// registrations.
pub fn link() {}
