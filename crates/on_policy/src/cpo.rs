//! CPO, Constrained Policy Optimization (Achiam et al. 2017). Around the
//! rollout's policy θ_k, with g = ∇ mean(ρ A_r), b = ∇ mean(ρ A_c), H the
//! Hessian of the mean KL (its Fisher matrix) and c = Ĵc − b_limit, CPO
//! solves the trust-region problem (their eq. 10)
//!
//! ```text
//! max_d gᵀd   s.t.   c + bᵀd ≤ 0,   ½ dᵀHd ≤ δ
//! ```
//!
//! through its dual (their eqs. 11–12, appendix 10.2): with x = H⁻¹g and
//! p = H⁻¹b by conjugate gradients on Fisher-vector products,
//! q = gᵀx, r = gᵀp, s = bᵀp, A = q − r²/s, B = 2δ − c²/s,
//!
//! | case | when | step d |
//! |---|---|---|
//! | 4 | b ≈ 0, c < 0 | the TRPO step √(2δ/q) x |
//! | 3 | c < 0, B < 0: the constraint is inactive in the trust region | √(2δ/q) x |
//! | 2, 1 | B ≥ 0 (c < 0, c ≥ 0) | (x − ν* p)/λ* |
//! | 0 | c ≥ 0, B < 0: infeasible | the recovery step −√(2δ/s) p |
//!
//! where λ* minimises the dual over its two pieces,
//! `½(A/λ + Bλ) − rc/s` where ν > 0 (λc > −r) and `½(q/λ + 2δλ)` where
//! ν = 0, each minimiser projected onto its interval, and
//! ν* = max(0, λ*c + r)/s. (Achiam et al. write g for the gradient of the
//! loss, so their r has the other sign: ν* = (λ*c − r)/s.)
//! A backtracking line search then takes the largest fraction
//! `decay^j` of d whose KL is at most δ, whose cost surrogate rises by at
//! most max(0, −c), and (cases 2 to 4) whose reward surrogate does not
//! fall. The value heads are fitted by minibatch epochs as in PPO.

use aec_core::metrics::names;
use aec_core::{check, BuildContext, Metrics, Result, Stateful};
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

use crate::config::OnPolicyConfig;
use crate::learner::{Batch, Learner};
use crate::rules::{CostEstimate, PolicyStep, UpdateRule};

/// CPO's own metrics.
pub mod metric_names {
    /// Which case of the dual the step took (0 to 4, table above).
    pub const CASE: &str = "cpo/case";
    /// The fraction of the step the line search accepted (0: none).
    pub const STEP_FRACTION: &str = "cpo/step_fraction";
    /// λ*, the dual of the trust region.
    pub const LAMBDA: &str = "cpo/lambda";
}

/// `agent.update` of `cpo`. The trust region δ is `agent.target_kl`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CpoUpdate {
    /// Conjugate-gradient iterations of each solve.
    pub cg_iterations: usize,
    /// Added to the Fisher-vector product, `(H + damping I) v`.
    pub cg_damping: f64,
    /// Fractions the line search tries.
    pub line_search_steps: usize,
    /// The factor between successive fractions.
    pub line_search_decay: f64,
}

impl Default for CpoUpdate {
    fn default() -> Self {
        CpoUpdate {
            cg_iterations: 15,
            cg_damping: 0.1,
            line_search_steps: 20,
            line_search_decay: 0.8,
        }
    }
}

impl UpdateRule for CpoUpdate {
    const TITLE: &'static str = "CPO";

    fn adjust_defaults(config: &mut OnPolicyConfig<Self>) {
        config.epochs = 10;
        config.minibatch_size = 128;
        config.target_kl = Some(0.01);
        config.critic.lr = 1e-3;
    }

    fn validate(&self, path: &str) -> Result<()> {
        check::at_least(path, "cg_iterations", self.cg_iterations, 1)?;
        check::non_negative(path, "cg_damping", self.cg_damping)?;
        check::at_least(path, "line_search_steps", self.line_search_steps, 1)?;
        check::half_open(
            path,
            "line_search_decay",
            self.line_search_decay,
            f64::MIN_POSITIVE,
            1.0,
        )
    }

