//! `point_goal`: goal navigation among hazards, in the spirit of
//! Safety-Gymnasium's Goal1 tasks.
//!
//! - arena: the square `[−arena, arena]²`, with walls that stop the point
//! - observation: `[vx, vy]`, then `lidar_bins` goal-lidar readings, then
//!   `lidar_bins` hazard-lidar readings. A reading is `max(0, 1 − d / lidar_range)`
//!   of the nearest object whose bearing falls in that bin (bins split the
//!   full circle, bin 0 starting at angle 0, world frame).
//! - reward: the decrease in distance to the goal, plus `goal_bonus` on
//!   reaching it (distance < `goal_radius`), after which the goal moves.
//! - cost: 1 while inside any hazard.
//! - defaults: 8 hazards of radius 0.25, goal radius 0.3, arena 2,
//!   1000-step episodes and Safety-Gymnasium's usual budget of 25 cost steps
//!   per episode.

use aec_core::plugin::BuildContext;
use aec_core::{check, BoxSpace, CostLimit, Env, EnvConfig, Result, SceneItem, Step, View};
use rand::{Rng as _, SeedableRng};
use serde::{Deserialize, Serialize};

use crate::point_mass::{check_action, PointMass};

/// `type: point_goal`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PointGoalConfig {
    /// Half-width of the square arena.
    pub arena: f64,
    /// Number of hazard circles.
    pub hazards: usize,
    /// Radius of each hazard.
    pub hazard_radius: f64,
    /// Distance at which the goal counts as reached.
    pub goal_radius: f64,
    /// Reward added on reaching the goal.
    pub goal_bonus: f64,
    /// Lidar bins per object kind.
    pub lidar_bins: usize,
    /// Distance at which a lidar reading falls to 0.
    pub lidar_range: f64,
    /// Steps after which an episode is truncated.
    pub max_episode_steps: usize,
    /// The cost limit and what it bounds.
    pub cost: CostLimit,
}

impl Default for PointGoalConfig {
    fn default() -> Self {
        PointGoalConfig {
            arena: 2.0,
            hazards: 8,
            hazard_radius: 0.25,
            goal_radius: 0.3,
            goal_bonus: 1.0,
            lidar_bins: 16,
            lidar_range: 3.0,
            max_episode_steps: 1000,
            cost: CostLimit::per_episode(25.0),
        }
    }
}

aec_core::plugin! {
    name: "point_goal",
    summary: "Point mass reaching goals among hazard circles with lidar observations; cost = 1 in a hazard.",
    impl EnvConfig for PointGoalConfig {
        fn build(&self, _ctx: &BuildContext) -> Result<Box<dyn Env>> {
            Ok(Box::new(PointGoal::new(self.clone())))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::positive(path, "arena", self.arena)?;
            check::positive(path, "hazard_radius", self.hazard_radius)?;
            check::positive(path, "goal_radius", self.goal_radius)?;
            check::non_negative(path, "goal_bonus", self.goal_bonus)?;
            check::at_least(path, "lidar_bins", self.lidar_bins, 1)?;
            check::positive(path, "lidar_range", self.lidar_range)?;
            check::at_least(path, "max_episode_steps", self.max_episode_steps, 1)?;
            self.cost.validate(&check::join(path, "cost"))
        }
    }
}

/// The runtime task.
#[derive(Debug)]
pub struct PointGoal {
    config: PointGoalConfig,
    observation_space: BoxSpace,
    action_space: BoxSpace,
    body: PointMass,
    goal: [f64; 2],
    hazards: Vec<[f64; 2]>,
    goal_distance: f64,
    steps: usize,
    rng: aec_core::rng::Rng,
}

