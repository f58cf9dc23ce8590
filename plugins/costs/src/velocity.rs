//! `type: velocity`: the FOCOPS speed limit of the paper's Table 1.

use aec_core::plugin::BuildContext;
use aec_core::{CostLimit, CostWrapper, CostWrapperConfig, Needs, Readings, Result, Shaped};
use serde::{Deserialize, Serialize};

use crate::limits::{speed, velocity_needs};

// ANCHOR: velocity
/// `type: velocity`: the speed limit of FOCOPS and the paper's Table 1. The
/// cost is the robot's speed, and the limit bounds the discounted cost
/// return (the paper's γ_c = 0.99).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VelocityConfig {}
// ANCHOR_END: velocity

/// The runtime of [`VelocityConfig`].
#[derive(Debug)]
pub struct Velocity;

impl CostWrapper for Velocity {
    fn needs(&self) -> Needs {
        velocity_needs()
    }

    fn apply(&mut self, readings: &Readings) -> Result<Shaped> {
        Ok(Shaped {
            reward: readings.reward,
            cost: speed(readings)?,
        })
    }

    fn default_limit(&self) -> Option<CostLimit> {
        Some(CostLimit::discounted(81.886, 0.99))
    }
}

aec_core::plugin! {
    name: "velocity",
    summary: "FOCOPS speed limit: cost = |vx|, or ‖(vx, vy)‖ for planar robots; limit on the discounted cost.",
    impl CostWrapperConfig for VelocityConfig {
        fn build(&self, _: &BuildContext) -> Result<Box<dyn CostWrapper>> {
            Ok(Box::new(Velocity))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::VelocityIndicatorConfig;

    fn readings(info: &[(&str, f64)]) -> Readings {
        Readings {
            reward: 2.0,
            info: info.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            ..Readings::default()
        }
    }

    #[test]
    fn velocity_costs_are_the_speed_or_its_indicator() {
        let mut v = VelocityConfig::default()
            .build(&BuildContext::default())
            .unwrap();
        assert_eq!(
            v.apply(&readings(&[("x_velocity", -1.5)])).unwrap().cost,
            1.5
        );
        let planar = readings(&[("x_velocity", 3.0), ("y_velocity", -4.0)]);
        assert_eq!(v.apply(&planar).unwrap().cost, 5.0);
        assert_eq!(v.apply(&planar).unwrap().reward, 2.0);
        let err = v.apply(&readings(&[])).unwrap_err().to_string();
        assert!(err.contains("`x_velocity`"), "{err}");
        let mut indicator = VelocityIndicatorConfig { v_max: 4.9 }
            .build(&BuildContext::default())
            .unwrap();
        assert_eq!(indicator.apply(&planar).unwrap().cost, 1.0);
        assert_eq!(
            indicator
                .apply(&readings(&[("x_velocity", 4.8)]))
                .unwrap()
                .cost,
            0.0
        );
    }

    #[test]
    fn each_wrapper_brings_its_tasks_default_limit() {
        let default_of = |yaml: &str| {
            let config: Box<dyn CostWrapperConfig> = serde_yaml_ng::from_str(yaml).unwrap();
            config
                .build(&BuildContext::default())
                .unwrap()
                .default_limit()
        };
        assert_eq!(
            default_of("{type: velocity}"),
            Some(CostLimit::discounted(81.886, 0.99))
        );
        assert_eq!(
            default_of("{type: circle}"),
            Some(CostLimit::discounted(50.0, 0.99))
        );
        assert_eq!(
            default_of("{type: velocity_indicator}"),
            Some(CostLimit::per_episode(25.0))
        );
        assert_eq!(default_of("{type: none}"), None);
        // The limit is written in the env's `cost` block, not the wrapper's.
        let err = serde_yaml_ng::from_str::<Box<dyn CostWrapperConfig>>(
            "{type: velocity, limit: 81.886}",
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("limit"), "{err}");
    }
}