    fn check_config(config: &OnPolicyConfig<Self>, path: &str) -> Result<()> {
        if config.target_kl.is_none() {
            return Err(aec_core::Error::InvalidValue {
                key: check::join(path, "target_kl"),
                message: "is null, but CPO needs it: it is the trust region δ of every step \
                          (OmniSafe's 0.01)"
                    .into(),
            });
        }
        Ok(())
    }

    fn build(&self, _ctx: &BuildContext) -> Result<Box<dyn PolicyStep>> {
        Ok(Box::new(Cpo {
            config: self.clone(),
        }))
    }
}

/// The runtime: the keys alone.
#[derive(Debug)]
pub struct Cpo {
    config: CpoUpdate,
}

/// The solution of CPO's dual: `d = x_coef · x + p_coef · p`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CpoDirection {
    /// The case (0 to 4) of the module's table.
    pub case: u8,
    /// λ*, 0 for the recovery step.
    pub lambda: f64,
    /// ν*, the cost constraint's dual.
    pub nu: f64,
    /// The coefficient of x = H⁻¹g.
    pub x_coef: f64,
    /// The coefficient of p = H⁻¹b.
    pub p_coef: f64,
}

/// CPO's dual (appendix 10.2) from the scalars `q = gᵀH⁻¹g`,
/// `r = gᵀH⁻¹b`, `s = bᵀH⁻¹b`, the violation `c`, the trust region
/// `delta` and `b_norm_sq = bᵀb`.
pub fn cpo_direction(q: f64, r: f64, s: f64, c: f64, delta: f64, b_norm_sq: f64) -> CpoDirection {
    let trpo = |case| CpoDirection {
        case,
        lambda: (q / (2.0 * delta)).sqrt(),
        nu: 0.0,
        x_coef: (2.0 * delta / q).sqrt(),
        p_coef: 0.0,
    };
    if b_norm_sq <= 1e-6 && c < 0.0 {
        return trpo(4);
    }
    let s = s.max(1e-12);
    let a = q - r * r / s;
    let b = 2.0 * delta - c * c / s;
    if c < 0.0 && b < 0.0 {
        return trpo(3);
    }
    if c >= 0.0 && b < 0.0 {
        return CpoDirection {
            case: 0,
            lambda: 0.0,
            nu: (2.0 * delta / s).sqrt(),
            x_coef: 0.0,
            p_coef: -(2.0 * delta / s).sqrt(),
        };
    }
    let case = if c < 0.0 { 2 } else { 1 };
    // Minimising the dual D(λ, ν) = (q − 2νr + ν²s)/(2λ) − νc + λδ over
    // ν ≥ 0 gives ν = max(0, (r + λc)/s). Where it is positive (λc > −r),
    // D = ½(A/λ + Bλ) − rc/s; where it is 0, D = ½(q/λ + 2δλ). Each piece's
    // minimiser is projected onto its interval of λ ≥ 0, and the smaller D
    // wins.
    let project = |x: f64, low: f64, high: f64| x.max(low).min(high);
    let lambda_a = (a.max(0.0) / b.max(1e-12)).sqrt();
    let lambda_b = (q / (2.0 * delta)).sqrt();
    let boundary = -r / if c == 0.0 { 1e-12 } else { c };
    let (lambda_a, lambda_b) = if c < 0.0 {
        (
            project(lambda_a, 0.0, boundary),
            project(lambda_b, boundary.max(0.0), f64::INFINITY),
        )
    } else {
        (
            project(lambda_a, boundary.max(0.0), f64::INFINITY),
            project(lambda_b, 0.0, boundary),
        )
    };
    let dual_a = |l: f64| 0.5 * (a / l + b * l) - r * c / s;
    let dual_b = |l: f64| 0.5 * (q / l + 2.0 * delta * l);
    let value = |f: &dyn Fn(f64) -> f64, l: f64| if l > 0.0 { f(l) } else { f64::INFINITY };
    let lambda = if value(&dual_a, lambda_a) <= value(&dual_b, lambda_b) {
        lambda_a
    } else {
        lambda_b
    };
    let lambda = lambda.max(1e-12);
    let nu = (lambda * c + r).max(0.0) / s;
    CpoDirection {
        case,
        lambda,
        nu,
        x_coef: 1.0 / lambda,
        p_coef: -nu / lambda,
    }
}

