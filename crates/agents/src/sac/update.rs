//! One SAC update (Haarnoja et al. 2018; eqs. 2–3 of the AEC paper).
//!
//! Order, as in CleanRL: critic, then actor, then α, then the targets.
//!
//! - critic target (eq. 2, with the reducer in place of the min):
//!   `y = r + γ (1 − terminated) (reduce(Q'(s', a')) − α log π(a'|s'))`,
//!   `a' ~ π(·|s')`. Truncated transitions bootstrap: only `terminated`
//!   stops it.
//!   With distributional critics (TQC) the reducer returns the kept atoms
//!   and `y` is a target distribution `[B, kept]`.
//! - critic loss ([`critic_loss`]): the sum over members of the mean squared
//!   error to `y`, or with several atoms the quantile Huber loss.
//! - actor loss (eq. 3; eq. 12 for TQC): `E[α log π(a|s) − V(s, a)]`,
//!   `a ~ π(·|s)` reparameterised, with the critics' weights detached; `V`
//!   is the config's `actor_value` of the critics (SAC: the reducer's min,
//!   TQC: the mean over all atoms).
//! - α loss: `−E[log α · (log π(a|s) + H_target)]`.
//!
//! With a constraint head (`cost_critic`), the cost critics train on the same
//! next actions a' (eq. 9), the actor loss gains `+ β C(s, a)` (eq. 10), and
//! β follows the head's multiplier.

use aec_core::metrics::names;
use aec_core::{Batch, Metrics, ReplayBuffer, Result};
use tch::{Kind, Tensor};

use super::Sac;
use crate::critic_terms::{actor_value, critic_loss};
use crate::noise::standard_normal;

/// Applies one update from `batch` and records its losses.
pub fn update(
    sac: &mut Sac,
    batch: &Batch,
    replay: &mut ReplayBuffer,
    metrics: &mut Metrics,
) -> Result<()> {
    let batch_size = batch.len();
    let action = sac.to_unit(&batch.action);
    let alpha = sac.log_alpha.exp().detach();

    // ---- critic ----
    let noise = standard_normal(&mut sac.sampling_rng, batch_size, sac.act_dim);
    let next = tch::no_grad(|| sac.actor.sample(&batch.next_obs, &noise));
    let target: Tensor = tch::no_grad(|| {
        let next_q = sac.critics.reducer.reduce(
            &sac.critics
                .reward
                .forward_target(&batch.next_obs, &next.action),
        );
        let soft_value: Tensor = next_q - &alpha * &next.log_prob; // [B, kept]
        let not_done: Tensor = 1.0 - &batch.terminated; // [B, 1]
        &batch.reward + not_done * soft_value * sac.settings.gamma
    }); // [B, kept]
    let q = sac.critics.reward.forward(&batch.obs, &action); // [N, B, atoms]
    let critic_loss = critic_loss(&q, &target);
    sac.critics.reward.optimize(&critic_loss);
    if let Some(head) = &mut sac.critics.constraint {
        let loss = head.update_critic(batch, &action, &next.action, sac.settings.gamma);
        metrics.push(names::LOSS_COST_CRITIC, loss);
    }

    // ---- actor ----
    let noise = standard_normal(&mut sac.sampling_rng, batch_size, sac.act_dim);
    let sample = sac.actor.sample(&batch.obs, &noise);
    let q_pi = actor_value(
        sac.settings.actor_value,
        &sac.critics
            .reward
            .forward_input_grad(&batch.obs, &sample.action),
        sac.critics.reducer.as_ref(),
    ); // [B, 1]
    let entropy_term = &alpha * &sample.log_prob;
    let actor_loss = match &sac.critics.constraint {
        Some(head) => head.actor_loss(&entropy_term, &q_pi, &batch.obs, &sample.action),
        None => (entropy_term - q_pi).mean(Kind::Float),
    };
    sac.actor_adam.backward_step(&actor_loss);

    // ---- entropy coefficient ----
    if sac.settings.learn_alpha {
        let log_prob = sample.log_prob.detach();
        let alpha_loss = -(&sac.log_alpha * (log_prob + sac.target_entropy)).mean(Kind::Float);
        sac.alpha_adam.backward_step(&alpha_loss);
    }

    sac.critics.update_targets(sac.settings.tau);
    sac.updates += 1;
    if let Some(head) = &mut sac.critics.constraint {
        let (actor, rng, act_dim) = (&sac.actor, &mut sac.sampling_rng, sac.act_dim);
        // Ĵc = E_{s0}[C(s0, π(s0))] with actions sampled from the policy.
        let policy = |states: &Tensor| {
            let noise = standard_normal(rng, states.size()[0] as usize, act_dim);
            actor.sample(states, &noise).action
        };
        head.after_update(replay, policy, metrics);
    }

    metrics.push(names::LOSS_REWARD_CRITIC, scalar(&critic_loss));
    metrics.push(names::LOSS_ACTOR, scalar(&actor_loss));
    metrics.push(names::ENTROPY_ALPHA, sac.alpha());
    sac.critics.reducer.metrics(metrics);
    Ok(())
}

fn scalar(t: &Tensor) -> f64 {
    t.double_value(&[])
}
