//! The quantile Huber loss of distributional critics (Dabney et al. 2018,
//! QR-DQN; used by TQC, Kuznetsov et al. 2020).

use tch::{Kind, Tensor};

/// The Huber threshold κ.
pub const HUBER_KAPPA: f64 = 1.0;

/// The quantile midpoints `τ_i = (i + 0.5) / atoms`, `[atoms]`, in the kind
/// of the values they weight.
pub fn quantile_midpoints(atoms: usize, kind: Kind) -> Tensor {
    (Tensor::arange(atoms as i64, (kind, tch::Device::Cpu)) + 0.5) / atoms as f64
}

/// The quantile Huber loss of `current` atoms against `target` atoms.
///
/// - `current`: `[N, B, Q]`, member n's Q quantile estimates at τ_i;
/// - `target`: `[B, M]`, the target distribution's M atoms (not
///   differentiated).
///
/// With `δ_nbij = target_bj − current_nbi`, the pairwise loss is
/// `|τ_i − 1{δ < 0}| · huber(δ)`, `huber(δ) = δ²/2` for `|δ| ≤ κ` and
/// `|δ| − κ/2` beyond, κ = 1.
///
/// Reduction: the mean over all N·B·Q·M pairs, as in TQC's reference code
/// and sb3-contrib (`sum_over_quantiles=False`). Summing over i instead
/// would scale the loss by Q; Adam's step is almost invariant to that scale,
/// so the choice matters only for the logged value.
///
/// # Computation
/// The pairwise form costs N·B·Q·M elements per pass, and autograd keeps
/// several of them. This sorts each sample's target atoms once and, for
/// every current atom θ, finds by binary search the four ranges
/// `t < θ − κ`, `θ − κ ≤ t < θ`, `θ ≤ t ≤ θ + κ` and `t > θ + κ`. On each
/// range the summed loss is a polynomial in θ whose coefficients are the
/// count, Σt and Σt² of the range, read from prefix sums. The cost falls to
/// O(N·B·Q·log M) and autograd differentiates the polynomials exactly. The
/// prefix sums are in f64, so the differences of large sums lose nothing.
pub fn quantile_huber_loss(current: &Tensor, target: &Tensor) -> Tensor {
    let size = current.size();
    assert_eq!(size.len(), 3, "current atoms must be [N, B, Q]");
    let (members, batch, atoms) = (size[0], size[1], size[2]);
    let pairs_per_sample = target.size()[1];
    let kind = current.kind();
    let (sorted, _) = target.detach().to_kind(Kind::Double).sort(1, false); // [B, M]
    let prefix = |x: &Tensor| {
        let zero = Tensor::zeros([batch, 1], (Kind::Double, x.device()));
        Tensor::cat(&[zero, x.cumsum(1, Kind::Double)], 1) // [B, M + 1]
    };
    let (sum_t, sum_t2) = (prefix(&sorted), prefix(&sorted.square()));
    // Every current atom of sample b in one row: [B, N·Q], column n·Q + i.
    let theta = current
        .permute([1, 0, 2])
        .reshape([batch, members * atoms])
        .to_kind(Kind::Double);
    let (below_kappa, below, above_kappa) = tch::no_grad(|| {
        let search = |values: &Tensor, side: &str| {
            values.searchsorted(&sorted, false, side == "right", side, None::<Tensor>)
        };
        (
            search(&(&theta - HUBER_KAPPA), "left"),  // #{t < θ − κ}
            search(&theta, "left"),                   // #{t < θ}
            search(&(&theta + HUBER_KAPPA), "right"), // #{t ≤ θ + κ}
        )
    });
    let at = |sums: &Tensor, index: &Tensor| sums.gather(1, index, false);
    let count = |index: &Tensor| index.to_kind(Kind::Double);
    let all = Tensor::full_like(&below, pairs_per_sample);
    // Σ over t in [lo, hi) of (t − θ)²/2 = (Σt² − 2θ Σt + θ² n)/2.
    let quadratic = |lo: &Tensor, hi: &Tensor| {
        let n = count(hi) - count(lo);
        let s1 = at(&sum_t, hi) - at(&sum_t, lo);
        let s2 = at(&sum_t2, hi) - at(&sum_t2, lo);
        (s2 - &theta * s1 * 2.0 + theta.square() * n) * 0.5
    };
    // t < θ − κ: huber = θ − t − κ/2.
    let far_below = count(&below_kappa) * (&theta - 0.5 * HUBER_KAPPA) - at(&sum_t, &below_kappa);
    // t > θ + κ: huber = t − θ − κ/2.
    let far_above = (at(&sum_t, &all) - at(&sum_t, &above_kappa))
        - (count(&all) - count(&above_kappa)) * (&theta + 0.5 * HUBER_KAPPA);
    let negative: Tensor = far_below + quadratic(&below_kappa, &below); // δ < 0: weight 1 − τ
    let positive: Tensor = quadratic(&below, &above_kappa) + far_above; // δ ≥ 0: weight τ
    let tau = quantile_midpoints(atoms as usize, Kind::Double).repeat([members]); // [N·Q]
    let one_minus_tau: Tensor = 1.0 - &tau;
    let total: Tensor = negative * one_minus_tau + positive * &tau; // [B, N·Q]
    (total.sum(Kind::Double) / (members * batch * atoms * pairs_per_sample) as f64).to_kind(kind)
}