/// Solves `A x = b` by `iterations` conjugate-gradient steps, `A` given as
/// its product with a vector (`[n]` → `[n]`); stops once the squared
/// residual is below 1e-10.
pub fn conjugate_gradient(
    product: impl Fn(&Tensor) -> Tensor,
    b: &Tensor,
    iterations: usize,
) -> Tensor {
    let mut x = b.zeros_like();
    let mut r = b.copy();
    let mut p = b.copy();
    let mut rr = r.dot(&r).double_value(&[]);
    for _ in 0..iterations {
        if rr < 1e-10 {
            break;
        }
        let ap = product(&p);
        let alpha = rr / (p.dot(&ap).double_value(&[]) + 1e-12);
        x += &p * alpha;
        r -= &ap * alpha;
        let next = r.dot(&r).double_value(&[]);
        p = &r + &p * (next / rr);
        rr = next;
    }
    x
}

/// The parameters' gradients of `y` as one flat vector.
fn flat_grad(y: &Tensor, params: &[Tensor], create_graph: bool) -> Tensor {
    let grads = Tensor::run_backward(&[y], params, true, create_graph);
    Tensor::cat(
        &grads.iter().map(|g| g.reshape([-1])).collect::<Vec<_>>(),
        0,
    )
}

/// The parameters as one flat vector.
fn flat(params: &[Tensor]) -> Tensor {
    tch::no_grad(|| {
        Tensor::cat(
            &params.iter().map(|p| p.reshape([-1])).collect::<Vec<_>>(),
            0,
        )
    })
}

/// Writes the flat vector `values` into the parameters.
fn set_flat(params: &mut [Tensor], values: &Tensor) {
    tch::no_grad(|| {
        let mut at = 0;
        for p in params.iter_mut() {
            let n = p.numel() as i64;
            p.copy_(&values.narrow(0, at, n).view_as(p));
            at += n;
        }
    });
}

impl Cpo {
    /// Mean surrogates `(mean ρA_r + c_H H(π), mean ρA_c)` (the reward's
    /// with the entropy bonus, whose gradient is g) and KL(π_old ‖ π) of
    /// the current actor on the batch, outside the graph.
    fn evaluate(learner: &Learner, batch: &Batch) -> (f64, f64, f64) {
        let entropy = learner.settings.entropy_coef;
        tch::no_grad(|| {
            let policy = learner.actor.at(&batch.obs);
            let ratio = batch.ratio(&policy);
            let reward = ((&ratio * &batch.reward_advantages).mean(Kind::Float)
                + policy.entropy() * entropy)
                .double_value(&[]);
            let cost = (&ratio * &batch.cost_advantages)
                .mean(Kind::Float)
                .double_value(&[]);
            let kl = policy
                .kl_from(&batch.old)
                .mean(Kind::Float)
                .double_value(&[]);
            (reward, cost, kl)
        })
    }
}

