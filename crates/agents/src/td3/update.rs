//! One TD3 update (Fujimoto et al. 2018, Algorithm 1).
//!
//! - target policy smoothing: `a' = clip(μ'(s') + clip(ε, −c, c), −1, 1)`,
//!   `ε ~ N(0, policy_noise²)`;
//! - critic target: `y = r + γ (1 − terminated) reduce(Q'(s', a'))` (the
//!   clipped double Q with the default `min`), loss [`critic_loss`];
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
use tch::{Kind, Tensor};

use super::Td3;
use crate::critic_terms::{actor_value, critic_loss};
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
    let action = td3.units.to_unit(&batch.action);

    // ---- critic ----
    let noise = standard_normal(&mut td3.sampling_rng, batch.len(), td3.act_dim);
    let smoothing = (noise * config.policy_noise).clamp(-config.noise_clip, config.noise_clip);
    let next_action =
        tch::no_grad(|| (td3.target_actor.forward(&batch.next_obs) + smoothing).clamp(-1.0, 1.0));
    let target: Tensor = tch::no_grad(|| {
        let next_q = td3.critics.reducer.reduce(
            &td3.critics
                .reward
                .forward_target(&batch.next_obs, &next_action),
        ); // [B, kept]
        let not_done: Tensor = 1.0 - &batch.terminated; // [B, 1]
        &batch.reward + not_done * next_q * config.gamma
    });
    let q = td3.critics.reward.forward(&batch.obs, &action); // [N, B, atoms]
    let loss = critic_loss(&q, &target);
    td3.critics.reward.optimize(&loss);
    metrics.push(names::LOSS_REWARD_CRITIC, loss.double_value(&[]));
    if let Some(head) = &mut td3.critics.constraint {
        let loss = head.update_critic(batch, &action, &next_action, config.gamma);
        metrics.push(names::LOSS_COST_CRITIC, loss);
    }

    // ---- delayed actor and targets ----
    td3.updates += 1;
    if td3.updates % config.policy_delay as u64 == 0 {
        let pi = td3.actor.forward(&batch.obs);
        let q_pi = actor_value(
            config.actor_value,
            &td3.critics.reward.forward_input_grad(&batch.obs, &pi),
            td3.critics.reducer.as_ref(),
        ); // [B, 1]
        let actor_loss = match &td3.critics.constraint {
            Some(head) => {
                let no_entropy = Tensor::zeros_like(&q_pi);
                head.actor_loss(&no_entropy, &q_pi, &batch.obs, &pi)
            }
            None => (-q_pi).mean(Kind::Float),
        };
        td3.actor_adam.backward_step(&actor_loss);
        metrics.push(names::LOSS_ACTOR, actor_loss.double_value(&[]));

        td3.critics.update_targets(config.tau);
        polyak_update(&td3.target_actor_params, &td3.actor_params, config.tau);
    }

    if let Some(head) = &mut td3.critics.constraint {
        let actor = &td3.actor;
        head.after_update(replay, |states| actor.forward(states), metrics);
    }
    td3.critics.reducer.metrics(metrics);
    Ok(())
}
