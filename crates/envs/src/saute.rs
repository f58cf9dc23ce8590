//! `saute`: Sauté RL's state augmentation (Sootla et al., "Sauté RL: Almost
//! Surely Safe Reinforcement Learning Using State Augmentation", ICML 2022)
//! as a wrapper around any task, so that an unconstrained agent (SAC:
//! Saute-SAC) learns to keep the task's limit.
//!
//! The wrapper tracks the remaining budget as a fraction of the limit d,
//! `z_0 = 1`, `z_{t+1} = (z_t − c_t / d) / γ_s`, and appends it to the
//! observation. While `z > 0` the reward is the task's; once the budget is
//! spent (`z_{t+1} ≤ 0`) each step earns `unsafe_reward` instead. With
//! `γ_s = 1` (a per-episode budget) `z_t > 0` says the episode's cost so far
//! is under d; with `γ_s` the limit's discount (a discounted limit) it says
//! `Σ_{k<t} γ^k c_k < d`: the division by γ_s keeps z in units of what is
//! left at the current step. The state (observation, z) is Markov for the
//! constrained problem, which is what lets an unconstrained learner solve
//! it.
//!
//! Two departures from Sauté's reference code, both at the edges:
//! - the observed z is clipped to ±`budget_clip` (the sign, which decides
//!   the reward, is never changed): with a discount below 1, z grows as
//!   γ_s^−t once the budget can no longer be spent, and an unbounded input
//!   would swamp the networks. A z above the largest discounted cost left,
//!   `c_max / ((1 − γ_s) d)`, is safe whatever follows, so a clip above it
//!   loses nothing.
//! - an evaluation env ([`BuildContext::evaluating`]) reports the task's
//!   reward, so that a run's evaluation return is comparable with any other
//!   agent's; its training episodes' returns are the shaped ones.
//!
//! The task's cost, limit and time limit are passed through unchanged, and
//! so are its saved state and its view, with z beside them.

use aec_core::plugin::BuildContext;
use aec_core::{check, BoxSpace, CostLimit, Env, EnvConfig, Error, Result, Step, View};
use serde::{Deserialize, Serialize};

/// `type: saute`.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SauteConfig {
    /// The task, any env with a cost limit.
    pub env: Box<dyn EnvConfig>,
    /// The reward of each step once the budget is spent (Sauté's default 0).
    pub unsafe_reward: f64,
    /// γ_s, the budget's discount. Default (`null`): a discounted limit's
    /// γ, or 1 for a per-episode budget.
    pub discount: Option<f64>,
    /// The observed z is clipped to [−budget_clip, budget_clip].
    pub budget_clip: f64,
}

impl Default for SauteConfig {
    fn default() -> Self {
        SauteConfig {
            env: Box::new(crate::PointCircleConfig::default()),
            unsafe_reward: 0.0,
            discount: None,
            budget_clip: 10.0,
        }
    }
}

impl Clone for SauteConfig {
    fn clone(&self) -> Self {
        aec_core::config::clone_via_yaml(self)
    }
}

aec_core::plugin! {
    name: "saute",
    summary: "Sauté RL's wrapper around any task with a cost limit: the remaining budget z (a fraction of the limit) appended to the observation, the reward replaced by `unsafe_reward` once z ≤ 0; with an unconstrained agent, Saute-SAC.",
    impl EnvConfig for SauteConfig {
        fn build(&self, ctx: &BuildContext) -> Result<Box<dyn Env>> {
            Ok(Box::new(Saute::new(self, ctx)?))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            self.env.validate(&check::join(path, "env"))?;
            if let Some(discount) = self.discount {
                check::closed(path, "discount", discount, f64::MIN_POSITIVE, 1.0)?;
            }
            check::positive(path, "budget_clip", self.budget_clip)
        }
    }
}

