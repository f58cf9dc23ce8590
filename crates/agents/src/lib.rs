//! The off-policy learners and the loop that trains them.
//!
//! The agents here see the plugin roles only through their traits
//! ([`aec_core::roles`]): they never name a plugin, so a user's own plugin
//! crate composes into any of them.
//!
//! - [`sac`]: Soft Actor-Critic with automatic entropy tuning.
//! - [`tqc`]: Truncated Quantile Critics, SAC's runtime with quantile critics.
//! - [`td3`]: Twin Delayed DDPG, a deterministic-policy agent.
//! - [`critic_terms`]: the critic loss and actor value every agent shares.
//! - [`critics`]: the reward critic and constraint head every agent holds.
//! - [`constraint`]: the constraint head (cost critic, β) any agent can hold.
//! - [`probe`]: the Monte-Carlo bias probe that feeds AEC.
//! - [`trainer`]: warm-up, stepping, updates, evaluation, and the run
//!   directory (`config.yaml`, `metrics.csv`, `tb/`, `summary.json`);
//!   resuming a run.
//! - [`checkpoint`]: the complete state of a run, written atomically.

pub mod action_units;
pub mod checkpoint;
pub mod constraint;
pub mod critic_terms;
pub mod critics;
pub mod evaluation;
pub mod metrics_log;
pub mod noise;
pub mod probe;
pub mod run_dir;
pub mod sac;
pub mod td3;
pub mod tensorboard;
pub mod tqc;
pub mod trainer;

pub use constraint::{ActorWeighting, ConstraintConfig, ConstraintHead};
pub use critic_terms::ActorValue;
pub use evaluation::{evaluate, Evaluation};
pub use sac::{Sac, SacConfig, SacFamilyConfig};
pub use td3::{Td3, Td3Config};
pub use tqc::TqcConfig;
pub use trainer::{evaluate_checkpoint, resume, train, Outcome, Summary, TrainOptions};

/// Call from a binary to make sure the linker keeps this crate's agent
/// registrations.
pub fn link() {}
