//! The pyo3 bridge: gymnasium, MuJoCo and Safety-Gymnasium tasks behind the
//! toolkit's [`aec_core::Env`] trait. The cost wrappers of the paper's
//! tasks are plugins of their own (`aec-plugin-costs`); the bridge reads
//! what a wrapper asks for and hands it over.
//!
//! - [`envs`]: the env types `gymnasium` and `safety_gymnasium`.
//! - [`bridge`]: stepping a Python environment with one GIL hold per step.
//! - [`python`]: the embedded interpreter and its packages (`.venv-gym/`).
//! - [`overhead`]: what the bridge adds to a Python step loop.
#![warn(missing_docs)]

pub mod bridge;
pub mod envs;
pub mod overhead;
pub mod python;

pub use envs::{GymnasiumConfig, SafetyGymnasiumConfig};

/// Call from a binary to make sure the linker keeps this crate's
/// registrations.
pub fn link() {}