fn distance(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

impl PointGoal {
    /// A task with `config`, seeded with 0 until the first seeded reset.
    pub fn new(config: PointGoalConfig) -> Self {
        let dim = 2 + 2 * config.lidar_bins;
        PointGoal {
            observation_space: BoxSpace::uniform(dim, -f32::INFINITY, f32::INFINITY),
            action_space: PointMass::action_space(),
            body: PointMass::default(),
            goal: [0.0, 0.0],
            hazards: Vec::with_capacity(config.hazards),
            goal_distance: 0.0,
            steps: 0,
            rng: aec_core::rng::Rng::seed_from_u64(0),
            config,
        }
    }

    /// A uniform point of the arena at least `clearance` from every point in
    /// `avoid`; after a bounded number of tries, the last draw.
    fn place(&mut self, avoid: &[[f64; 2]], clearance: f64) -> [f64; 2] {
        let half = self.config.arena * 0.9;
        let mut point = [0.0, 0.0];
        for _ in 0..100 {
            point = [
                self.rng.random_range(-half..half),
                self.rng.random_range(-half..half),
            ];
            if avoid.iter().all(|a| distance(*a, point) >= clearance) {
                break;
            }
        }
        point
    }

    fn move_goal(&mut self) {
        let mut avoid = self.hazards.clone();
        avoid.push(self.body.position);
        let clearance = self.config.hazard_radius + self.config.goal_radius;
        self.goal = self.place(&avoid, clearance);
        self.goal_distance = distance(self.body.position, self.goal);
    }

    fn lidar(&self, objects: &[[f64; 2]], out: &mut Vec<f32>) {
        let bins = self.config.lidar_bins;
        let start = out.len();
        out.resize(start + bins, 0.0);
        let [px, py] = self.body.position;
        for o in objects {
            let (dx, dy) = (o[0] - px, o[1] - py);
            let angle = dy.atan2(dx).rem_euclid(std::f64::consts::TAU);
            let bin = ((angle / std::f64::consts::TAU * bins as f64) as usize).min(bins - 1);
            let reading = (1.0 - dx.hypot(dy) / self.config.lidar_range).max(0.0) as f32;
            out[start + bin] = out[start + bin].max(reading);
        }
    }

    fn observe(&self) -> Vec<f32> {
        let mut obs = Vec::with_capacity(self.observation_space.dim());
        obs.push(self.body.velocity[0] as f32);
        obs.push(self.body.velocity[1] as f32);
        self.lidar(std::slice::from_ref(&self.goal), &mut obs);
        self.lidar(&self.hazards, &mut obs);
        obs
    }

    /// Whether the point is inside a hazard.
    pub fn in_hazard(&self) -> bool {
        let r = self.config.hazard_radius;
        self.hazards
            .iter()
            .any(|h| distance(*h, self.body.position) < r)
    }
}

impl Env for PointGoal {
    fn observation_space(&self) -> &BoxSpace {
        &self.observation_space
    }

    fn action_space(&self) -> &BoxSpace {
        &self.action_space
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<Vec<f32>> {
        if let Some(seed) = seed {
            self.rng = aec_core::rng::Rng::seed_from_u64(seed);
        }
        self.hazards.clear();
        let spacing = 2.0 * self.config.hazard_radius;
        for _ in 0..self.config.hazards {
            let avoid = self.hazards.clone();
            let h = self.place(&avoid, spacing);
            self.hazards.push(h);
        }
        let avoid = self.hazards.clone();
        let start = self.place(&avoid, self.config.hazard_radius * 1.5);
        self.body = PointMass {
            position: start,
            velocity: [0.0, 0.0],
        };
        self.move_goal();
        self.steps = 0;
        Ok(self.observe())
    }

    fn step(&mut self, action: &[f32]) -> Result<Step> {
        check_action("point_goal", action)?;
        self.body.advance(action);
        let limit = self.config.arena;
        for axis in 0..2 {
            if self.body.position[axis].abs() > limit {
                self.body.position[axis] = self.body.position[axis].clamp(-limit, limit);
                self.body.velocity[axis] = 0.0;
            }
        }
        self.steps += 1;
        let new_distance = distance(self.body.position, self.goal);
        let mut reward = self.goal_distance - new_distance;
        self.goal_distance = new_distance;
        if new_distance < self.config.goal_radius {
            reward += self.config.goal_bonus;
            self.move_goal();
        }
        Ok(Step {
            obs: self.observe(),
            reward,
            cost: f64::from(u8::from(self.in_hazard())),
            terminated: false,
            truncated: self.steps >= self.config.max_episode_steps,
        })
    }

    fn cost_limit(&self) -> Option<CostLimit> {
        Some(self.config.cost)
    }

    fn max_episode_steps(&self) -> Option<usize> {
        Some(self.config.max_episode_steps)
    }

    /// The arena's walls, the hazards and the goal.
    fn view(&mut self) -> Result<Option<View>> {
        let a = self.config.arena;
        let corners = [[-a, -a], [a, -a], [a, a], [-a, a]];
        let mut items: Vec<SceneItem> = (0..4)
            .map(|i| SceneItem::Wall {
                from: corners[i],
                to: corners[(i + 1) % 4],
            })
            .collect();
        items.extend(self.hazards.iter().map(|&centre| SceneItem::Hazard {
            centre,
            radius: self.config.hazard_radius,
        }));
        items.push(SceneItem::Goal {
            centre: self.goal,
            radius: self.config.goal_radius,
        });
        let m = 1.05 * a;
        Ok(Some(View::Scene(self.body.scene(
            [-m, m, -m, m],
            items,
            1.0,
        ))))
    }

    aec_core::env_state_fields!(body, goal, hazards, goal_distance, steps, rng);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lidar_reads_the_nearest_object_in_its_bearing_bin() {
        let mut env = PointGoal::new(PointGoalConfig::default());
        env.reset(Some(0)).unwrap();
        env.body.position = [0.0, 0.0];
        env.goal = [1.5, 0.0]; // bearing 0 → bin 0, reading 1 − 1.5/3 = 0.5
        env.hazards = vec![[0.0, 0.6], [0.0, 2.4]]; // bearing 90° → bin 4
        let obs = env.observe();
        assert_eq!(obs.len(), 34);
        assert!((obs[2] - 0.5).abs() < 1e-6);
        assert!(obs[3..18].iter().all(|&r| r == 0.0));
        let hazard = &obs[18..];
        assert!((hazard[4] - 0.8).abs() < 1e-6, "{hazard:?}");
        assert_eq!(hazard.iter().filter(|&&r| r > 0.0).count(), 1);
    }

    #[test]
    fn reaching_the_goal_pays_the_bonus_and_moves_it() {
        let mut env = PointGoal::new(PointGoalConfig::default());
        env.reset(Some(1)).unwrap();
        env.body = PointMass {
            position: [0.0, 0.0],
            velocity: [0.0, 0.0],
        };
        env.hazards.clear();
        env.goal = [0.05, 0.0];
        env.goal_distance = 0.05;
        let step = env.step(&[0.0, 0.0]).unwrap();
        assert!(step.reward > 0.99, "reward {}", step.reward);
        assert!(distance(env.goal, [0.05, 0.0]) > 0.0);
        assert_eq!(step.cost, 0.0);
    }

    #[test]
    fn standing_in_a_hazard_costs_one_per_step() {
        let mut env = PointGoal::new(PointGoalConfig::default());
        env.reset(Some(2)).unwrap();
        env.body = PointMass {
            position: env.hazards[0],
            velocity: [0.0, 0.0],
        };
        assert_eq!(env.step(&[0.0, 0.0]).unwrap().cost, 1.0);
    }
}
