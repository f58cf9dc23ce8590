//! The cost wrappers of the paper's tasks, each a registered `env.cost`
//! plugin of a `gymnasium` env.
//!
//! | `type` | cost per step | reward | default limit |
//! |---|---|---|---|
//! | `velocity` | `\|vx\|`, or `‖(vx, vy)‖` for robots that report `y_velocity` (FOCOPS) | the env's | discounted, per task |
//! | `velocity_indicator` | `1{speed > v_max}` (Safety-Gymnasium's velocity tasks) | the env's | 25 per episode |
//! | `circle` | `1{\|x\| > x_limit}` | `(−y·vx + x·vy)/(1 + \|‖p‖ − r\|)` | 50, discounted |
//! | `info` | `info[key]` | the env's | 25 per episode |
//! | `none` | 0 | the env's | none: an unconstrained task |

use aec_core::{
    check, CostLimit, CostWrapper, CostWrapperConfig, LimitKind, Needs, Readings, Result, Shaped,
};
use serde::{Deserialize, Serialize};

const X_VELOCITY: &str = "x_velocity";
const Y_VELOCITY: &str = "y_velocity";

/// The speed a velocity cost measures: |vx|, or the planar norm when the
/// robot reports `y_velocity` (Ant, Humanoid, Swimmer in gymnasium's v4).
fn speed(readings: &Readings) -> Result<f64> {
    let vx = readings.info(X_VELOCITY)?;
    Ok(match readings.info.get(Y_VELOCITY) {
        Some(vy) => vx.hypot(*vy),
        None => vx.abs(),
    })
}

fn velocity_needs() -> Needs {
    Needs {
        info_keys: vec![X_VELOCITY.into()],
        optional_info_keys: vec![Y_VELOCITY.into()],
        position: false,
    }
}

/// A `limit` that may be a bare number, then a bound on the discounted cost
/// return (the velocity and circle tasks' convention).
fn discounted_unless_stated<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> std::result::Result<CostLimit, D::Error> {
    CostLimit::deserialize_or_number(deserializer, LimitKind::Discounted)
}

/// A `limit` that may be a bare number, then a budget per episode
/// (Safety-Gymnasium's convention).
fn per_episode_unless_stated<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> std::result::Result<CostLimit, D::Error> {
    CostLimit::deserialize_or_number(deserializer, LimitKind::PerEpisode)
}

fn check_limit(path: &str, limit: &CostLimit) -> Result<()> {
    check::non_negative(&check::join(path, "limit"), "limit", limit.limit)
}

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

#[typetag::serde(name = "velocity")]
impl CostWrapperConfig for VelocityConfig {
    fn build(&self) -> Result<Box<dyn CostWrapper>> {
        Ok(Box::new(Velocity { limit: self.limit }))
    }

    fn validate(&self, path: &str) -> Result<()> {
        check_limit(path, &self.limit)
    }
}

aec_core::register_plugin!(
    CostWrapper,
    "velocity",
    "FOCOPS speed limit: cost = |vx|, or ‖(vx, vy)‖ for planar robots; limit on the discounted cost.",
    VelocityConfig
);

/// `type: velocity_indicator`: Safety-Gymnasium's velocity tasks, a cost of
/// 1 in every step faster than `v_max`, and a budget per episode.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct VelocityIndicatorConfig {
    /// The speed above which a step costs 1.
    pub v_max: f64,
    /// The budget; a bare number is per episode.
    #[serde(deserialize_with = "per_episode_unless_stated")]
    pub limit: CostLimit,
}

impl Default for VelocityIndicatorConfig {
    fn default() -> Self {
        VelocityIndicatorConfig {
            v_max: 1.0,
            limit: CostLimit {
                limit: 25.0,
                kind: LimitKind::PerEpisode,
            },
        }
    }
}

