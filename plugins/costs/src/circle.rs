//! `type: circle`: the Circle tasks' reward and cost.

use aec_core::plugin::BuildContext;
use aec_core::{CostLimit, CostWrapper, CostWrapperConfig, Needs, Readings, Result, Shaped};
use serde::{Deserialize, Serialize};

use aec_core::check;

// ANCHOR: circle
/// `type: circle`: the Circle tasks (AntCircle, HumanoidCircle) on any
/// MuJoCo robot with a free root joint. The reward is replaced by
/// `(−y·vx + x·vy) / (1 + |‖(x, y)‖ − radius|)`: speed along the circle,
/// highest on it. A step costs 1 when `|x| > x_limit`. The position is the
/// root's `qpos[0:2]`, and the velocity its change over the step divided by
/// `dt`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CircleConfig {
    /// The circle's radius (10 in FOCOPS' circle tasks).
    pub radius: f64,
    /// The safe strip's half-width (3 for Ant, 2.5 for Humanoid there).
    pub x_limit: f64,
    /// Start every episode on the circle at a uniform angle, as FOCOPS'
    /// tasks do; otherwise the robot starts where the env puts it.
    pub start_on_circle: bool,
}
// ANCHOR_END: circle

impl Default for CircleConfig {
    fn default() -> Self {
        CircleConfig {
            radius: 10.0,
            x_limit: 3.0,
            start_on_circle: true,
        }
    }
}

/// The runtime of [`CircleConfig`].
#[derive(Debug)]
pub struct Circle {
    config: CircleConfig,
}

impl Circle {
    /// The reward and cost of a step from `before` to `after` in `dt`.
    pub fn shape(&self, before: [f64; 2], after: [f64; 2], dt: f64) -> Shaped {
        let velocity = [(after[0] - before[0]) / dt, (after[1] - before[1]) / dt];
        Shaped {
            reward: aec_envs::circle_reward(after, velocity, self.config.radius),
            cost: f64::from(u8::from(after[0].abs() > self.config.x_limit)),
        }
    }
}

impl CostWrapper for Circle {
    fn needs(&self) -> Needs {
        Needs {
            position: true,
            ..Needs::default()
        }
    }

    fn apply(&mut self, readings: &Readings) -> Result<Shaped> {
        let missing = || aec_core::Error::Env("circle: the robot's position was not read".into());
        let before = readings.position_before.ok_or_else(missing)?;
        let after = readings.position_after.ok_or_else(missing)?;
        Ok(self.shape(before, after, readings.dt))
    }

    fn default_limit(&self) -> Option<CostLimit> {
        Some(CostLimit::discounted(50.0, 0.99))
    }

    fn start_position(&self, draw: f64) -> Option<[f64; 2]> {
        self.config.start_on_circle.then(|| {
            let angle = std::f64::consts::TAU * draw;
            [
                self.config.radius * angle.cos(),
                self.config.radius * angle.sin(),
            ]
        })
    }
}

aec_core::plugin! {
    name: "circle",
    summary: "Circle task: reward = speed along a circle of radius r, cost = 1 when |x| > x_limit.",
    impl CostWrapperConfig for CircleConfig {
        fn build(&self, _: &BuildContext) -> Result<Box<dyn CostWrapper>> {
            Ok(Box::new(Circle {
                config: self.clone(),
            }))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::positive(path, "radius", self.radius)?;
            check::positive(path, "x_limit", self.x_limit)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn circle_reward_is_tangential_speed_over_distance_to_the_circle() {
        let circle = Circle {
            config: CircleConfig::default(),
        };
        // On the circle at (10, 0), moving +y at 2/s: reward = x·vy = 20.
        let on = circle.shape([10.0, 0.0], [10.0, 0.2], 0.1);
        assert!((on.reward - 10.0 * 2.0 / (1.0 + (10.0f64.hypot(0.2) - 10.0).abs())).abs() < 1e-12);
        assert_eq!(on.cost, 1.0, "|x| = 10 > 3");
        // At (0, 5), 5 inside the circle, moving −x at 1/s: −y·vx = 5, over 1 + 5.
        let inside = circle.shape([0.1, 5.0], [0.0, 5.0], 0.1);
        assert!((inside.reward - 5.0 / 6.0).abs() < 1e-12);
        assert_eq!(inside.cost, 0.0);
        let start = circle.start_position(0.25).unwrap();
        assert!(start[0].abs() < 1e-12 && (start[1] - 10.0).abs() < 1e-12);
    }
}
