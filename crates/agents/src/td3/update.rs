//! One TD3 update (Fujimoto et al. 2018, Algorithm 1).
//!
//! - target policy smoothing: `a' = clip(μ'(s') + clip(ε, −c, c), −1, 1)`,
//!   `ε ~ N(0, policy_noise²)`;
//! - critic target: `y = r + γ (1 − terminated) reduce(Q'(s', a'))` (the
//!   clipped double Q with the default `min`), loss
//!   [`crate::critic::critic_loss`];
//! - every `policy_delay` updates: the actor loss `−E[V(s, μ(s))]` (`V`:
//!   `actor_value`, TD3's Q_1 by default), then Polyak averaging of the
//!   target actor and critics.
//!
//! With a constraint head the cost critics train on the same smoothed a'
//! every update, the actor loss gains `+ β C(s, μ(s))`, and the cost
//! targets move with the others, on the delayed steps. Ĵc is estimated on
//! `μ(s0)`, the deterministic policy.

use aec_core::metrics::names;
use aec_core::{Batch, Metrics, ReplayBuffer, Result};

use super::Td3;
use crate::actor::actor_loss;
use crate::critic::td_target;
use crate::noise::standard_normal;
use aec_nn::polyak_update;

/// Applies one update from `batch` and records its losses.
pub fn update(
    td3: &mut Td3,
    batch: &Batch,
    replay: &mut ReplayBuffer,
    metrics: &mut Metrics,
) -> Result<()> {
    let config = &td3.config;
    let core = &mut td3.core;
    let action = core.units.to_unit(&batch.action);

    // ---- critic ----
    let noise = standard_normal(&mut core.sampling_rng, batch.len(), core.act_dim);
    let smoothing = (noise * config.policy_noise).clamp(-config.noise_clip, config.noise_clip);
    let next_action =
        tch::no_grad(|| (td3.target_actor.forward(&batch.next_obs) + smoothing).clamp(-1.0, 1.0));
    let next_q = core.reward.target(&batch.next_obs, &next_action); // [B, kept]
    let target =
        tch::no_grad(|| td_target(&batch.reward, &batch.terminated, &next_q, config.gamma));
    let loss = core.reward.td_loss(&batch.obs, &action, &target);
    metrics.push(names::LOSS_REWARD_CRITIC, core.reward.optimize(&loss));
    if let Some(head) = &mut core.constraint {
        let loss = head.update_critic(batch, &action, &next_action);
        metrics.push(names::LOSS_COST_CRITIC, loss);
    }

    // ---- delayed actor and targets ----
    core.updates += 1;
    if core.updates.is_multiple_of(config.policy_delay as u64) {
        let pi = td3.actor.forward(&batch.obs);
        let q_pi = core.reward.actor_value(config.actor_value, &batch.obs, &pi); // [B, 1]
        let actor_loss = actor_loss(None, &q_pi, core.constraint.as_ref(), &batch.obs, &pi);
        td3.actor_adam.backward_step(&actor_loss);
        metrics.push(names::LOSS_ACTOR, actor_loss.double_value(&[]));

        core.update_targets(config.tau);
        polyak_update(&td3.target_actor_params, &td3.actor_params, config.tau);
    }

    if let Some(head) = &mut core.constraint {
        let actor = &td3.actor;
        head.after_update(replay, |states| actor.forward(states), metrics);
    }
    core.reward.metrics(metrics);
    Ok(())
}
