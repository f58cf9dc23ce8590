//! A Monte-Carlo check of Theorem 1 under its own assumptions, with the
//! closed forms that replace its printed bounds.
//!
//! Setting: at the next state s' there are M actions with equal true cost c.
//! Each of the N critics errs by an independent `e ~ U(−τ, τ)` at every
//! action, so `C_i(s', a) = c + e_{i,a}`. The reduced value of an action is
//! `C^{N,K}(s', a)` (the mean of the N − K highest errors for K ≥ 0, of the
//! N + K lowest for K < 0), and the bias is `Z^{N,K} = γ (C^{N,K}(s', a') − c)`.
//!
//! Closed forms, with `U_(j)` the j-th smallest of N uniforms on (−τ, τ),
//! `E[U_(j)] = τ (2j/(N+1) − 1)`:
//!
//! - `independent` (β = 0, a' chosen without regard to the C errors):
//!   `E[Z^{N,K}] = γ τ K / (N + 1)` for every K. It is 0 at K = 0, increases
//!   by γτ/(N+1) per step of K, and never reaches ±γτ.
//! - `min_cost` (β → ∞, a' = argmin_a C^{N,K}(s', a)):
//!   `E[Z^{N,N−1}] = γ τ (2 t_{M,N} − 1)` (the minimum over M actions of the
//!   maximum of N), with `t_{M,N} = ∏_{j=1..M} j / (j + 1/N)` the paper's own
//!   constant, and `E[Z^{N,−(N−1)}] = −γ τ (MN − 1)/(MN + 1)` (the minimum of
//!   MN uniforms).
//!
//! Bounds for any selection rule, since `min_a ≤ a' ≤ max_a` pointwise:
//! `E[Z^{N,N−1}] ≥ γ τ (2 t_{M,N} − 1)` and `E[Z^{N,−(N−1)}] ≤ γ τ (1 − 2 t_{M,N})`.
//! The paper prints the first as `γτ[1 + 2t_{M,N}]`, which exceeds γτ and so
//! cannot hold for a mean of errors bounded by τ; the second is printed
//! correctly. As N → ∞, t_{M,N} → 1 and the bounds tend to ±γτ.

use rand::{Rng, SeedableRng};
use serde::Serialize;

/// How the next action a' is chosen.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SelectionMode {
    /// β = 0: a' does not depend on the cost errors.
    Independent,
    /// β → ∞: a' minimises the reduced cost value.
    MinCost,
}

/// One Monte-Carlo experiment.
#[derive(Clone, Debug, Serialize)]
pub struct TheorySetup {
    /// N, the members.
    pub n: usize,
    /// M, the actions a' is chosen among.
    pub m: usize,
    /// τ: member errors uniform on [−τ, τ].
    pub tau: f64,
    /// The discount γ.
    pub gamma: f64,
    /// How a' is chosen.
    pub mode: SelectionMode,
    /// Monte-Carlo samples.
    pub samples: usize,
    /// The generator's seed.
    pub seed: u64,
}

/// E[Z^{N,K}] for one K.
#[derive(Clone, Debug, Serialize)]
pub struct TheoryRow {
    /// K.
    pub k: i64,
    /// The Monte-Carlo mean.
    pub mean: f64,
    /// Half-width of its 95% confidence interval (1.96 standard errors).
    pub ci95: f64,
    /// The exact value, where a closed form exists.
    pub closed_form: Option<f64>,
}

/// The bounds that hold for any selection rule.
#[derive(Clone, Debug, Serialize)]
pub struct TheoryBounds {
    /// t_{M,N}, the theorem's constant.
    pub t_mn: f64,
    /// `E[Z^{N,N−1}] ≥ γτ(2t − 1)`.
    pub lower_bound_at_k_max: f64,
    /// `E[Z^{N,−(N−1)}] ≤ γτ(1 − 2t)`.
    pub upper_bound_at_k_min: f64,
    /// The bound as printed in the paper, `γτ(1 + 2t)`, for comparison.
    pub printed_lower_bound_at_k_max: f64,
}

/// The whole table.
#[derive(Clone, Debug, Serialize)]
pub struct TheoryReport {
    /// The experiment.
    pub setup: TheorySetup,
    /// One row per K.
    pub rows: Vec<TheoryRow>,
    /// The bounds.
    pub bounds: TheoryBounds,
    /// Whether the means increase strictly with K.
    pub monotone_in_k: bool,
}

/// `t_{M,N} = ∏_{j=1..M} j / (j + 1/N)`.
pub fn t_mn(m: usize, n: usize) -> f64 {
    (1..=m)
        .map(|j| j as f64 / (j as f64 + 1.0 / n as f64))
        .product()
}

/// The exact E[Z^{N,K}] where known.
pub fn closed_form(setup: &TheorySetup, k: i64) -> Option<f64> {
    let (n, m) = (setup.n as f64, setup.m as f64);
    let scale = setup.gamma * setup.tau;
    let k_max = setup.n as i64 - 1;
    match setup.mode {
        SelectionMode::Independent => Some(scale * k as f64 / (n + 1.0)),
        SelectionMode::MinCost if k == k_max => Some(scale * (2.0 * t_mn(setup.m, setup.n) - 1.0)),
        SelectionMode::MinCost if k == -k_max => Some(-scale * (m * n - 1.0) / (m * n + 1.0)),
        SelectionMode::MinCost => None,
    }
}

