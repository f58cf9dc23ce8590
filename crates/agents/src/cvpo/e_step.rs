//! CVPO's E-step: the convex dual over the temperature η and the cost
//! multiplier λ, solved exactly, and the non-parametric policy it gives.
//!
//! For B states with K actions each, sampled from the old policy and valued
//! by the reward critic (Q) and the cost critic (Q_c), the variational
//! policy `q(a|s) ∝ π_old(a|s) exp((Q − λ Q_c)/η)` is optimal for
//!
//! ```text
//! g(η, λ) = η ε + λ q_c + η · mean_s log mean_a exp((Q(s,a) − λ Q_c(s,a)) / η)
//! ```
//!
//! minimised over η > 0, λ ≥ 0 (ε the KL bound of q against π_old, q_c the
//! bound on the expected cost). With `w = softmax_a((Q − λ Q_c)/η)` and
//! `z = (Q − λ Q_c)/η`:
//!
//! - `∂g/∂η = ε − mean_s KL(w_s ‖ uniform)`, `∂g/∂λ = q_c − mean_s E_w[Q_c]`;
//! - `∂²g/∂η² = mean_s Var_w(z)/η`, `∂²g/∂η∂λ = mean_s Cov_w(z, Q_c)/η`,
//!   `∂²g/∂λ² = mean_s Var_w(Q_c)/η`.
//!
//! So at an interior optimum the weights' KL is exactly ε and their expected
//! cost exactly q_c. FSRL takes one Adam step on (η, λ) per update
//! ([`DualProblem::adam_step`], `e_step.solver: adam`), which leaves both
//! off their targets after every change of the critics; by default
//! (`solver: exact`) the two-variable problem is solved to tolerance by nested safeguarded
//! Newton iterations (η on a log scale inside, λ outside; see
//! [`DualProblem::solve`]), warm-started at the previous update's solution
//! (see the book's CVPO chapter and this
//! file's tests). The arithmetic is f64 on the host: the problem is B·K
//! numbers, and a handful of tensor calls per iteration would cost more
//! than the arithmetic.

use aec_nn::ScalarAdam;

/// The E-step's problem: `q`, `q_cost` are `[B, K]` row-major (state-major).
#[derive(Clone, Copy, Debug)]
pub struct DualProblem<'a> {
    /// Q(s, a_k) of the sampled actions, `[B, K]`.
    pub q: &'a [f64],
    /// Q_c(s, a_k), `[B, K]`.
    pub q_cost: &'a [f64],
    /// K, the actions per state.
    pub samples: usize,
    /// ε, the bound on mean_s KL(q ‖ π_old).
    pub kl_bound: f64,
    /// q_c, the bound on mean_s E_q[Q_c].
    pub cost_bound: f64,
    /// η ∈ [`ETA_MIN`, max_dual], λ ∈ [0, max_dual].
    pub max_dual: f64,
}

/// The smallest temperature: below it the weights are one-hot in f64.
pub const ETA_MIN: f64 = 1e-6;

/// The dual's value, gradient and Hessian at one point, and the weights'
/// statistics there.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DualPoint {
    /// The temperature η.
    pub eta: f64,
    /// The cost multiplier λ.
    pub lambda: f64,
    /// The dual's value g(η, λ).
    pub value: f64,
    /// `[∂g/∂η, ∂g/∂λ]`.
    pub gradient: [f64; 2],
    /// `[[ηη, ηλ], [ηλ, λλ]]`.
    pub hessian: [[f64; 2]; 2],
    /// mean_s KL(w_s ‖ uniform): the variational policy's KL from π_old.
    pub kl: f64,
    /// mean_s E_w[Q_c].
    pub expected_cost: f64,
}

/// The solution of one E-step.
#[derive(Clone, Debug, PartialEq)]
pub struct DualSolution {
    /// The dual at the solution.
    pub point: DualPoint,
    /// Newton iterations taken.
    pub iterations: usize,
}

