//! Role: sets the Lagrange multiplier β from the cost estimate and the limit.

use std::fmt::Debug;

use crate::error::Result;
use crate::metrics::Metrics;
use crate::plugin::{BuildContext, PluginConfig};
use crate::state::Stateful;

/// Config of a [`MultiplierController`]; YAML `type` names the plugin.
#[typetag::serde(tag = "type")]
pub trait MultiplierControllerConfig: PluginConfig {
    /// Builds the controller.
    fn build(&self, ctx: &BuildContext) -> Result<Box<dyn MultiplierController>>;
}

crate::plugin::role_config!(MultiplierControllerConfig, MultiplierController, () -> dyn MultiplierController);

/// Maps the estimate Ĵc of the policy's discounted cost and the limit b to a
/// multiplier β ≥ 0. β rises while Ĵc > b (the policy is unsafe).
///
/// ```
/// use aec_core::{MultiplierController, Stateful};
///
/// /// β jumps to 1 whenever the policy is unsafe.
/// #[derive(Debug, Default)]
/// struct BangBang { beta: f64 }
/// impl Stateful for BangBang {}
/// impl MultiplierController for BangBang {
///     fn beta(&self) -> f64 { self.beta }
///     fn update(&mut self, jc: f64, limit: f64) -> f64 {
///         self.beta = if jc > limit { 1.0 } else { 0.0 };
///         self.beta
///     }
/// }
///
/// let mut c = BangBang::default();
/// assert_eq!(c.update(30.0, 25.0), 1.0);
/// assert_eq!(c.update(20.0, 25.0), 0.0);
/// ```
// ANCHOR: trait
pub trait MultiplierController: Stateful + Send + Debug {
    /// The current β.
    fn beta(&self) -> f64;

    /// Updates β from the estimate `jc_estimate` and the limit `limit`, both
    /// discounted cost returns, and returns the new β.
    fn update(&mut self, jc_estimate: f64, limit: f64) -> f64;

    /// The names [`MultiplierController::metrics`] may report; the agent
    /// prefixes them with the slot (`cost_critic/…`).
    fn metric_names(&self) -> Vec<&'static str> {
        Vec::new()
    }

    /// Values to log beyond β itself.
    fn metrics(&self, _out: &mut Metrics) {}
}
// ANCHOR_END: trait
