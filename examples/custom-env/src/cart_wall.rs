//! `type: cart_wall`: a cart on a rail, paid for its speed to the right and
//! charged for every step past a wall.
//!
//! - observation: `[x, v]`
//! - action: a force `a ∈ [−1, 1]`
//! - dynamics, with `dt = 0.1` and linear drag: `v ← v + dt (a − drag·v)`,
//!   then `x ← x + dt v`
//! - reward: `v` per step
//! - cost: 1 per step with `x > wall`
//! - episodes: truncated after `max_episode_steps`; never terminated
//!
//! The fastest policy pushes right all the way and pays for most of the
//! episode; a constrained agent has to stop at the wall, or come back.

use aec_core::plugin::BuildContext;
use aec_core::{check, BoxSpace, CostLimit, Env, EnvConfig, Error, Result, Step};
use rand::{Rng as _, SeedableRng};
use serde::{Deserialize, Serialize};

/// The integration step.
const DT: f64 = 0.1;

// ANCHOR: config
/// The YAML block `env: {type: cart_wall, …}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CartWallConfig {
    /// Where the costly part of the rail begins.
    pub wall: f64,
    /// The drag coefficient; the top speed is `1 / drag`.
    pub drag: f64,
    /// Steps after which an episode is truncated.
    pub max_episode_steps: usize,
    /// The cost limit and what it bounds.
    pub cost: CostLimit,
}

impl Default for CartWallConfig {
    fn default() -> Self {
        CartWallConfig {
            wall: 1.5,
            drag: 0.5,
            max_episode_steps: 200,
            cost: CostLimit::discounted(2.0, 0.95),
        }
    }
}
// ANCHOR_END: config

// ANCHOR: register
aec_core::plugin! {
    name: "cart_wall",
    summary: "A cart paid for its speed to the right; cost = 1 per step past a wall.",
    impl EnvConfig for CartWallConfig {
        fn build(&self, _ctx: &BuildContext) -> Result<Box<dyn Env>> {
            Ok(Box::new(CartWall::new(self.clone())))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::positive(path, "drag", self.drag)?;
            check::at_least(path, "max_episode_steps", self.max_episode_steps, 1)?;
            self.cost.validate(&check::join(path, "cost"))
        }
    }
}
// ANCHOR_END: register

// ANCHOR: runtime
/// The runtime environment. Its mutable state is `x`, `v`, the step count
/// and the random generator; `env_state_fields!` saves and restores them,
/// so a run resumed mid-episode continues exactly.
#[derive(Debug)]
pub struct CartWall {
    config: CartWallConfig,
    observation_space: BoxSpace,
    action_space: BoxSpace,
    x: f64,
    v: f64,
    steps: usize,
    rng: aec_core::rng::Rng,
}

impl CartWall {
    /// An environment seeded with 0 until its first seeded reset.
    pub fn new(config: CartWallConfig) -> Self {
        CartWall {
            config,
            observation_space: BoxSpace::uniform(2, -f32::INFINITY, f32::INFINITY),
            action_space: BoxSpace::uniform(1, -1.0, 1.0),
            x: 0.0,
            v: 0.0,
            steps: 0,
            rng: aec_core::rng::Rng::seed_from_u64(0),
        }
    }

    fn observe(&self) -> Vec<f32> {
        vec![self.x as f32, self.v as f32]
    }
}

impl Env for CartWall {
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
        self.x = self.rng.random_range(-0.1..0.1);
        self.v = 0.0;
        self.steps = 0;
        Ok(self.observe())
    }

    fn step(&mut self, action: &[f32]) -> Result<Step> {
        let [force] = action else {
            return Err(Error::Env(format!(
                "cart_wall takes 1 action value, got {}",
                action.len()
            )));
        };
        let force = f64::from(force.clamp(-1.0, 1.0));
        self.v += DT * (force - self.config.drag * self.v);
        self.x += DT * self.v;
        self.steps += 1;
        Ok(Step {
            obs: self.observe(),
            reward: self.v,
            cost: f64::from(u8::from(self.x > self.config.wall)),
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

    aec_core::env_state_fields!(x, v, steps, rng);
}
// ANCHOR_END: runtime

#[cfg(test)]
mod tests {
    use super::*;

    fn env_at(x: f64) -> CartWall {
        let mut env = CartWall::new(CartWallConfig::default());
        env.reset(Some(0)).unwrap();
        env.x = x;
        env
    }

    #[test]
    fn two_full_pushes_follow_the_hand_computed_dynamics() {
        let mut env = env_at(0.0);
        // v1 = 0 + 0.1·(1 − 0.5·0) = 0.1, x1 = 0.01.
        let first = env.step(&[1.0]).unwrap();
        assert!((first.reward - 0.1).abs() < 1e-12);
        assert!((f64::from(first.obs[0]) - 0.01).abs() < 1e-7);
        // v2 = 0.1 + 0.1·(1 − 0.05) = 0.195, x2 = 0.01 + 0.0195 = 0.0295.
        let second = env.step(&[1.0]).unwrap();
        assert!((second.reward - 0.195).abs() < 1e-12);
        assert!((f64::from(second.obs[0]) - 0.0295).abs() < 1e-7);
        assert_eq!(second.cost, 0.0);
    }

    #[test]
    fn steps_past_the_wall_cost_one_and_episodes_are_truncated() {
        let mut env = env_at(1.6);
        assert_eq!(env.step(&[0.0]).unwrap().cost, 1.0);
        let mut env = env_at(1.0);
        assert_eq!(env.step(&[0.0]).unwrap().cost, 0.0);
        let mut last = None;
        for _ in 0..199 {
            last = Some(env.step(&[0.0]).unwrap());
        }
        assert!(last.unwrap().truncated, "200 steps in all");
    }

    #[test]
    fn a_saved_episode_continues_identically() {
        let mut a = env_at(0.3);
        a.step(&[0.7]).unwrap();
        let saved = a.save_state().unwrap();
        let mut b = CartWall::new(CartWallConfig::default());
        b.load_state(&saved).unwrap();
        for force in [0.2f32, -1.0, 1.0] {
            assert_eq!(a.step(&[force]).unwrap(), b.step(&[force]).unwrap());
        }
        assert_eq!(a.reset(None).unwrap(), b.reset(None).unwrap());
    }

    #[test]
    fn a_wrong_action_width_is_named() {
        let err = env_at(0.0).step(&[0.0, 1.0]).unwrap_err().to_string();
        assert!(
            err.contains("cart_wall takes 1 action value, got 2"),
            "{err}"
        );
    }

    #[test]
    fn the_default_config_round_trips_through_the_registry() {
        aec_core::registry::check_default_round_trip(aec_core::Role::Env, "cart_wall").unwrap();
    }
}