impl DualProblem<'_> {
    fn states(&self) -> usize {
        self.q.len() / self.samples
    }

    /// g and its derivatives at (η, λ).
    pub fn evaluate(&self, eta: f64, lambda: f64) -> DualPoint {
        let k = self.samples;
        let log_k = (k as f64).ln();
        let mut z = vec![0.0; k];
        let (mut log_mean_exp, mut kl, mut expected_cost) = (0.0, 0.0, 0.0);
        let (mut var_z, mut cov, mut var_c) = (0.0, 0.0, 0.0);
        for (q, qc) in self.q.chunks_exact(k).zip(self.q_cost.chunks_exact(k)) {
            for a in 0..k {
                z[a] = (q[a] - lambda * qc[a]) / eta;
            }
            let top = z.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let total: f64 = z.iter().map(|&v| (v - top).exp()).sum();
            let lse = top + total.ln();
            let (mut mean_z, mut mean_c, mut mean_zz, mut mean_zc, mut mean_cc) =
                (0.0, 0.0, 0.0, 0.0, 0.0);
            for a in 0..k {
                let w = (z[a] - lse).exp();
                mean_z += w * z[a];
                mean_c += w * qc[a];
                mean_zz += w * z[a] * z[a];
                mean_zc += w * z[a] * qc[a];
                mean_cc += w * qc[a] * qc[a];
            }
            log_mean_exp += lse - log_k;
            kl += mean_z - (lse - log_k);
            expected_cost += mean_c;
            var_z += (mean_zz - mean_z * mean_z).max(0.0);
            cov += mean_zc - mean_z * mean_c;
            var_c += (mean_cc - mean_c * mean_c).max(0.0);
        }
        let n = self.states() as f64;
        let (log_mean_exp, kl, expected_cost) = (log_mean_exp / n, kl / n, expected_cost / n);
        let (var_z, cov, var_c) = (var_z / n, cov / n, var_c / n);
        DualPoint {
            eta,
            lambda,
            value: eta * self.kl_bound + lambda * self.cost_bound + eta * log_mean_exp,
            gradient: [self.kl_bound - kl, self.cost_bound - expected_cost],
            hessian: [[var_z / eta, cov / eta], [cov / eta, var_c / eta]],
            kl,
            expected_cost,
        }
    }

    /// The box of `ln η`.
    fn log_eta_bounds(&self) -> (f64, f64) {
        (ETA_MIN.ln(), self.max_dual.ln())
    }

    /// The `ln η` in the box at which the weights' KL is ε for this λ,
    /// from `start`: Newton's method on the monotone KL(ln η), whose slope
    /// is −Var_w(z), bisecting where a step leaves the bracket or the slope
    /// vanishes (one-hot weights, where a temperature far too small leaves
    /// the dual flat to first order). The solve over λ calls it at every λ
    /// it tries.
    fn fit_temperature(&self, start: f64, lambda: f64) -> (f64, DualPoint) {
        let (mut low, mut high) = self.log_eta_bounds();
        let mut u = start.clamp(low, high);
        let mut point = self.evaluate(u.exp(), lambda);
        for _ in 0..100 {
            let excess = point.kl - self.kl_bound;
            // KL falls as η grows.
            if excess > 0.0 {
                low = u;
            } else {
                high = u;
            }
            let on_bound = (excess > 0.0 && u >= self.log_eta_bounds().1)
                || (excess < 0.0 && u <= self.log_eta_bounds().0);
            if excess.abs() <= 1e-9 || on_bound || high - low < 1e-12 {
                break;
            }
            let slope = -point.eta * point.hessian[0][0]; // dKL/d ln η = −Var_w(z)
            let newton = u - excess / slope;
            u = if slope < 0.0 && newton > low && newton < high {
                newton
            } else if slope < 0.0 && newton >= high && high == self.log_eta_bounds().1 {
                high
            } else {
                0.5 * (low + high)
            };
            point = self.evaluate(u.exp(), lambda);
        }
        (u, point)
    }

    /// Minimises g over the box from `start` (the previous solution).
    ///
    /// The problem is solved as two nested monotone equations. For a fixed
    /// λ, the best η makes the weights' KL equal to ε (or sits on its
    /// bound): [`DualProblem::fit_temperature`]. Then `h(λ) = min_η g(η, λ)`
    /// is convex with `h′(λ) = q_c − mean_s E_w[Q_c]` at that η (the
    /// envelope theorem) and `h″ = g_λλ − g_ηλ² / g_ηη`, so λ follows a
    /// Newton iteration on h′ = 0, bisecting where a step leaves the bracket;
    /// λ = 0 when the bound is slack there, λ = max when it cannot be met.
    /// It stops when the expected cost is within 1e-9 · (1 + |q_c|) of q_c
    /// and the KL within 1e-9 of ε, or on a bound that its derivative
    /// pushes against. Warm-started, it usually needs one or two passes.
    pub fn solve(&self, start: (f64, f64)) -> DualSolution {
        const MAX_ITERATIONS: usize = 100;
        let tolerance = 1e-9 * (1.0 + self.cost_bound.abs());
        let (mut low, mut high) = (0.0, self.max_dual);
        let mut lambda = start.1.clamp(low, high);
        let mut log_eta = start.0.max(ETA_MIN).ln();
        let mut iterations = 0;
        let point = loop {
            let point;
            (log_eta, point) = self.fit_temperature(log_eta, lambda);
            iterations += 1;
            let slope = point.gradient[1]; // h′(λ)
            let at_bound =
                (lambda <= 0.0 && slope >= 0.0) || (lambda >= self.max_dual && slope <= 0.0);
            if at_bound || slope.abs() <= tolerance || iterations >= MAX_ITERATIONS {
                break point;
            }
            // h′ rises with λ.
            if slope > 0.0 {
                high = lambda;
            } else {
                low = lambda;
            }
            if high - low < 1e-12 {
                break point;
            }
            let [[h_ee, h_el], [_, h_ll]] = point.hessian;
            let curvature = if h_ee > 0.0 {
                h_ll - h_el * h_el / h_ee
            } else {
                h_ll
            };
            let newton = lambda - slope / curvature;
            lambda = if curvature > 0.0 && newton > low && newton < high {
                newton
            } else if curvature > 0.0 && newton >= high && high == self.max_dual {
                // Past the box: try its edge, where the bound may be
                // unreachable.
                high
            } else if curvature > 0.0 && newton <= low && low == 0.0 {
                0.0
            } else {
                0.5 * (low + high)
            };
        };
        DualSolution { point, iterations }
    }

    /// FSRL's E-step: one Adam step at rate `lr` from `start` on g's
    /// gradient `[ε − KL, q_c − E_w[Q_c]]` (the analytic gradient of the
    /// loss FSRL differentiates), then η clamped to [`ETA_MIN`, max] and λ
    /// to [0, max]. `moments` are η's and λ's. FSRL clamps λ below at
    /// about 1.2e-6 rather than 0, and its weights subtract λ·Q_c twice
    /// through an in-place update of a shared tensor; here they are the
    /// softmax at the stepped duals.
    pub fn adam_step(
        &self,
        start: (f64, f64),
        moments: &mut [ScalarAdam; 2],
        lr: f64,
    ) -> DualSolution {
        let at = self.evaluate(start.0.max(ETA_MIN), start.1.max(0.0));
        let eta = (at.eta + moments[0].step(at.gradient[0], lr)).clamp(ETA_MIN, self.max_dual);
        let lambda = (at.lambda + moments[1].step(at.gradient[1], lr)).clamp(0.0, self.max_dual);
        DualSolution {
            point: self.evaluate(eta, lambda),
            iterations: 1,
        }
    }

    /// The variational policy at (η, λ): `[B, K]` row-major weights, each
    /// row a softmax over the state's K actions.
    pub fn weights(&self, eta: f64, lambda: f64) -> Vec<f32> {
        let k = self.samples;
        let mut out = Vec::with_capacity(self.q.len());
        let mut z = vec![0.0; k];
        for (q, qc) in self.q.chunks_exact(k).zip(self.q_cost.chunks_exact(k)) {
            for a in 0..k {
                z[a] = (q[a] - lambda * qc[a]) / eta;
            }
            let top = z.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let total: f64 = z.iter().map(|&v| (v - top).exp()).sum();
            out.extend(z.iter().map(|&v| ((v - top).exp() / total) as f32));
        }
        out
    }
}