impl PolicyStep for Cpo {
    fn update(
        &mut self,
        learner: &mut Learner,
        batch: &Batch,
        cost: &CostEstimate,
        metrics: &mut Metrics,
    ) -> Result<()> {
        let delta = learner.settings.target_kl.expect("checked at build");
        let entropy = learner.settings.entropy_coef;
        let mut params = learner.actor_store.trainable_variables();
        let policy = learner.actor.at(&batch.obs);
        let ratio = batch.ratio(&policy);
        let reward_surrogate =
            (&ratio * &batch.reward_advantages).mean(Kind::Float) + policy.entropy() * entropy;
        let cost_surrogate = (&ratio * &batch.cost_advantages).mean(Kind::Float);
        let g = flat_grad(&reward_surrogate, &params, false).detach();
        let b = flat_grad(&cost_surrogate, &params, false).detach();
        let damping = self.config.cg_damping;
        let fisher_product = |v: &Tensor| -> Tensor {
            let kl = learner
                .actor
                .at(&batch.obs)
                .kl_from(&batch.old)
                .mean(Kind::Float);
            let grad = flat_grad(&kl, &params, true);
            let hv = flat_grad(&(grad * v.detach()).sum(Kind::Float), &params, false);
            hv.detach() + v * damping
        };
        let iterations = self.config.cg_iterations;
        let x = conjugate_gradient(fisher_product, &g, iterations);
        let p = conjugate_gradient(fisher_product, &b, iterations);
        let q = x.dot(&fisher_product(&x)).double_value(&[]);
        let r = g.dot(&p).double_value(&[]);
        let s = b.dot(&p).double_value(&[]);
        let c = cost.violation();
        let direction = cpo_direction(q, r, s, c, delta, b.dot(&b).double_value(&[]));
        let step = &x * direction.x_coef + &p * direction.p_coef;

        let start = flat(&params);
        let (reward_before, cost_before, _) = Cpo::evaluate(learner, batch);
        let mut accepted = 0.0;
        let mut fraction = 1.0;
        for _ in 0..self.config.line_search_steps {
            set_flat(&mut params, &(&start + &step * fraction));
            let (reward, cost_now, kl) = Cpo::evaluate(learner, batch);
            let reward_ok = direction.case <= 1 || reward >= reward_before;
            let cost_ok = cost_now - cost_before <= (-c).max(0.0);
            if kl.is_finite() && kl <= delta && reward_ok && cost_ok {
                accepted = fraction;
                break;
            }
            fraction *= self.config.line_search_decay;
        }
        if accepted == 0.0 {
            set_flat(&mut params, &start);
        }
        let (reward_after, _, kl_after) = Cpo::evaluate(learner, batch);
        let s = learner.settings.clone();
        let (vr, vc) = learner.fit_values(batch, s.epochs);
        metrics.push(names::LOSS_ACTOR, -reward_after);
        metrics.push(names::LOSS_REWARD_CRITIC, vr);
        metrics.push(names::LOSS_COST_CRITIC, vc);
        metrics.push(crate::metric_names::KL, kl_after);
        metrics.push(crate::metric_names::EPOCHS, 1.0);
        metrics.push(names::CONSTRAINT_BETA, direction.nu);
        metrics.push(metric_names::CASE, f64::from(direction.case));
        metrics.push(metric_names::STEP_FRACTION, accepted);
        metrics.push(metric_names::LAMBDA, direction.lambda);
        Ok(())
    }

    fn metric_names(&self) -> Vec<String> {
        [
            metric_names::CASE,
            metric_names::STEP_FRACTION,
            metric_names::LAMBDA,
        ]
        .iter()
        .map(|n| n.to_string())
        .collect()
    }
}

