//! The off-policy learners: SAC, TQC, TD3 and CVPO, their critics and the
//! constraint head.
//!
//! The agents see the plugin roles only through their traits
//! ([`aec_core::roles`]) and fill the slots a config leaves empty from
//! [`aec_core::defaults`]: they never name a plugin, so a user's own plugin
//! crate composes into any of them. The loop that trains them is
//! `aec-train`, which sees them only as [`aec_core::Agent`]s.
//!
//! - [`sac`]: Soft Actor-Critic with automatic entropy tuning.
//! - [`tqc`]: Truncated Quantile Critics, SAC's runtime with quantile critics.
//! - [`td3`]: Twin Delayed DDPG, a deterministic-policy agent.
//! - [`cvpo`]: Constrained Variational Policy Optimization, an EM method
//!   whose critics are the same roles.
//! - [`critic`]: the critic pair (ensemble + reducer) and its config: the
//!   TD target, the loss and the actor's value, written once.
//! - [`constraint`]: the constraint head (cost critic, β) any agent can hold.
//! - [`cost_side`]: the cost critic, Ĵc's schedule and the probe that the
//!   constraint head and CVPO share.
//! - [`actor`]: the policy config and the actor loss every agent shares.
//! - [`agent_core`]: what SAC, TQC and TD3 share beyond their policy.
//! - [`action_units`], [`noise`]: env ↔ actor units; seeded Gaussian noise.
#![warn(missing_docs)]

pub mod action_units;
pub mod actor;
pub mod agent_core;
pub mod constraint;
pub mod cost_side;
pub mod critic;
pub mod cvpo;
pub mod noise;
pub mod sac;
pub mod td3;
pub mod tqc;

pub use actor::PolicyConfig;
pub use constraint::{ActorWeighting, ConstraintConfig, ConstraintHead, JcSource, Measure};
pub use critic::{ActorValue, Critic, CriticConfig, CriticSlots};
pub use cvpo::{Cvpo, CvpoConfig};
pub use sac::{Sac, SacConfig, SacFamilyConfig};
pub use td3::{Td3, Td3Config};
pub use tqc::TqcConfig;

/// Call from a binary to make sure the linker keeps this crate's agent
/// registrations.
pub fn link() {}