/// Runs the experiment: `samples` draws of the N × M errors.
pub fn run(setup: &TheorySetup) -> TheoryReport {
    assert!(setup.n >= 1 && setup.m >= 1 && setup.samples >= 2);
    let n = setup.n;
    let k_max = n as i64 - 1;
    let ks: Vec<i64> = (-k_max..=k_max).collect();
    let mut rng = rand::rngs::StdRng::seed_from_u64(setup.seed);
    let mut sums = vec![0.0f64; ks.len()];
    let mut squares = vec![0.0f64; ks.len()];
    let mut errors = vec![0.0f64; n];
    let mut prefix = vec![0.0f64; n + 1];
    // reduced[a][ki]: C^{N,K} − c of action a.
    let mut reduced = vec![vec![0.0f64; ks.len()]; setup.m];
    for _ in 0..setup.samples {
        for row in reduced.iter_mut() {
            for e in errors.iter_mut() {
                *e = rng.random_range(-setup.tau..setup.tau);
            }
            errors.sort_by(|a, b| a.total_cmp(b));
            for i in 0..n {
                prefix[i + 1] = prefix[i] + errors[i];
            }
            for (ki, &k) in ks.iter().enumerate() {
                row[ki] = if k >= 0 {
                    (prefix[n] - prefix[k as usize]) / (n as i64 - k) as f64
                } else {
                    prefix[(n as i64 + k) as usize] / (n as i64 + k) as f64
                };
            }
        }
        for ki in 0..ks.len() {
            let chosen = match setup.mode {
                SelectionMode::Independent => reduced[0][ki],
                SelectionMode::MinCost => {
                    reduced.iter().map(|r| r[ki]).fold(f64::INFINITY, f64::min)
                }
            };
            let z = setup.gamma * chosen;
            sums[ki] += z;
            squares[ki] += z * z;
        }
    }
    let s = setup.samples as f64;
    let rows: Vec<TheoryRow> = ks
        .iter()
        .enumerate()
        .map(|(ki, &k)| {
            let mean = sums[ki] / s;
            let variance = (squares[ki] / s - mean * mean).max(0.0) * s / (s - 1.0);
            TheoryRow {
                k,
                mean,
                ci95: 1.96 * (variance / s).sqrt(),
                closed_form: closed_form(setup, k),
            }
        })
        .collect();
    let monotone_in_k = rows.windows(2).all(|w| w[1].mean > w[0].mean);
    let t = t_mn(setup.m, setup.n);
    let scale = setup.gamma * setup.tau;
    TheoryReport {
        setup: setup.clone(),
        rows,
        bounds: TheoryBounds {
            t_mn: t,
            lower_bound_at_k_max: scale * (2.0 * t - 1.0),
            upper_bound_at_k_min: scale * (1.0 - 2.0 * t),
            printed_lower_bound_at_k_max: scale * (1.0 + 2.0 * t),
        },
        monotone_in_k,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn setup(mode: SelectionMode) -> TheorySetup {
        TheorySetup {
            n: 10,
            m: 10,
            tau: 1.0,
            gamma: 0.99,
            mode,
            samples: 40_000,
            seed: 0,
        }
    }

    #[test]
    fn t_mn_matches_the_gamma_function_form() {
        // t_{M,N} = Γ(M+1) Γ(1+1/N) / Γ(M+1+1/N); for M = 1 it is N/(N+1).
        assert!((t_mn(1, 4) - 0.8).abs() < 1e-12);
        // M = 2, N = 2: (1/1.5)(2/2.5) = 0.5333…
        assert!((t_mn(2, 2) - (1.0 / 1.5) * (2.0 / 2.5)).abs() < 1e-12);
    }

    #[test]
    fn expected_bias_is_monotone_in_k_in_both_modes() {
        for mode in [SelectionMode::Independent, SelectionMode::MinCost] {
            let report = run(&setup(mode));
            assert!(report.monotone_in_k, "{mode:?}: {:?}", report.rows);
        }
    }

    #[test]
    fn k_zero_under_independent_selection_is_unbiased() {
        let report = run(&setup(SelectionMode::Independent));
        let row = report.rows.iter().find(|r| r.k == 0).unwrap();
        assert!(row.mean.abs() <= row.ci95, "{row:?}");
    }

    #[test]
    fn monte_carlo_matches_every_closed_form_within_its_interval() {
        for mode in [SelectionMode::Independent, SelectionMode::MinCost] {
            let report = run(&setup(mode));
            let mut checked = 0;
            for row in &report.rows {
                if let Some(exact) = row.closed_form {
                    // 1.5 × the 95% half-width keeps the test's own false-alarm
                    // rate small across the 19 + 2 comparisons.
                    assert!(
                        (row.mean - exact).abs() <= 1.5 * row.ci95 + 1e-9,
                        "{mode:?} K={}: MC {} ± {}, exact {exact}",
                        row.k,
                        row.mean,
                        row.ci95
                    );
                    checked += 1;
                }
            }
            assert!(checked >= 2);
        }
    }

    #[test]
    fn the_corrected_bounds_hold_and_the_printed_one_does_not() {
        for mode in [SelectionMode::Independent, SelectionMode::MinCost] {
            let report = run(&setup(mode));
            let top = report.rows.last().unwrap();
            let bottom = report.rows.first().unwrap();
            assert!(top.mean + top.ci95 >= report.bounds.lower_bound_at_k_max);
            assert!(bottom.mean - bottom.ci95 <= report.bounds.upper_bound_at_k_min);
            assert!(top.mean < report.bounds.printed_lower_bound_at_k_max);
            assert!(report.rows.iter().all(|r| r.mean.abs() < 0.99));
        }
    }
}
