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
//!   `−mean_{k,s} q_k (log N(a_k; μ, σ_old) + log N(a_k; μ_old, σ))`
//!   ([`weighted_likelihood_loss`]: the mean over the K samples as well as
//!   the states, FSRL's scale) plus `α_μ KL_μ + α_σ KL_σ` (each half of the
//!   fit moves one parameter), the multipliers first stepped at the
//!   iterate's KL: Adam on `α (ε − KL)` (FSRL's) or
//!   `α ← clip(α + lr (KL − ε), 0, max)`, and used clipped to [0, max]. The
//!   likelihood is of the raw (unclipped) samples, which are what π_old drew.
//! - Every `old_policy_every` updates (a block) π_old becomes the actor and,
//!   with `m_step.reset_duals`, the multipliers restart from 0; then Polyak
//!   averaging of both critics' targets, and the Ĵc diagnostic.

use aec_core::metrics::names;
use aec_core::{Batch, Metrics, ReplayBuffer, Result};
use aec_nn::{decoupled_gaussian_kl, Gaussian};
use tch::{Kind, Tensor};

use super::config::{DualSolver, KlDualOptimizer};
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
    let start = (cvpo.duals.eta, cvpo.duals.lambda);
    let solution = match cvpo.config.e_step.solver {
        DualSolver::Exact => problem.solve(start),
        DualSolver::Adam => problem.adam_step(
            start,
            &mut cvpo.duals.adam.e_step,
            cvpo.config.e_step.dual_lr,
        ),
    };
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
        let fit = weighted_likelihood_loss(&weights, &(mean_fit + std_fit));
        let (kl_mean, kl_std) = decoupled_gaussian_kl(&old, &new);
        let (alpha_mean, alpha_std) = step_kl_duals(
            &mut cvpo.duals,
            step,
            kl_mean.double_value(&[]),
            kl_std.double_value(&[]),
        );
        let loss = fit + kl_mean * alpha_mean + kl_std * alpha_std;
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
    let max = cvpo.config.m_step.max_dual;
    metrics.push(m::ALPHA_MEAN, cvpo.duals.alpha_mean.clamp(0.0, max));
    metrics.push(m::ALPHA_STD, cvpo.duals.alpha_std.clamp(0.0, max));
    cvpo.core.reward.metrics(metrics);
    Ok(())
}

/// The M-step's weighted likelihood loss `−mean_{k,s} q_k(s) ℓ_k(s)` of
/// `weights: [K, B]` (each column sums to 1) and log-likelihoods
/// `log_likelihood: [K, B]`: the mean over the K samples and the B states,
/// as FSRL's `-mean(q * loglik)`. Per state it is `1/K` of the weighted sum
/// `Σ_k q_k ℓ_k`, so the KL terms' multipliers (at most `max_dual`) weigh
/// against a fit of that scale.
pub fn weighted_likelihood_loss(weights: &Tensor, log_likelihood: &Tensor) -> Tensor {
    -(weights * log_likelihood).mean(Kind::Float)
}

/// Steps the M-step's KL multipliers at the iterate's KLs and returns the
/// values the loss uses, clipped to [0, `max_dual`].
fn step_kl_duals(
    duals: &mut super::Duals,
    step: &super::MStepConfig,
    kl_mean: f64,
    kl_std: f64,
) -> (f64, f64) {
    let max = step.max_dual;
    match step.dual_optimizer {
        KlDualOptimizer::Adam => {
            // The loss α (ε − KL): its gradient in α is ε − KL.
            let [mean_adam, std_adam] = &mut duals.adam.m_step;
            duals.alpha_mean += mean_adam.step(step.kl_mean - kl_mean, step.dual_lr);
            duals.alpha_std += std_adam.step(step.kl_std - kl_std, step.dual_lr);
        }
        KlDualOptimizer::Sgd => {
            duals.alpha_mean =
                (duals.alpha_mean + step.dual_lr * (kl_mean - step.kl_mean)).clamp(0.0, max);
            duals.alpha_std =
                (duals.alpha_std + step.dual_lr * (kl_std - step.kl_std)).clamp(0.0, max);
        }
    }
    (
        duals.alpha_mean.clamp(0.0, max),
        duals.alpha_std.clamp(0.0, max),
    )
}

#[cfg(test)]
mod tests {
    use super::weighted_likelihood_loss;
    use tch::Tensor;

    /// K = 2 samples, B = 2 states, by hand: the weighted sums per state
    /// are 0.25·(−1) + 0.75·(−3) = −2.5 and 0.5·(−2) + 0.5·(−4) = −3, so
    /// the mean over both axes is −(−2.5 − 3)/4 = 1.375, half (1/K) of
    /// the mean over states of the weighted sums, 2.75.
    #[test]
    fn the_likelihood_is_averaged_over_the_samples_and_the_states() {
        let weights = Tensor::from_slice(&[0.25f32, 0.5, 0.75, 0.5]).view([2, 2]);
        let log_likelihood = Tensor::from_slice(&[-1.0f32, -2.0, -3.0, -4.0]).view([2, 2]);
        let loss = weighted_likelihood_loss(&weights, &log_likelihood).double_value(&[]);
        assert!((loss - 1.375).abs() < 1e-6, "{loss}");
    }
}