/// The same loss in its pairwise form, every `[N, B, Q, M]` element at once,
/// as the reference implementations compute it. It serves to measure what
/// [`quantile_huber_loss`] saves (`aec bench`) and as a second check of it.
pub fn quantile_huber_loss_pairwise(current: &Tensor, target: &Tensor) -> Tensor {
    let atoms = current.size()[2] as usize;
    let delta = target.detach().unsqueeze(0).unsqueeze(2) - current.unsqueeze(-1); // [N, B, Q, M]
    let abs = delta.abs();
    let huber =
        (delta.square() * 0.5).where_self(&abs.le(HUBER_KAPPA), &(&abs - 0.5 * HUBER_KAPPA));
    let tau = quantile_midpoints(atoms, current.kind()).view([1, 1, -1, 1]);
    let below: Tensor = delta.lt(0.0).to_kind(current.kind());
    ((tau - below).abs() * huber).mean(Kind::Float)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};
    use tch::Device;

    /// The loss as four nested loops over plain numbers.
    fn brute_force(current: &[f64], target: &[f64], n: usize, b: usize, q: usize) -> f64 {
        let m = target.len() / b;
        let mut total = 0.0;
        for member in 0..n {
            for j in 0..b {
                for i in 0..q {
                    let tau = (i as f64 + 0.5) / q as f64;
                    let theta = current[(member * b + j) * q + i];
                    for k in 0..m {
                        let delta = target[j * m + k] - theta;
                        let huber = if delta.abs() <= 1.0 {
                            0.5 * delta * delta
                        } else {
                            delta.abs() - 0.5
                        };
                        let indicator = if delta < 0.0 { 1.0 } else { 0.0 };
                        total += (tau - indicator).abs() * huber;
                    }
                }
            }
        }
        total / (n * b * q * m) as f64
    }

    fn random(rng: &mut rand_chacha::ChaCha8Rng, len: usize, scale: f64) -> Vec<f64> {
        (0..len).map(|_| rng.random_range(-scale..scale)).collect()
    }

    #[test]
    fn loss_equals_a_brute_force_loop_on_random_data() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        // The last case has returns' magnitudes, where sums of squares
        // in the prefix-sum form are large.
        for (n, b, q, m, scale) in [
            (1, 1, 1, 1, 3.0),
            (2, 3, 5, 7, 3.0),
            (5, 4, 25, 115, 3.0),
            (3, 8, 25, 60, 300.0),
        ] {
            let current = random(&mut rng, n * b * q, scale);
            let target = random(&mut rng, b * m, scale);
            let want = brute_force(&current, &target, n, b, q);
            let as_f32 = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<f32>>();
            let got = quantile_huber_loss(
                &Tensor::from_slice(&as_f32(&current)).view([n as i64, b as i64, q as i64]),
                &Tensor::from_slice(&as_f32(&target)).view([b as i64, m as i64]),
            )
            .double_value(&[]);
            assert!(
                (got - want).abs() < 1e-5 * want.abs().max(1.0),
                "({n},{b},{q},{m}): {got} vs {want}"
            );
        }
    }

    #[test]
    fn the_prefix_sum_form_equals_the_pairwise_form_in_value_and_gradient() {
        tch::manual_seed(7);
        let current =
            (Tensor::randn([5, 16, 25], (Kind::Float, Device::Cpu)) * 4.0).set_requires_grad(true);
        let target = Tensor::randn([16, 115], (Kind::Float, Device::Cpu)) * 4.0;
        let fast = quantile_huber_loss(&current, &target);
        fast.backward();
        let fast_grad = current.grad().copy();
        let _ = current.grad().zero_();
        let pairwise = quantile_huber_loss_pairwise(&current, &target);
        pairwise.backward();
        let gap = (fast - pairwise).abs().double_value(&[]);
        assert!(gap < 1e-5, "values differ by {gap}");
        let gap = (fast_grad - current.grad()).abs().max().double_value(&[]);
        assert!(gap < 1e-7, "gradients differ by {gap}");
    }

    #[test]
    fn gradient_matches_central_finite_differences() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(4);
        let (n, b, q, m) = (2, 3, 4, 6);
        // Spread values so that no pair sits within ε of a kink (δ = 0, |δ| = 1).
        let current = random(&mut rng, n * b * q, 2.5);
        let target = random(&mut rng, b * m, 2.5);
        let x = Tensor::from_slice(&current)
            .view([n as i64, b as i64, q as i64])
            .set_requires_grad(true);
        let t = Tensor::from_slice(&target).view([b as i64, m as i64]);
        quantile_huber_loss(&x, &t).backward();
        let grad = Vec::<f64>::try_from(x.grad().view([-1])).unwrap();
        let eps = 1e-6;
        for (index, analytic) in grad.iter().enumerate() {
            let mut plus = current.clone();
            let mut minus = current.clone();
            plus[index] += eps;
            minus[index] -= eps;
            let numeric = (brute_force(&plus, &target, n, b, q)
                - brute_force(&minus, &target, n, b, q))
                / (2.0 * eps);
            assert!(
                (analytic - numeric).abs() < 1e-6,
                "d/dθ[{index}]: autograd {analytic} vs finite difference {numeric}"
            );
        }
    }

    #[test]
    fn the_loss_is_minimised_by_the_target_quantiles() {
        // One member, Q = 4 quantiles of 1000 sorted target atoms spaced
        // uniformly on [0, 100): the minimiser of the quantile loss (κ ≪ the
        // spacing of the quantiles) is near the τ_i-quantiles 12.5, 37.5, ….
        tch::manual_seed(0);
        let target = Tensor::arange(1000, (Kind::Float, Device::Cpu)).view([1, 1000]) / 10.0;
        let theta = Tensor::zeros([1, 1, 4], (Kind::Float, Device::Cpu)).set_requires_grad(true);
        let mut opt =
            crate::Adam::new(vec![theta.shallow_clone()], crate::AdamConfig::with_lr(0.5));
        for _ in 0..2000 {
            opt.backward_step(&quantile_huber_loss(&theta, &target));
        }
        let got = Vec::<f32>::try_from(theta.view([-1])).unwrap();
        for (i, g) in got.iter().enumerate() {
            let want = 100.0 * (i as f32 + 0.5) / 4.0;
            assert!((g - want).abs() < 1.0, "quantile {i}: {g} vs {want}");
        }
    }
}