/// The runtime of [`VelocityIndicatorConfig`].
#[derive(Debug)]
pub struct VelocityIndicator {
    v_max: f64,
    limit: CostLimit,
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

    fn cost_limit(&self) -> Option<CostLimit> {
        Some(self.limit)
    }
}

#[typetag::serde(name = "velocity_indicator")]
impl CostWrapperConfig for VelocityIndicatorConfig {
    fn build(&self) -> Result<Box<dyn CostWrapper>> {
        Ok(Box::new(VelocityIndicator {
            v_max: self.v_max,
            limit: self.limit,
        }))
    }

    fn validate(&self, path: &str) -> Result<()> {
        check::positive(path, "v_max", self.v_max)?;
        check_limit(path, &self.limit)
    }
}

aec_core::register_plugin!(
    CostWrapper,
    "velocity_indicator",
    "Safety-Gymnasium speed limit: cost = 1 when the speed exceeds v_max; budget per episode.",
    VelocityIndicatorConfig
);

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
    /// The limit (50 in the paper's Table 2); a bare number bounds the
    /// discounted cost return.
    #[serde(deserialize_with = "discounted_unless_stated")]
    pub limit: CostLimit,
}
// ANCHOR_END: circle

impl Default for CircleConfig {
    fn default() -> Self {
        CircleConfig {
            radius: 10.0,
            x_limit: 3.0,
            start_on_circle: true,
            limit: CostLimit {
                limit: 50.0,
                kind: LimitKind::Discounted,
            },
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
        let [x, y] = after;
        let (vx, vy) = ((after[0] - before[0]) / dt, (after[1] - before[1]) / dt);
        Shaped {
            reward: (-y * vx + x * vy) / (1.0 + (x.hypot(y) - self.config.radius).abs()),
            cost: f64::from(u8::from(x.abs() > self.config.x_limit)),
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

    fn cost_limit(&self) -> Option<CostLimit> {
        Some(self.config.limit)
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

#[typetag::serde(name = "circle")]
impl CostWrapperConfig for CircleConfig {
    fn build(&self) -> Result<Box<dyn CostWrapper>> {
        Ok(Box::new(Circle {
            config: self.clone(),
        }))
    }

    fn validate(&self, path: &str) -> Result<()> {
        check::positive(path, "radius", self.radius)?;
        check::positive(path, "x_limit", self.x_limit)?;
        check_limit(path, &self.limit)
    }
}

aec_core::register_plugin!(
    CostWrapper,
    "circle",
    "Circle task: reward = speed along a circle of radius r, cost = 1 when |x| > x_limit.",
    CircleConfig
);

/// `type: info`: the cost an environment already reports in its step info.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InfoConfig {
    /// The `info` entry holding the cost.
    pub key: String,
    /// The budget; a bare number is per episode.
    #[serde(deserialize_with = "per_episode_unless_stated")]
    pub limit: CostLimit,
}

impl Default for InfoConfig {
    fn default() -> Self {
        InfoConfig {
            key: "cost".into(),
            limit: CostLimit {
                limit: 25.0,
                kind: LimitKind::PerEpisode,
            },
        }
    }
}

/// The runtime of [`InfoConfig`].
#[derive(Debug)]
pub struct Info {
    key: String,
    limit: CostLimit,
}

impl CostWrapper for Info {
    fn needs(&self) -> Needs {
        Needs {
            info_keys: vec![self.key.clone()],
            ..Needs::default()
        }
    }

    fn apply(&mut self, readings: &Readings) -> Result<Shaped> {
        Ok(Shaped {
            reward: readings.reward,
            cost: readings.info(&self.key)?,
        })
    }

    fn cost_limit(&self) -> Option<CostLimit> {
        Some(self.limit)
    }
}

#[typetag::serde(name = "info")]
impl CostWrapperConfig for InfoConfig {
    fn build(&self) -> Result<Box<dyn CostWrapper>> {
        Ok(Box::new(Info {
            key: self.key.clone(),
            limit: self.limit,
        }))
    }

    fn validate(&self, path: &str) -> Result<()> {
        if self.key.is_empty() {
            return Err(aec_core::Error::InvalidValue {
                key: check::join(path, "key"),
                message: "must name an info entry".into(),
            });
        }
        check_limit(path, &self.limit)
    }
}

aec_core::register_plugin!(
    CostWrapper,
    "info",
    "Cost = info[key], a cost the environment reports itself.",
    InfoConfig
);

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

    fn cost_limit(&self) -> Option<CostLimit> {
        None
    }
}

#[typetag::serde(name = "none")]
impl CostWrapperConfig for NoCostConfig {
    fn build(&self) -> Result<Box<dyn CostWrapper>> {
        Ok(Box::new(NoCost))
    }
}

aec_core::register_plugin!(
    CostWrapper,
    "none",
    "No cost and no limit: an unconstrained gymnasium task.",
    NoCostConfig
);

#[cfg(test)]
mod tests {
    use super::*;

    fn readings(info: &[(&str, f64)]) -> Readings {
        Readings {
            reward: 2.0,
            info: info.iter().map(|(k, v)| (k.to_string(), *v)).collect(),
            ..Readings::default()
        }
    }

    #[test]
    fn velocity_costs_are_the_speed_or_its_indicator() {
        let mut v = VelocityConfig::default().build().unwrap();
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
        .build()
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

    #[test]
    fn every_wrapper_is_registered_with_a_round_tripping_default() {
        for name in ["velocity", "velocity_indicator", "circle", "info", "none"] {
            aec_core::registry::check_default_round_trip(aec_core::Role::CostWrapper, name)
                .unwrap();
        }
    }

    #[test]
    fn a_bare_limit_takes_the_tasks_own_kind_and_a_full_one_is_kept() {
        // The design document's form: `cost: { type: velocity, limit: 81.886 }`.
        let velocity: Box<dyn CostWrapperConfig> =
            serde_yaml::from_str("{type: velocity, limit: 81.886}").unwrap();
        let runtime = velocity.build().unwrap();
        assert_eq!(
            runtime.cost_limit(),
            Some(CostLimit {
                limit: 81.886,
                kind: LimitKind::Discounted
            })
        );
        let circle: CircleConfig = serde_yaml::from_str("limit: 50").unwrap();
        assert_eq!(circle.limit.kind, LimitKind::Discounted);
        assert_eq!(circle.limit.limit, 50.0);
        let indicator: VelocityIndicatorConfig = serde_yaml::from_str("limit: 25").unwrap();
        assert_eq!(indicator.limit.kind, LimitKind::PerEpisode);
        let info: InfoConfig = serde_yaml::from_str("{key: hazard, limit: 10}").unwrap();
        assert_eq!(info.limit.kind, LimitKind::PerEpisode);
        let full: VelocityConfig =
            serde_yaml::from_str("limit: {limit: 200.0, kind: per_episode}").unwrap();
        assert_eq!(
            full.limit,
            CostLimit {
                limit: 200.0,
                kind: LimitKind::PerEpisode
            }
        );
        // Written back, a bare limit is spelled out, so a run's config.yaml
        // says which kind it meant.
        let written = serde_yaml::to_string(&circle).unwrap();
        assert!(written.contains("kind: discounted"), "{written}");
        let wrong = serde_yaml::from_str::<VelocityConfig>("limit: [1, 2]").unwrap_err();
        assert!(
            wrong
                .to_string()
                .contains("expected a number or {limit: <number>, kind: discounted | per_episode}"),
            "{wrong}"
        );
        let unknown_kind =
            serde_yaml::from_str::<VelocityConfig>("limit: {limit: 3, kind: weekly}").unwrap_err();
        assert!(
            unknown_kind.to_string().contains("per_episode"),
            "{unknown_kind}"
        );
    }
}
