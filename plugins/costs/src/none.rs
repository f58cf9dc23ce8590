//! `type: none`: an unconstrained gymnasium task.

use aec_core::plugin::BuildContext;
use aec_core::{CostLimit, CostWrapper, CostWrapperConfig, Needs, Readings, Result, Shaped};
use serde::{Deserialize, Serialize};

/// `type: none`: no cost and no limit, for unconstrained learning on any
/// gymnasium task.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct NoCostConfig {}

/// The runtime of [`NoCostConfig`].
#[derive(Debug)]
pub struct NoCost;

impl CostWrapper for NoCost {
    fn needs(&self) -> Needs {
        Needs::default()
    }

    fn apply(&mut self, readings: &Readings) -> Result<Shaped> {
        Ok(Shaped {
            reward: readings.reward,
            cost: 0.0,
        })
    }

    fn default_limit(&self) -> Option<CostLimit> {
        None
    }
}

aec_core::plugin! {
    name: "none",
    summary: "No cost and no limit: an unconstrained gymnasium task.",
    impl CostWrapperConfig for NoCostConfig {
        fn build(&self, _: &BuildContext) -> Result<Box<dyn CostWrapper>> {
            Ok(Box::new(NoCost))
        }
    }
}
