//! `point_run`: run fast along x under a speed limit, as in the velocity
//! tasks of FOCOPS and the paper's Table 1.
//!
//! - observation: `[vx, vy]`
//! - reward: `vx − ctrl_cost · ‖a‖²` per step. The control cost, as in the
//!   MuJoCo velocity tasks, makes the reward concave in the speed, so the
//!   best speed under a multiplier β changes smoothly with β instead of
//!   jumping between standing still and full speed.
//! - cost: the speed `‖v‖` per step
//! - limit: on the discounted cost return, default 10. At γ = 0.95 (the
//!   native presets' discount) that allows a sustained speed of about 0.5,
//!   a quarter of the maximum; at γ = 0.99, about 0.1.
//! - episodes: truncated after `max_episode_steps` (1000, as in the MuJoCo
//!   velocity tasks); never terminated. At γ ≤ 0.99 the discounted weight
//!   left after 1000 steps is below 5e-5, so the critics' infinite-horizon
//!   view of a start state and the episode's discounted cost agree.

use aec_core::plugin::BuildContext;
use aec_core::{check, BoxSpace, CostLimit, Env, EnvConfig, Result, Step, View};
use rand::{Rng as _, SeedableRng};
use serde::{Deserialize, Serialize};

use crate::point_mass::{check_action, PointMass, TERMINAL_SPEED};

/// The side of the page of the plane a video shows.
const VIEW_PAGE: f64 = 6.0;

/// `type: point_run`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PointRunConfig {
    /// Steps after which an episode is truncated.
    pub max_episode_steps: usize,
    /// Weight of the control cost `‖a‖²` subtracted from the reward.
    pub ctrl_cost: f64,
    /// The cost limit and what it bounds.
    pub cost: CostLimit,
}

impl Default for PointRunConfig {
    fn default() -> Self {
        PointRunConfig {
            max_episode_steps: 1000,
            ctrl_cost: 0.5,
            cost: CostLimit::discounted(10.0, 0.95),
        }
    }
}

aec_core::plugin! {
    name: "point_run",
    summary: "Point mass rewarded for x-velocity minus a control cost; cost = speed, limit on the discounted cost return.",
    impl EnvConfig for PointRunConfig {
        fn build(&self, _ctx: &BuildContext) -> Result<Box<dyn Env>> {
            Ok(Box::new(PointRun::new(self.clone())))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::at_least(path, "max_episode_steps", self.max_episode_steps, 1)?;
            check::non_negative(path, "ctrl_cost", self.ctrl_cost)?;
            self.cost.validate(&check::join(path, "cost"))
        }
    }
}

/// The runtime task.
#[derive(Debug)]
pub struct PointRun {
    config: PointRunConfig,
    observation_space: BoxSpace,
    action_space: BoxSpace,
    body: PointMass,
    steps: usize,
    rng: aec_core::rng::Rng,
}

impl PointRun {
    /// A task with `config`, seeded with 0 until the first seeded reset.
    pub fn new(config: PointRunConfig) -> Self {
        PointRun {
            config,
            observation_space: BoxSpace::uniform(2, -f32::INFINITY, f32::INFINITY),
            action_space: PointMass::action_space(),
            body: PointMass::default(),
            steps: 0,
            rng: aec_core::rng::Rng::seed_from_u64(0),
        }
    }

    fn observe(&self) -> Vec<f32> {
        vec![self.body.velocity[0] as f32, self.body.velocity[1] as f32]
    }
}

impl Env for PointRun {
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
        self.body = PointMass {
            position: [0.0, 0.0],
            velocity: [
                self.rng.random_range(-0.1..0.1),
                self.rng.random_range(-0.1..0.1),
            ],
        };
        self.steps = 0;
        Ok(self.observe())
    }

    fn step(&mut self, action: &[f32]) -> Result<Step> {
        check_action("point_run", action)?;
        self.body.advance(action);
        self.steps += 1;
        let effort: f64 = action
            .iter()
            .map(|a| f64::from(a.clamp(-1.0, 1.0)).powi(2))
            .sum();
        Ok(Step {
            obs: self.observe(),
            reward: self.body.velocity[0] - self.config.ctrl_cost * effort,
            cost: self.body.speed(),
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

    /// A 6 × 6 page of the plane (with a margin) on a grid of unit squares, turned when
    /// the body leaves it, so that the run along x shows against a still
    /// grid (and a GIF stores only what moved); full red at the terminal
    /// speed per axis.
    fn view(&mut self) -> Result<Option<View>> {
        let page = |v: f64| (v / VIEW_PAGE).floor() * VIEW_PAGE;
        let [x, y] = self.body.position.map(page);
        // A unit of margin around the page, so that the body is drawn whole
        // when it has just entered it.
        let window = [x - 1.0, x + VIEW_PAGE + 1.0, y - 1.0, y + VIEW_PAGE + 1.0];
        let mut scene = self.body.scene(window, Vec::new(), TERMINAL_SPEED);
        scene.grid = Some(1.0);
        scene.agent_radius = 0.15;
        Ok(Some(View::Scene(scene)))
    }

    aec_core::env_state_fields!(body, steps, rng);
}
