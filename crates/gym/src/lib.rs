//! The pyo3 bridge: gymnasium, MuJoCo and Safety-Gymnasium tasks behind the
//! toolkit's [`aec_core::Env`] trait, with the cost wrappers of the paper's
//! tasks.
//!
//! - [`envs`]: the env types `gymnasium` and `safety_gymnasium`.
//! - [`costs`]: the cost wrappers `velocity`, `velocity_indicator`, `circle`
//!   and `info`.
//! - [`bridge`]: stepping a Python environment with one GIL hold per step.
//! - [`python`]: the embedded interpreter and its packages (`.venv-gym/`).
//! - [`overhead`]: what the bridge adds to a Python step loop.

pub mod bridge;
pub mod costs;
pub mod envs;
pub mod overhead;
pub mod python;

pub use envs::{GymnasiumConfig, SafetyGymnasiumConfig};

/// Call from a binary to make sure the linker keeps this crate's
/// registrations.
pub fn link() {}