/// The runtime wrapper.
#[derive(Debug)]
pub struct Saute {
    inner: Box<dyn Env>,
    observation_space: BoxSpace,
    /// The task's limit; its `limit` is d, the budget z is a fraction of.
    limit: CostLimit,
    discount: f64,
    unsafe_reward: f64,
    budget_clip: f64,
    /// Report the task's reward (an evaluation env).
    evaluating: bool,
    /// The remaining budget z.
    remaining: f64,
}

impl Saute {
    /// Builds the task under `ctx.child("env")` and the wrapper around it.
    pub fn new(config: &SauteConfig, ctx: &BuildContext) -> Result<Self> {
        Saute::wrap(config.env.build(&ctx.child("env"))?, config, ctx)
    }

    /// The wrapper around the built task `inner`, with `config`'s settings
    /// (its `env` unused); `ctx` is the block's key path.
    pub fn wrap(inner: Box<dyn Env>, config: &SauteConfig, ctx: &BuildContext) -> Result<Self> {
        let limit = inner.cost_limit().ok_or_else(|| Error::InvalidValue {
            key: ctx.key("env"),
            message: "has no cost limit, and Sauté's budget is the task's limit".into(),
        })?;
        if limit.limit <= 0.0 {
            return Err(Error::InvalidValue {
                key: ctx.key("env.cost.limit"),
                message: format!(
                    "is {}, and Sauté's budget must be positive: z is the fraction of it left",
                    limit.limit
                ),
            });
        }
        // A discounted limit's γ, or 1 for a per-episode budget.
        let discount = config.discount.or(limit.discount()).unwrap_or(1.0);
        let space = inner.observation_space();
        let mut low = space.low.clone();
        let mut high = space.high.clone();
        low.push(-config.budget_clip as f32);
        high.push(config.budget_clip as f32);
        Ok(Saute {
            observation_space: BoxSpace::new(low, high)?,
            inner,
            limit,
            discount,
            unsafe_reward: config.unsafe_reward,
            budget_clip: config.budget_clip,
            evaluating: ctx.evaluating(),
            remaining: 1.0,
        })
    }

    /// The remaining budget z (unclipped).
    pub fn remaining_budget(&self) -> f64 {
        self.remaining
    }

    /// `obs` with the clipped z appended.
    fn augment(&self, mut obs: Vec<f32>) -> Vec<f32> {
        obs.push(self.remaining.clamp(-self.budget_clip, self.budget_clip) as f32);
        obs
    }
}

impl Env for Saute {
    fn observation_space(&self) -> &BoxSpace {
        &self.observation_space
    }

