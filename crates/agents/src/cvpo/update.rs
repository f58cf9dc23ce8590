//! One CVPO update (Liu et al. 2022, Algorithm 1), in FSRL's order:
//! critics, E-step, M-step, then π_old and the targets.
//!
//! - **Critics.** `y = r + γ (1 − terminated) reduce(Q'(s', a'))` and
//!   `y_c = c + γ_c (1 − terminated) reduce(C'(s', a'))`, with
//!   `a' = clip(a'_raw, −1, 1)`, `a'_raw ~ π(·|s')` the current policy; no
//!   entropy term.
//! - **E-step.** K actions per state from π_old, `[K, B, A]`, valued by both
//!   online critics' reducers in one batched pass over `[K·B, ·]` at the
//!   clipped (executed) actions; the dual over (η, λ) is solved
//!   ([`super::e_step`]), giving weights `q: [K, B]`.
//! - **M-step.** `iterations` Adam steps on the decoupled fit
//!   `−mean_s Σ_k q_k (log N(a_k; μ, σ_old) + log N(a_k; μ_old, σ))` plus
//!   `α_μ KL_μ + α_σ KL_σ` (each half of the fit moves one parameter), the
//!   multipliers first stepped by
//!   `α ← clip(α + lr (KL − ε), 0, max)` at the iterate's KL. The likelihood
//!   is of the raw (unclipped) samples, which are what π_old drew.
//! - Every `old_policy_every` updates π_old becomes the actor; then Polyak
//!   averaging of both critics' targets, and the Ĵc diagnostic.

use aec_core::metrics::names;
use aec_core::{Batch, Metrics, ReplayBuffer, Result};
use aec_nn::{decoupled_gaussian_kl, Gaussian};
use tch::{Kind, Tensor};

use super::e_step::{effective_sample_size, DualProblem};
use super::metric_names as m;
use super::Cvpo;
use crate::noise::standard_normal;

