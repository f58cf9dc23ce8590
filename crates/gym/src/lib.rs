//! The pyo3 bridge: gymnasium, MuJoCo and Safety-Gymnasium tasks behind the
//! toolkit's [`aec_core::Env`] trait. The cost wrappers of the paper's
//! tasks are plugins of their own (`aec-plugin-costs`); the bridge reads
//! what a wrapper asks for and hands it over.
//!
//! - [`envs`]: the env types `gymnasium` and `safety_gymnasium`.
//! - [`bridge`]: a Python environment behind [`aec_core::Env`], where
//!   `env.process` says.
//! - [`worker`]: an env in a worker process of its own (the default).
//! - [`in_process`]: an env in this process's embedded interpreter.
//! - [`protocol`]: the bytes a step, a reset and a frame travel in.
//! - [`python`]: the embedded interpreter and its packages (`.venv-gym/`).
//! - [`overhead`]: what each way adds to a Python step loop.
#![warn(missing_docs)]

pub mod bridge;
pub mod envs;
pub mod in_process;
pub mod overhead;
pub mod protocol;
pub mod python;
pub mod worker;

pub use envs::{GymnasiumConfig, ProcessKind, SafetyGymnasiumConfig};

/// Call from a binary to make sure the linker keeps this crate's
/// registrations.
pub fn link() {}
