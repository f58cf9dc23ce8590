//! `type: velocity_indicator`: Safety-Gymnasium's speed limit.

use aec_core::plugin::BuildContext;
use aec_core::{CostLimit, CostWrapper, CostWrapperConfig, Needs, Readings, Result, Shaped};
use serde::{Deserialize, Serialize};

use crate::limits::{speed, velocity_needs};
use aec_core::check;

/// `type: velocity_indicator`: Safety-Gymnasium's velocity tasks, a cost of
/// 1 in every step faster than `v_max`, and a budget per episode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VelocityIndicatorConfig {
    /// The speed above which a step costs 1.
    pub v_max: f64,
}

impl Default for VelocityIndicatorConfig {
    fn default() -> Self {
        VelocityIndicatorConfig { v_max: 1.0 }
    }
}

/// The runtime of [`VelocityIndicatorConfig`].
#[derive(Debug)]
pub struct VelocityIndicator {
    v_max: f64,
}

impl CostWrapper for VelocityIndicator {
    fn needs(&self) -> Needs {
        velocity_needs()
    }

    fn apply(&mut self, readings: &Readings) -> Result<Shaped> {
        Ok(Shaped {
            reward: readings.reward,
            cost: f64::from(u8::from(speed(readings)? > self.v_max)),
        })
    }

    fn default_limit(&self) -> Option<CostLimit> {
        Some(CostLimit::per_episode(25.0))
    }
}

aec_core::plugin! {
    name: "velocity_indicator",
    summary: "Safety-Gymnasium speed limit: cost = 1 when the speed exceeds v_max; budget per episode.",
    impl CostWrapperConfig for VelocityIndicatorConfig {
        fn build(&self, _: &BuildContext) -> Result<Box<dyn CostWrapper>> {
            Ok(Box::new(VelocityIndicator {
                v_max: self.v_max,
            }))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::positive(path, "v_max", self.v_max)
        }
    }
}