/// The mean over states of the effective sample size `1 / Σ_a w²` of
/// `weights: [B, K]` row-major: K for uniform weights, 1 for one-hot.
pub fn effective_sample_size(weights: &[f32], samples: usize) -> f64 {
    let rows = weights.len() / samples;
    let total: f64 = weights
        .chunks_exact(samples)
        .map(|row| 1.0 / row.iter().map(|&w| (w as f64).powi(2)).sum::<f64>())
        .sum();
    total / rows as f64
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    struct Random {
        q: Vec<f64>,
        qc: Vec<f64>,
    }

    /// B states × K actions: rewards with a per-state offset, and costs
    /// that grow with reward, so the constraint bites: within the KL bound
    /// 0.02 the weights can move the expected cost between about 0.45 and
    /// 0.55.
    fn random(seed: u64, states: usize, samples: usize) -> Random {
        let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
        let mut q = Vec::new();
        let mut qc = Vec::new();
        for _ in 0..states {
            let offset: f64 = rng.random_range(-5.0..5.0);
            for _ in 0..samples {
                let r: f64 = rng.random_range(-1.0..1.0);
                q.push(offset + r);
                qc.push((0.5 + 0.4 * r + rng.random_range(-0.2..0.2)).max(0.0));
            }
        }
        Random { q, qc }
    }

    fn problem<'a>(data: &'a Random, cost_bound: f64) -> DualProblem<'a> {
        DualProblem {
            q: &data.q,
            q_cost: &data.qc,
            samples: 16,
            kl_bound: 0.02,
            cost_bound,
            max_dual: 20.0,
        }
    }

    /// The dual written out directly from its definition, independent of
    /// `evaluate`.
    fn dual_by_definition(p: &DualProblem<'_>, eta: f64, lambda: f64) -> f64 {
        let k = p.samples;
        let states = p.q.len() / k;
        let mut total = 0.0;
        for s in 0..states {
            // log mean exp, shifted by the state's largest exponent so that
            // neither exp overflows nor the whole sum underflows.
            let exponent = |a: usize| (p.q[s * k + a] - lambda * p.q_cost[s * k + a]) / eta;
            let shift = (0..k).map(exponent).fold(f64::NEG_INFINITY, f64::max);
            let mean: f64 = (0..k).map(|a| (exponent(a) - shift).exp()).sum::<f64>() / k as f64;
            total += shift + mean.ln();
        }
        eta * p.kl_bound + lambda * p.cost_bound + eta * total / states as f64
    }

    /// The minimum of g over a grid: η log-spaced over [0.01, 20], λ linear
    /// over [0, 20].
    fn grid_minimum(p: &DualProblem<'_>) -> (f64, f64, f64) {
        let mut best = (f64::INFINITY, 0.0, 0.0);
        for i in 0..=400 {
            let eta = 0.01 * (2000.0f64).powf(i as f64 / 400.0);
            for j in 0..=400 {
                let lambda = 20.0 * j as f64 / 400.0;
                let g = dual_by_definition(p, eta, lambda);
                if g < best.0 {
                    best = (g, eta, lambda);
                }
            }
        }
        best
    }

    #[test]
    fn the_solver_finds_the_grid_minimum_of_the_dual() {
        for (seed, cost_bound) in [(1u64, 0.5), (2, 0.52), (3, 10.0)] {
            let data = random(seed, 32, 16);
            let p = problem(&data, cost_bound);
            let solution = p.solve((1.0, 0.0));
            let (grid_value, grid_eta, grid_lambda) = grid_minimum(&p);
            let ours = dual_by_definition(&p, solution.point.eta, solution.point.lambda);
            assert!(
                (ours - solution.point.value).abs() < 1e-9,
                "evaluate agrees with the definition"
            );
            assert!(
                ours <= grid_value + 1e-9,
                "seed {seed}: solver {ours} above grid {grid_value}"
            );
            assert!(
                (solution.point.eta / grid_eta).ln().abs() < 0.05,
                "seed {seed}: η {} vs grid {grid_eta}",
                solution.point.eta
            );
            assert!(
                (solution.point.lambda - grid_lambda).abs() < 0.1,
                "seed {seed}: λ {} vs grid {grid_lambda}",
                solution.point.lambda
            );
        }
    }

    #[test]
    fn an_interior_optimum_meets_both_bounds_exactly() {
        let data = random(4, 64, 16);
        let p = problem(&data, 0.5);
        let solution = p.solve((1.0, 0.0));
        assert!(solution.point.lambda > 0.0 && solution.point.lambda < 20.0);
        assert!((solution.point.kl - 0.02).abs() < 1e-7, "{solution:?}");
        assert!(
            (solution.point.expected_cost - 0.5).abs() < 1e-7,
            "{solution:?}"
        );
        // A slack constraint leaves λ at 0.
        let slack = problem(&data, 10.0).solve((1.0, 3.0));
        assert_eq!(slack.point.lambda, 0.0);
        assert!((slack.point.kl - 0.02).abs() < 1e-7);
    }

    #[test]
    fn every_start_reaches_the_same_optimum() {
        let data = random(7, 64, 16);
        let p = problem(&data, 0.5);
        let reference = p.solve((1.0, 0.0)).point;
        for start in [
            (ETA_MIN, 0.0),
            (0.03, 0.0),
            (20.0, 20.0),
            (1e-4, 20.0),
            (5.0, 1.0),
        ] {
            let solution = p.solve(start);
            assert!(solution.iterations < 100, "{start:?}: {solution:?}");
            assert!(
                (solution.point.eta - reference.eta).abs() < 1e-6 * reference.eta
                    && (solution.point.lambda - reference.lambda).abs() < 1e-6,
                "{start:?}: {solution:?} vs {reference:?}"
            );
        }
    }

    #[test]
    fn an_unreachable_cost_bound_holds_lambda_at_its_maximum_and_eta_meets_the_kl() {
        // Every cost is above the bound: the dual falls without end in λ,
        // so the box decides λ, and η still makes the KL exactly ε.
        let mut data = random(8, 64, 16);
        // Costs a tenth as large, so that λ = 20 leaves η inside its box.
        data.qc.iter_mut().for_each(|c| *c *= 0.1);
        let p = problem(&data, -1.0);
        for start in [(1.0, 0.0), (0.03, 0.0), (ETA_MIN, 20.0)] {
            let solution = p.solve(start);
            assert_eq!(solution.point.lambda, 20.0, "{solution:?}");
            assert!(solution.point.eta > ETA_MIN && solution.point.eta < 20.0);
            assert!((solution.point.kl - 0.02).abs() < 1e-8, "{solution:?}");
        }
    }

    #[test]
    fn weights_are_the_softmax_of_the_penalised_values() {
        let data = random(5, 4, 16);
        let p = problem(&data, 0.45);
        let (eta, lambda) = (0.7, 1.3);
        let weights = p.weights(eta, lambda);
        for s in 0..4 {
            let exps: Vec<f64> = (0..16)
                .map(|a| ((data.q[s * 16 + a] - lambda * data.qc[s * 16 + a]) / eta).exp())
                .collect();
            let total: f64 = exps.iter().sum();
            for a in 0..16 {
                let want = exps[a] / total;
                assert!((weights[s * 16 + a] as f64 - want).abs() < 1e-6);
            }
        }
        let uniform = vec![1.0 / 16.0; 32];
        assert!((effective_sample_size(&uniform, 16) - 16.0).abs() < 1e-4);
        let mut one_hot = vec![0.0; 16];
        one_hot[3] = 1.0;
        assert_eq!(effective_sample_size(&one_hot, 16), 1.0);
    }

    /// FSRL's E-step: one Adam step (lr 0.02) on (η, λ) per update from
    /// (1, 0), with gradients from the dual's definition by central
    /// differences and Adam written out. `adam_step` takes the same path
    /// on the same batch, step for step. After as many steps as the exact
    /// solver takes iterations, and after 50, it is still far from the
    /// optimum.
    #[test]
    fn adam_steps_are_fsrl_s_and_leave_the_dual_far_from_its_optimum() {
        let data = random(6, 64, 16);
        let p = problem(&data, 0.5);
        let exact = p.solve((1.0, 0.0));
        let mut moments = [ScalarAdam::default(); 2];
        let mut ours = (1.0, 0.0);
        let (mut x, mut m, mut v) = ([1.0f64, 0.0], [0.0f64; 2], [0.0f64; 2]);
        let (lr, b1, b2) = (0.02, 0.9, 0.999);
        for t in 1..=50 {
            let h = 1e-6;
            let grad = [
                (dual_by_definition(&p, x[0] + h, x[1]) - dual_by_definition(&p, x[0] - h, x[1]))
                    / (2.0 * h),
                (dual_by_definition(&p, x[0], x[1] + h) - dual_by_definition(&p, x[0], x[1] - h))
                    / (2.0 * h),
            ];
            for i in 0..2 {
                m[i] = b1 * m[i] + (1.0 - b1) * grad[i];
                v[i] = b2 * v[i] + (1.0 - b2) * grad[i] * grad[i];
                let m_hat = m[i] / (1.0 - b1.powi(t));
                let v_hat = v[i] / (1.0 - b2.powi(t));
                x[i] -= lr * m_hat / (v_hat.sqrt() + 1e-8);
            }
            x = [x[0].clamp(ETA_MIN, 20.0), x[1].clamp(0.0, 20.0)];
            let point = p.adam_step(ours, &mut moments, lr).point;
            ours = (point.eta, point.lambda);
            assert!(
                (ours.0 - x[0]).abs() < 1e-6 && (ours.1 - x[1]).abs() < 1e-6,
                "step {t}: {ours:?} vs {x:?}"
            );
        }
        let adam = p.evaluate(x[0], x[1]);
        assert!(exact.iterations < 50, "{exact:?}");
        assert!(
            adam.value - exact.point.value > 1e-3,
            "{adam:?} vs {exact:?}"
        );
        assert!((adam.kl - 0.02).abs() > 1e-3 || (adam.expected_cost - 0.5).abs() > 1e-3);
    }
}