/// Applies one update from `batch` and records its metrics.
pub fn update(
    cvpo: &mut Cvpo,
    batch: &Batch,
    replay: &mut ReplayBuffer,
    metrics: &mut Metrics,
) -> Result<()> {
    let (b, act_dim) = (batch.len(), cvpo.core.act_dim);
    let obs_dim = batch.obs.size()[1];
    let samples = cvpo.config.e_step.samples;
    let action = cvpo.core.units.to_unit(&batch.action);

    // ---- critics ----
    let noise = standard_normal(&mut cvpo.core.sampling_rng, b, act_dim);
    let next_action = tch::no_grad(|| cvpo.actor.sample_clipped(&batch.next_obs, &noise));
    let reward_loss = cvpo.core.reward.td_step(
        batch,
        &batch.reward,
        &action,
        &next_action,
        cvpo.config.gamma,
    );
    let cost_loss = cvpo.cost.update_critic(batch, &action, &next_action);

    // ---- E-step ----
    let old = tch::no_grad(|| cvpo.old_actor.distribution(&batch.obs)); // [B, A] each
    let noise = standard_normal(&mut cvpo.core.sampling_rng, samples * b, act_dim).view([
        samples as i64,
        b as i64,
        act_dim as i64,
    ]);
    let sampled = old.sample(&noise); // [K, B, A], raw
    let flat_obs = batch
        .obs
        .unsqueeze(0)
        .expand([samples as i64, b as i64, obs_dim], false)
        .reshape([-1, obs_dim]); // [K·B, O]
    let flat_action = sampled.clamp(-1.0, 1.0).reshape([-1, act_dim as i64]); // [K·B, A]
                                                                              // [K·B] → [K, B] → [B, K] row-major, as the dual reads it.
    let state_major = |values: Tensor| -> Vec<f64> {
        Vec::<f64>::try_from(
            values
                .view([samples as i64, b as i64])
                .transpose(0, 1)
                .contiguous()
                .view([-1])
                .to_kind(Kind::Double),
        )
        .expect("critic values are a float tensor")
    };
    let q = state_major(cvpo.core.reward.reduced_value(&flat_obs, &flat_action));
    let q_cost = state_major(cvpo.cost.critic().reduced_value(&flat_obs, &flat_action));
    let problem = DualProblem {
        q: &q,
        q_cost: &q_cost,
        samples,
        kl_bound: cvpo.config.e_step.kl,
        cost_bound: cvpo.cost.discounted_bound(),
        max_dual: cvpo.config.e_step.max_dual,
    };
    let solution = problem.solve((cvpo.duals.eta, cvpo.duals.lambda));
    let (eta, lambda) = (solution.point.eta, solution.point.lambda);
    let weights_by_state = problem.weights(eta, lambda);
    let ess = effective_sample_size(&weights_by_state, samples);
    let weights = Tensor::from_slice(&weights_by_state)
        .view([b as i64, samples as i64])
        .transpose(0, 1); // [K, B]
    cvpo.duals.eta = eta;
    cvpo.duals.lambda = lambda;

    // ---- M-step ----
    let step = &cvpo.config.m_step;
    let mut actor_loss = 0.0;
    for _ in 0..step.iterations {
        let new = cvpo.actor.distribution(&batch.obs);
        let mean_fit = Gaussian {
            mean: new.mean.shallow_clone(),
            std: old.std.shallow_clone(),
        }
        .log_prob(&sampled); // [K, B]
        let std_fit = Gaussian {
            mean: old.mean.shallow_clone(),
            std: new.std.shallow_clone(),
        }
        .log_prob(&sampled); // [K, B]
        let fit = -(&weights * (mean_fit + std_fit))
            .sum_dim_intlist([0i64].as_slice(), false, Kind::Float)
            .mean(Kind::Float);
        let (kl_mean, kl_std) = decoupled_gaussian_kl(&old, &new);
        let d = &mut cvpo.duals;
        d.alpha_mean = (d.alpha_mean + step.dual_lr * (kl_mean.double_value(&[]) - step.kl_mean))
            .clamp(0.0, step.max_dual);
        d.alpha_std = (d.alpha_std + step.dual_lr * (kl_std.double_value(&[]) - step.kl_std))
            .clamp(0.0, step.max_dual);
        let loss = fit + kl_mean * d.alpha_mean + kl_std * d.alpha_std;
        cvpo.actor_adam.backward_step(&loss);
        actor_loss = loss.double_value(&[]);
    }
    // How far this update moved the policy from π_old.
    let (kl_mean, kl_std) = tch::no_grad(|| {
        let moved = cvpo.actor.distribution(&batch.obs);
        decoupled_gaussian_kl(&old, &moved)
    });

    // ---- π_old, targets, diagnostics ----
    cvpo.core.updates += 1;
    if cvpo
        .core
        .updates
        .is_multiple_of(cvpo.config.old_policy_every as u64)
    {
        cvpo.refresh_old_policy();
    }
    cvpo.core.reward.update_targets(cvpo.config.tau);
    cvpo.cost.update_targets(cvpo.config.tau);
    let (actor, rng) = (&cvpo.actor, &mut cvpo.core.sampling_rng);
    let policy = |states: &Tensor| {
        let noise = standard_normal(rng, states.size()[0] as usize, act_dim);
        actor.sample_clipped(states, &noise)
    };
    super::cost::after_update(&mut cvpo.cost, replay, policy, metrics);

    metrics.push(names::LOSS_REWARD_CRITIC, reward_loss);
    metrics.push(names::LOSS_COST_CRITIC, cost_loss);
    metrics.push(names::LOSS_ACTOR, actor_loss);
    metrics.push(m::ETA, eta);
    metrics.push(m::LAMBDA, lambda);
    metrics.push(m::E_STEP_KL, solution.point.kl);
    metrics.push(m::E_STEP_COST, solution.point.expected_cost);
    metrics.push(m::ESS, ess);
    metrics.push(m::KL_MEAN, kl_mean.double_value(&[]));
    metrics.push(m::KL_STD, kl_std.double_value(&[]));
    metrics.push(m::ALPHA_MEAN, cvpo.duals.alpha_mean);
    metrics.push(m::ALPHA_STD, cvpo.duals.alpha_std);
    cvpo.core.reward.metrics(metrics);
    Ok(())
}
