//! The four plugin roles of the paper's agents, one file each.
//!
//! | role | in → out |
//! |---|---|
//! | [`CriticEnsemble`] | `(obs [B,O], act [B,A]) → [N,B,atoms]` |
//! | [`TargetReducer`] | `[N,B,atoms] → [B,kept]` |
//! | [`MultiplierController`] | `Ĵc, b → β ≥ 0` |
//! | [`StartStateBuffer`] | `→ [B,O]` |

mod critic_ensemble;
mod multiplier_controller;
mod start_state_buffer;
mod target_reducer;

pub use critic_ensemble::{CriticEnsemble, CriticEnsembleConfig, CriticSpec};
pub use multiplier_controller::{MultiplierController, MultiplierControllerConfig};
pub use start_state_buffer::{StartStateBuffer, StartStateBufferConfig};
pub use target_reducer::{BiasFeedback, ReducerSpec, TargetReducer, TargetReducerConfig};
