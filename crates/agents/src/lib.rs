//! The off-policy learners and the loop that trains them.
//!
//! The agents here see the plugin roles only through their traits
//! ([`aec_core::roles`]): they never name a plugin, so a user's own plugin
//! crate composes into any of them.
//!
//! - [`sac`]: Soft Actor-Critic with automatic entropy tuning.
//! - [`constraint`]: the constraint head (cost critic, β) any agent can hold.
//! - [`probe`]: the Monte-Carlo bias probe that feeds AEC.
//! - [`trainer`]: warm-up, stepping, updates, evaluation, and the run
//!   directory (`config.yaml`, `metrics.csv`, `tb/`, `summary.json`).

pub mod constraint;
pub mod evaluation;
pub mod metrics_log;
pub mod noise;
pub mod probe;
pub mod run_dir;
pub mod sac;
pub mod tensorboard;
pub mod trainer;

pub use constraint::{ActorWeighting, ConstraintConfig, ConstraintHead};
pub use evaluation::{evaluate, Evaluation};
pub use sac::{Sac, SacConfig};
pub use trainer::{train, Summary, TrainOptions};

/// Call from a binary to make sure the linker keeps this crate's agent
/// registrations.
pub fn link() {}