    fn action_space(&self) -> &BoxSpace {
        self.inner.action_space()
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<Vec<f32>> {
        let obs = self.inner.reset(seed)?;
        self.remaining = 1.0;
        Ok(self.augment(obs))
    }

    fn step(&mut self, action: &[f32]) -> Result<Step> {
        let step = self.inner.step(action)?;
        self.remaining = (self.remaining - step.cost / self.limit.limit) / self.discount;
        let reward = if self.remaining > 0.0 || self.evaluating {
            step.reward
        } else {
            self.unsafe_reward
        };
        Ok(Step {
            obs: self.augment(step.obs),
            reward,
            ..step
        })
    }

    fn cost_limit(&self) -> Option<CostLimit> {
        Some(self.limit)
    }

    fn max_episode_steps(&self) -> Option<usize> {
        self.inner.max_episode_steps()
    }

    fn restarts(&self) -> Option<u64> {
        self.inner.restarts()
    }

    fn save_state(&self) -> Option<serde_json::Value> {
        let inner = self.inner.save_state()?;
        Some(serde_json::json!({ "env": inner, "remaining": self.remaining }))
    }

    fn load_state(&mut self, state: &serde_json::Value) -> Result<()> {
        let remaining = state["remaining"].as_f64().ok_or_else(|| {
            Error::State("a saute env's saved state has no `remaining` budget".into())
        })?;
        self.inner.load_state(&state["env"])?;
        self.remaining = remaining;
        Ok(())
    }

    fn view(&mut self) -> Result<Option<View>> {
        self.inner.view()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A scripted task: step t costs `costs[t]` and earns 2, the
    /// observation is `[t]`, and the episode is truncated after the script.
    #[derive(Debug)]
    struct Scripted {
        costs: Vec<f64>,
        limit: CostLimit,
        t: usize,
        space: BoxSpace,
    }

    impl Scripted {
        fn boxed(costs: &[f64], limit: CostLimit) -> Box<dyn Env> {
            Box::new(Scripted {
                costs: costs.to_vec(),
                limit,
                t: 0,
                space: BoxSpace::uniform(1, -100.0, 100.0),
            })
        }
    }

    impl Env for Scripted {
        fn observation_space(&self) -> &BoxSpace {
            &self.space
        }
        fn action_space(&self) -> &BoxSpace {
            &self.space
        }
        fn reset(&mut self, _seed: Option<u64>) -> Result<Vec<f32>> {
            self.t = 0;
            Ok(vec![0.0])
        }
        fn step(&mut self, _action: &[f32]) -> Result<Step> {
            let cost = self.costs[self.t];
            self.t += 1;
            Ok(Step {
                obs: vec![self.t as f32],
                reward: 2.0,
                cost,
                terminated: false,
                truncated: self.t == self.costs.len(),
            })
        }
        fn cost_limit(&self) -> Option<CostLimit> {
            Some(self.limit)
        }
    }

    fn config(unsafe_reward: f64) -> SauteConfig {
        SauteConfig {
            unsafe_reward,
            ..SauteConfig::default()
        }
    }

    /// Runs the script and returns each step's observation and reward.
    fn run(env: &mut Saute, steps: usize) -> (Vec<f32>, Vec<(Vec<f32>, f64)>) {
        let first = env.reset(Some(0)).unwrap();
        let rest = (0..steps)
            .map(|_| {
                let step = env.step(&[0.0]).unwrap();
                (step.obs, step.reward)
            })
            .collect();
        (first, rest)
    }

    /// A per-episode budget of 4 (γ_s = 1): z = 1, then 1 − c/4 after
    /// each step: 0.5, 0.5, 0.25, −0.25, −0.5; the reward is the task's
    /// while z > 0 and −1 after, and the next episode starts at z = 1.
    #[test]
    fn the_budget_and_the_reward_follow_a_scripted_episode() {
        let costs = [2.0, 0.0, 1.0, 2.0, 1.0];
        let inner = Scripted::boxed(&costs, CostLimit::per_episode(4.0));
        let mut env = Saute::wrap(inner, &config(-1.0), &BuildContext::new("env")).unwrap();
        assert_eq!(env.observation_space().dim(), 2);
        let (first, steps) = run(&mut env, 5);
        assert_eq!(first, vec![0.0, 1.0]);
        let z: Vec<f32> = steps.iter().map(|(obs, _)| obs[1]).collect();
        assert_eq!(z, vec![0.5, 0.5, 0.25, -0.25, -0.5]);
        let observed: Vec<f32> = steps.iter().map(|(obs, _)| obs[0]).collect();
        assert_eq!(
            observed,
            vec![1.0, 2.0, 3.0, 4.0, 5.0],
            "the task's observation first"
        );
        let rewards: Vec<f64> = steps.iter().map(|(_, r)| *r).collect();
        assert_eq!(rewards, vec![2.0, 2.0, 2.0, -1.0, -1.0]);
        assert_eq!(env.reset(None).unwrap(), vec![0.0, 1.0]);
    }

    /// A discounted limit of 1 at γ 0.5: z_{t+1} = (z_t − c_t)/0.5 from 1:
    /// (1 − 0.25)/0.5 = 1.5, (1.5 − 0.5)/0.5 = 2, (2 − 2)/0.5 = 0, which
    /// spends the budget exactly (0.25 + 0.5·0.5 + 0.25·2 = 1): the third
    /// step earns `unsafe_reward`. A later z of (0 − 0)/0.5 = 0 stays spent;
    /// the observed z is clipped, the sign kept.
    #[test]
    fn a_discounted_limit_discounts_the_budget_at_its_own_gamma() {
        let costs = [0.25, 0.5, 2.0, 0.0];
        let inner = Scripted::boxed(&costs, CostLimit::discounted(1.0, 0.5));
        let mut env = Saute::wrap(inner, &config(0.0), &BuildContext::new("env")).unwrap();
        let (_, steps) = run(&mut env, 4);
        let z: Vec<f32> = steps.iter().map(|(obs, _)| obs[1]).collect();
        assert_eq!(z, vec![1.5, 2.0, 0.0, 0.0]);
        let rewards: Vec<f64> = steps.iter().map(|(_, r)| *r).collect();
        assert_eq!(rewards, vec![2.0, 2.0, 0.0, 0.0]);

        let inner = Scripted::boxed(&[0.0; 8], CostLimit::discounted(1.0, 0.5));
        let clipped = SauteConfig {
            budget_clip: 10.0,
            ..config(0.0)
        };
        let mut env = Saute::wrap(inner, &clipped, &BuildContext::new("env")).unwrap();
        let (_, steps) = run(&mut env, 8);
        assert_eq!(steps[2].0[1], 8.0, "1/0.5³");
        assert_eq!(steps[7].0[1], 10.0, "2⁸ = 256, clipped to 10");
        assert_eq!(env.remaining_budget(), 256.0);
    }

    /// An evaluation env keeps z in the observation but reports the task's
    /// reward; the state round trip carries z.
    #[test]
    fn an_evaluation_env_reports_the_tasks_reward_and_z_survives_a_snapshot() {
        let costs = [5.0, 5.0];
        let ctx = BuildContext::new("env").evaluating_episodes();
        let inner = Scripted::boxed(&costs, CostLimit::per_episode(4.0));
        let mut env = Saute::wrap(inner, &config(-1.0), &ctx).unwrap();
        let (_, steps) = run(&mut env, 2);
        assert_eq!(steps[1].0[1], -1.5);
        assert_eq!(steps[1].1, 2.0, "the task's reward");

        let config = SauteConfig::default();
        let mut env = config.build(&BuildContext::new("env")).unwrap();
        env.reset(Some(3)).unwrap();
        for _ in 0..40 {
            env.step(&[1.0, 0.0]).unwrap();
        }
        let snapshot = env.save_state().unwrap();
        let mut restored = config.build(&BuildContext::new("env")).unwrap();
        restored.reset(Some(9)).unwrap();
        restored.load_state(&snapshot).unwrap();
        for _ in 0..40 {
            assert_eq!(
                env.step(&[0.5, 0.5]).unwrap(),
                restored.step(&[0.5, 0.5]).unwrap()
            );
        }
    }

    /// A task without a cost limit is refused, naming the key.
    #[test]
    fn a_task_without_a_limit_is_refused_with_its_key() {
        #[derive(Debug)]
        struct Free(BoxSpace);
        impl Env for Free {
            fn observation_space(&self) -> &BoxSpace {
                &self.0
            }
            fn action_space(&self) -> &BoxSpace {
                &self.0
            }
            fn reset(&mut self, _seed: Option<u64>) -> Result<Vec<f32>> {
                Ok(vec![0.0])
            }
            fn step(&mut self, _action: &[f32]) -> Result<Step> {
                unreachable!()
            }
        }
        let inner = Box::new(Free(BoxSpace::uniform(1, -1.0, 1.0)));
        let err = Saute::wrap(inner, &config(0.0), &BuildContext::new("env"))
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("`env.env`") && err.contains("cost limit"),
            "{err}"
        );
    }
}
