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
//! - critic loss ([`crate::critic::critic_loss`]): the sum over members of the mean squared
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
use aec_core::{profile, Batch, Metrics, ReplayBuffer, Result};
use tch::{Kind, Tensor};

use super::Sac;
use crate::actor::actor_loss;
use crate::critic::td_target;
use crate::noise::standard_normal;

/// Applies one update from `batch` and records its losses.
pub fn update(
    sac: &mut Sac,
    batch: &Batch,
    replay: &mut ReplayBuffer,
    metrics: &mut Metrics,
) -> Result<()> {
    let batch_size = batch.len();
    let core = &mut sac.core;
    let action = core.units.to_unit(&batch.action);
    let alpha = sac.log_alpha.exp().detach();

    // ---- critic ----
    let noise = standard_normal(&mut core.sampling_rng, batch_size, core.act_dim);
    let next = tch::no_grad(|| sac.actor.sample(&batch.next_obs, &noise));
    let next_q = core.reward.target(&batch.next_obs, &next.action); // [B, kept]
    let target = tch::no_grad(|| {
        let soft_value: Tensor = next_q - &alpha * &next.log_prob; // [B, kept]
        td_target(
            &batch.reward,
            &batch.terminated,
            &soft_value,
            sac.settings.gamma,
        )
    }); // [B, kept]
    let critic_loss = core.reward.td_loss(&batch.obs, &action, &target);
    let critic_loss = core.reward.optimize(&critic_loss);
    profile::lap("update: reward critic");
    if let Some(head) = &mut core.constraint {
        let loss = head.update_critic(batch, &action, &next.action);
        metrics.push(names::LOSS_COST_CRITIC, loss);
        profile::lap("update: cost critic");
    }

    // ---- actor ----
    let noise = standard_normal(&mut core.sampling_rng, batch_size, core.act_dim);
    let sample = sac.actor.sample(&batch.obs, &noise);
    let q_pi = core
        .reward
        .actor_value(sac.settings.actor_value, &batch.obs, &sample.action); // [B, 1]
    let entropy_term = &alpha * &sample.log_prob;
    let actor_loss = actor_loss(
        Some(&entropy_term),
        &q_pi,
        core.constraint.as_ref(),
        &batch.obs,
        &sample.action,
    );
    sac.actor_adam.backward_step(&actor_loss);
    profile::lap("update: actor");

    // ---- entropy coefficient ----
    if sac.settings.learn_alpha {
        let log_prob = sample.log_prob.detach();
        let alpha_loss = -(&sac.log_alpha * (log_prob + sac.target_entropy)).mean(Kind::Float);
        sac.alpha_adam.backward_step(&alpha_loss);
    }

    core.update_targets(sac.settings.tau);
    core.updates += 1;
    profile::lap("update: alpha, target networks");
    if let Some(head) = &mut core.constraint {
        let (actor, rng, act_dim) = (&sac.actor, &mut core.sampling_rng, core.act_dim);
        // Ĵc = E_{s0}[C(s0, π(s0))] with actions sampled from the policy.
        let policy = |states: &Tensor| {
            let noise = standard_normal(rng, states.size()[0] as usize, act_dim);
            actor.sample(states, &noise).action
        };
        head.after_update(replay, policy, metrics);
        profile::lap("update: Jc estimate, multiplier");
    }

    metrics.push(names::LOSS_REWARD_CRITIC, critic_loss);
    metrics.push(names::LOSS_ACTOR, actor_loss.double_value(&[]));
    metrics.push(names::ENTROPY_ALPHA, sac.log_alpha.exp().double_value(&[0]));
    core.reward.metrics(metrics);
    Ok(())
}
