//! Neural-network building blocks on tch.
//!
//! - [`Mlp`]: a plain ReLU multilayer perceptron.
//! - [`HiddenMath`]: fp32, native bf16 or emulated bf16 hidden layers
//!   (`train.precision`).
//! - [`EnsembleMlp`]: N MLPs evaluated as one batched matmul per layer
//!   (weights `[N, in, out]`, `baddbmm`), never a loop over members.
//! - [`SquashedGaussianActor`]: SAC's tanh-squashed Gaussian policy.
//! - [`Adam`]: Adam whose moments and step count can be saved and restored;
//!   [`ScalarAdam`] for one multiplier on the host.
//! - [`polyak_update`]: target-network averaging.
//! - [`EnsembleCritic`]: the runtime of the ensemble critic plugins.
//! - [`quantile_huber_loss`]: the loss of distributional (quantile) critics.
//! - [`DeterministicActor`]: TD3's tanh-bounded policy.
//! - [`GaussianActor`]: CVPO's Gaussian policy, and MPO's decoupled KL
//!   ([`decoupled_gaussian_kl`]).
#![warn(missing_docs)]

pub mod adam;
pub mod critic;
pub mod deterministic_actor;
pub mod ensemble;
pub mod gaussian_actor;
pub mod hidden_math;
pub mod mlp;
pub mod polyak;
pub mod quantile;
pub mod scalar_adam;
pub mod squashed_gaussian_actor;
pub mod store_state;

pub use adam::{Adam, AdamConfig};
pub use critic::{EnsembleCritic, EnsembleCriticShape};
pub use deterministic_actor::DeterministicActor;
pub use ensemble::EnsembleMlp;
pub use gaussian_actor::{decoupled_gaussian_kl, Gaussian, GaussianActor};
pub use hidden_math::HiddenMath;
pub use mlp::{Activation, Mlp};
pub use polyak::polyak_update;
pub use quantile::{quantile_huber_loss, quantile_huber_loss_pairwise, quantile_midpoints};
pub use scalar_adam::ScalarAdam;
pub use squashed_gaussian_actor::{ActorSample, SquashedGaussianActor};
pub use store_state::{load_store, save_store, sorted_variables, with_frozen_copy};
