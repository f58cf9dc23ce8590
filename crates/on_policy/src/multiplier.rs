//! λ (FOCOPS' and CUP's ν) of an on-policy agent: the toolkit's
//! `MultiplierController` role, stepped once per rollout from Ĵc before the
//! policy update, and reported as `constraint/beta` with the controller's
//! own metrics under `multiplier/`.

use aec_core::metrics::{in_slot, names};
use aec_core::{
    BuildContext, Metrics, MultiplierController, MultiplierControllerConfig, PluginState, Result,
    Stateful,
};

use crate::rules::CostEstimate;

/// The slot the controller reports its metrics under.
pub const SLOT: &str = "multiplier";

/// A controller and what an update does with it.
#[derive(Debug)]
pub struct Multiplier {
    controller: Box<dyn MultiplierController>,
}

impl Multiplier {
    /// Builds the controller of `config` (`ctx`: the `update` block's path).
    pub fn build(config: &dyn MultiplierControllerConfig, ctx: &BuildContext) -> Result<Self> {
        Ok(Multiplier {
            controller: config.build(&ctx.child(SLOT))?,
        })
    }

    /// Steps the controller with the estimate, when there is one, and
    /// returns the multiplier.
    pub fn step(&mut self, cost: &CostEstimate) -> f64 {
        match cost.jc {
            Some(jc) => self.controller.update(jc, cost.limit),
            None => self.controller.beta(),
        }
    }

    /// Records the multiplier and the controller's metrics.
    pub fn record(&self, metrics: &mut Metrics, value: f64) {
        metrics.push(names::CONSTRAINT_BETA, value);
        metrics.scoped(SLOT, |m| self.controller.metrics(m));
    }

    /// The names the controller reports, in its slot.
    pub fn metric_names(&self) -> Vec<String> {
        self.controller
            .metric_names()
            .into_iter()
            .map(|n| in_slot(SLOT, n))
            .collect()
    }
}

impl Stateful for Multiplier {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state.with_part(SLOT, self.controller.state()?);
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.controller.load_state(&state.part(SLOT)?)
    }
}