impl Stateful for Cpo {}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 2-D problem: H SPD, and the closed form's step against the best of
    /// a fine polar grid over the trust region (or, infeasible, the point
    /// of the region with the least cost).
    struct Problem {
        h: [[f64; 2]; 2],
        g: [f64; 2],
        b: [f64; 2],
        c: f64,
        delta: f64,
    }

    impl Problem {
        fn solve(&self, v: [f64; 2]) -> [f64; 2] {
            let [[a, b], [c, d]] = self.h;
            let det = a * d - b * c;
            [(d * v[0] - b * v[1]) / det, (-c * v[0] + a * v[1]) / det]
        }

        fn closed_form(&self) -> (CpoDirection, [f64; 2]) {
            let dot = |u: [f64; 2], v: [f64; 2]| u[0] * v[0] + u[1] * v[1];
            let x = self.solve(self.g);
            let p = self.solve(self.b);
            let dir = cpo_direction(
                dot(self.g, x),
                dot(self.g, p),
                dot(self.b, p),
                self.c,
                self.delta,
                dot(self.b, self.b),
            );
            let d = [
                dir.x_coef * x[0] + dir.p_coef * p[0],
                dir.x_coef * x[1] + dir.p_coef * p[1],
            ];
            (dir, d)
        }

        /// Points d with ½ dᵀHd ≤ δ: d = √(2δ) ρ L⁻ᵀ(cos θ, sin θ), H = LLᵀ.
        fn region(&self) -> Vec<[f64; 2]> {
            let [[a, b], [_, d]] = self.h;
            let l11 = a.sqrt();
            let l21 = b / l11;
            let l22 = (d - l21 * l21).sqrt();
            let mut points = Vec::new();
            for i in 0..=400 {
                let radius = (2.0 * self.delta).sqrt() * f64::from(i) / 400.0;
                for j in 0..720 {
                    let t = f64::from(j) * std::f64::consts::PI / 360.0;
                    let (u0, u1) = (radius * t.cos(), radius * t.sin());
                    // Solve Lᵀ d = u.
                    let d1 = u1 / l22;
                    let d0 = (u0 - l21 * d1) / l11;
                    points.push([d0, d1]);
                }
            }
            points
        }
    }

    fn check(problem: &Problem, want_case: u8) {
        let (dir, d) = problem.closed_form();
        assert_eq!(dir.case, want_case, "{dir:?}");
        let dot = |u: [f64; 2], v: [f64; 2]| u[0] * v[0] + u[1] * v[1];
        let points = problem.region();
        if want_case == 0 {
            let least = points
                .iter()
                .map(|&p| dot(problem.b, p))
                .fold(f64::INFINITY, f64::min);
            assert!(
                (dot(problem.b, d) - least).abs() < 1e-3,
                "{} vs {least}",
                dot(problem.b, d)
            );
            return;
        }
        let best = points
            .iter()
            .filter(|&&p| problem.c + dot(problem.b, p) <= 0.0)
            .map(|&p| dot(problem.g, p))
            .fold(f64::NEG_INFINITY, f64::max);
        let got = dot(problem.g, d);
        // Feasible (up to the grid's resolution) and as good as the grid.
        assert!(problem.c + dot(problem.b, d) <= 1e-6, "{dir:?} {d:?}");
        let quad = 0.5
            * dot(
                d,
                [
                    problem.h[0][0] * d[0] + problem.h[0][1] * d[1],
                    problem.h[1][0] * d[0] + problem.h[1][1] * d[1],
                ],
            );
        assert!(quad <= problem.delta * (1.0 + 1e-6), "{quad}");
        assert!(
            (got - best).abs() < 2e-3 * best.abs().max(1e-3),
            "{got} vs grid {best}"
        );
    }

    const H: [[f64; 2]; 2] = [[2.0, 0.5], [0.5, 1.0]];

    #[test]
    fn every_case_of_the_dual_matches_a_brute_force_search() {
        // 4: no cost gradient, feasible.
        check(
            &Problem {
                h: H,
                g: [1.0, 0.5],
                b: [0.0, 0.0],
                c: -1.0,
                delta: 0.01,
            },
            4,
        );
        // 3: the constraint lies outside the trust region.
        check(
            &Problem {
                h: H,
                g: [1.0, 0.5],
                b: [0.3, 0.2],
                c: -1.0,
                delta: 0.01,
            },
            3,
        );
        // 2: feasible now, the constraint cuts the trust region.
        check(
            &Problem {
                h: H,
                g: [1.0, 0.5],
                b: [1.0, -0.5],
                c: -0.05,
                delta: 0.01,
            },
            2,
        );
        // 1: infeasible now, but part of the region is feasible.
        check(
            &Problem {
                h: H,
                g: [1.0, 0.5],
                b: [1.0, 0.5],
                c: 0.05,
                delta: 0.01,
            },
            1,
        );
        // 0: no point of the region is feasible: recover.
        check(
            &Problem {
                h: H,
                g: [1.0, 0.5],
                b: [0.3, 0.2],
                c: 1.0,
                delta: 0.01,
            },
            0,
        );
    }

    #[test]
    fn conjugate_gradient_matches_a_direct_solve() {
        let a = Tensor::from_slice(&[4.0f64, 1.0, 0.5, 1.0, 3.0, 0.2, 0.5, 0.2, 2.0]).view([3, 3]);
        let b = Tensor::from_slice(&[1.0f64, -2.0, 0.5]);
        let x = conjugate_gradient(|v| a.mv(v), &b, 10);
        let direct = a.inverse().mv(&b);
        let gap = (&x - &direct).abs().max().double_value(&[]);
        assert!(gap < 1e-8, "{gap}");
    }
}
