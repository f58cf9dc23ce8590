//! Neural-network building blocks on tch.
//!
//! - [`Mlp`]: a plain ReLU multilayer perceptron.
//! - [`EnsembleMlp`]: N MLPs evaluated as one batched matmul per layer
//!   (weights `[N, in, out]`, `baddbmm`), never a loop over members.
//! - [`SquashedGaussianActor`]: SAC's tanh-squashed Gaussian policy.
//! - [`Adam`]: Adam whose moments and step count can be saved and restored.
//! - [`polyak_update`]: target-network averaging.

pub mod actor;
pub mod adam;
pub mod ensemble;
pub mod mlp;
pub mod polyak;

pub use actor::{ActorSample, SquashedGaussianActor};
pub use adam::{Adam, AdamConfig};
pub use ensemble::EnsembleMlp;
pub use mlp::Mlp;
pub use polyak::polyak_update;
