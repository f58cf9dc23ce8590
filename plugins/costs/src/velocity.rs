//! `type: velocity`: the FOCOPS speed limit of the paper's Table 1.

use aec_core::plugin::BuildContext;
use aec_core::{
    CostLimit, CostWrapper, CostWrapperConfig, LimitKind, Needs, Readings, Result, Shaped,
};
use serde::{Deserialize, Serialize};

use crate::limits::{check_limit, discounted_unless_stated, speed, velocity_needs};

// ANCHOR: velocity
/// `type: velocity`: the speed limit of FOCOPS and the paper's Table 1. The
/// cost is the robot's speed, and the limit bounds the discounted cost
/// return (the paper's γ_c = 0.99).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VelocityConfig {
    /// The limit; the paper's Table 1 gives one per robot. A bare number
    /// bounds the discounted cost return.
    #[serde(deserialize_with = "discounted_unless_stated")]
    pub limit: CostLimit,
}
// ANCHOR_END: velocity

impl Default for VelocityConfig {
    fn default() -> Self {
        VelocityConfig {
            limit: CostLimit {
                limit: 81.886,
                kind: LimitKind::Discounted,
            },
        }
    }
}

/// The runtime of [`VelocityConfig`].
#[derive(Debug)]
pub struct Velocity {
    limit: CostLimit,
}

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

    fn cost_limit(&self) -> Option<CostLimit> {
        Some(self.limit)
    }
}

aec_core::plugin! {
    name: "velocity",
    summary: "FOCOPS speed limit: cost = |vx|, or ‖(vx, vy)‖ for planar robots; limit on the discounted cost.",
    impl CostWrapperConfig for VelocityConfig {
        fn build(&self, _: &BuildContext) -> Result<Box<dyn CostWrapper>> {
            Ok(Box::new(Velocity { limit: self.limit }))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check_limit(path, &self.limit)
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
        let mut indicator = VelocityIndicatorConfig {
            v_max: 4.9,
            ..Default::default()
        }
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
    fn a_bare_limit_takes_the_tasks_own_kind_and_a_full_one_is_kept() {
        // The design document's form: `cost: { type: velocity, limit: 81.886 }`.
        let velocity: Box<dyn CostWrapperConfig> =
            serde_yaml_ng::from_str("{type: velocity, limit: 81.886}").unwrap();
        let runtime = velocity.build(&BuildContext::default()).unwrap();
        assert_eq!(
            runtime.cost_limit(),
            Some(CostLimit {
                limit: 81.886,
                kind: LimitKind::Discounted
            })
        );
        let circle: crate::CircleConfig = serde_yaml_ng::from_str("limit: 50").unwrap();
        assert_eq!(circle.limit.kind, LimitKind::Discounted);
        assert_eq!(circle.limit.limit, 50.0);
        let indicator: VelocityIndicatorConfig = serde_yaml_ng::from_str("limit: 25").unwrap();
        assert_eq!(indicator.limit.kind, LimitKind::PerEpisode);
        let info: crate::InfoConfig = serde_yaml_ng::from_str("{key: hazard, limit: 10}").unwrap();
        assert_eq!(info.limit.kind, LimitKind::PerEpisode);
        let full: VelocityConfig =
            serde_yaml_ng::from_str("limit: {limit: 200.0, kind: per_episode}").unwrap();
        assert_eq!(
            full.limit,
            CostLimit {
                limit: 200.0,
                kind: LimitKind::PerEpisode
            }
        );
        // Written back, a bare limit is spelled out, so a run's config.yaml
        // says which kind it meant.
        let written = serde_yaml_ng::to_string(&circle).unwrap();
        assert!(written.contains("kind: discounted"), "{written}");
        let wrong = serde_yaml_ng::from_str::<VelocityConfig>("limit: [1, 2]").unwrap_err();
        assert!(
            wrong
                .to_string()
                .contains("expected a number or {limit: <number>, kind: discounted | per_episode}"),
            "{wrong}"
        );
        let unknown_kind =
            serde_yaml_ng::from_str::<VelocityConfig>("limit: {limit: 3, kind: weekly}")
                .unwrap_err();
        assert!(
            unknown_kind.to_string().contains("per_episode"),
            "{unknown_kind}"
        );
    }
}
