//! AEC's K controller: a PID on the probe's bias δ with its sign corrected
//! (eq. 8), its units and its anti-windup. The `aec` reducer ([`crate::reducer`])
//! feeds it the scaled error and keeps the pooled values it selects.

use serde::{Deserialize, Serialize};

/// Gains of the PID controller on the (scaled) bias δ, in the controller's
/// [`ControlUnits`]: by default a fraction of K's range per unit of bias.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct KGains {
    /// Proportional gain.
    pub kp: f64,
    /// Integral gain.
    pub ki: f64,
    /// Derivative gain.
    pub kd: f64,
}

impl Default for KGains {
    fn default() -> Self {
        KGains {
            kp: 0.5,
            ki: 0.2,
            kd: 0.0,
        }
    }
}

/// What one unit of the controller's output moves K by.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ControlUnits {
    /// The whole range: an output of 1 is K = pooled − 1. The same gains
    /// then take a scalar ensemble of 10 (K ∈ ±9) and a quantile one of
    /// 5 × 25 (K ∈ ±124) across their ranges in the same number of probes.
    Fraction,
    /// One member: an output of 1 moves K by `atoms` pooled values, so K ∈
    /// ±9 is nine units for 10 scalar critics and five for 5 × 25 atoms
    /// (the scheme before `fraction`).
    Members,
}

/// How the controller keeps its integral from winding up while K sits at
/// ±K_max.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AntiWindup {
    /// Back-calculation: when the output passes the rail, the integral is
    /// set to the value that puts it exactly on the rail, so K leaves the
    /// rail as soon as the bias changes sign.
    BackCalculation,
    /// Conditional integration: while K is on a rail, errors that push it
    /// further are not integrated.
    Conditional,
    /// The first round's scheme, kept for comparison: the integral is only
    /// clamped so that `Ki Σδ` stays within ±2 K_max, which takes tens of
    /// probes to unwind.
    IntegralClamp,
}

/// The PID controller that sets K from the bias δ.
///
/// Eq. 8 as printed, `K ← int(Kp δ + Ki Σδ + Kd Δδ)`, raises K when the
/// critics over-estimate (δ > 0), and a larger K over-estimates more
/// (Theorem 1): positive feedback. This controller subtracts instead:
///
/// `u = K_init − (Kp δ + Ki I + Kd (δ − δ_prev))`, `K = clamp(round(u), −K_max, K_max)`
///
/// with `K_max = pooled − 1`, `I` the integral of δ kept from winding up by
/// [`AntiWindup`], and `round` rounding halves away from zero. The output
/// counts pooled values: the `aec` reducer multiplies the error it feeds by
/// `K_max` ([`ControlUnits::Fraction`]) or by the atoms per member
/// ([`ControlUnits::Members`]), so that the gains count fractions of the
/// range or members. The gains and K_init come from the config; only `I`,
/// `δ_prev` and K are state.
#[derive(Clone, Debug, PartialEq)]
pub struct KController {
    gains: KGains,
    anti_windup: AntiWindup,
    k_init: i64,
    k_max: i64,
    state: KState,
}

/// What [`KController`] saves: its dynamic state only, so that a resumed
/// run takes its gains from the config.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct KState {
    /// The integral term's sum.
    pub integral: f64,
    /// The previous error, for the derivative.
    pub previous: Option<f64>,
    /// The current K.
    pub k: i64,
}

impl KController {
    /// A controller starting at `k_init` (clamped) with |K| ≤ `k_max`.
    pub fn new(gains: KGains, anti_windup: AntiWindup, k_init: i64, k_max: i64) -> Self {
        let k = k_init.clamp(-k_max, k_max);
        KController {
            gains,
            anti_windup,
            k_init: k,
            k_max,
            state: KState {
                integral: 0.0,
                previous: None,
                k,
            },
        }
    }

    /// The current K.
    pub fn k(&self) -> i64 {
        self.state.k
    }

    /// The rail: |K| ≤ K_max.
    pub fn k_max(&self) -> i64 {
        self.k_max
    }

    /// The integral of the bias.
    pub fn integral(&self) -> f64 {
        self.state.integral
    }

    /// Feeds one bias measurement and returns the new K.
    pub fn observe(&mut self, bias: f64) -> i64 {
        let g = self.gains;
        let k_max = self.k_max as f64;
        let derivative = self.state.previous.map_or(0.0, |p| bias - p);
        self.state.previous = Some(bias);
        let k_init = self.k_init as f64;
        let without_integral = k_init - (g.kp * bias + g.kd * derivative);
        let output = |integral: f64| without_integral - g.ki * integral;
        let mut integral = self.state.integral;
        match self.anti_windup {
            AntiWindup::IntegralClamp => {
                integral += bias;
                if g.ki > 0.0 {
                    let bound = 2.0 * k_max / g.ki;
                    integral = integral.clamp(-bound, bound);
                }
            }
            AntiWindup::Conditional => {
                // A positive bias lowers u: at the lower rail it would push
                // further, and so would a negative bias at the upper rail.
                let k = self.state.k;
                let deeper = (k <= -self.k_max && bias > 0.0) || (k >= self.k_max && bias < 0.0);
                if !deeper {
                    integral += bias;
                }
            }
            AntiWindup::BackCalculation => {
                integral += bias;
                if g.ki > 0.0 {
                    let u = output(integral);
                    if u > k_max {
                        integral = (without_integral - k_max) / g.ki;
                    } else if u < -k_max {
                        integral = (without_integral + k_max) / g.ki;
                    }
                }
            }
        }
        self.state.integral = integral;
        self.state.k = (output(integral).round() as i64).clamp(-self.k_max, self.k_max);
        self.state.k
    }

    /// The dynamic state, for checkpoints.
    pub fn state(&self) -> KState {
        self.state
    }

    /// Restores [`KController::state`]; K is clamped to this controller's range.
    pub fn restore(&mut self, state: KState) {
        self.state = KState {
            k: state.k.clamp(-self.k_max, self.k_max),
            ..state
        };
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// The gains of the `members` scheme (kp 2, ki 0.5, kd 0), which the
    /// controller's own tests compute by hand.
    pub(crate) const MEMBER_GAINS: KGains = KGains {
        kp: 2.0,
        ki: 0.5,
        kd: 0.0,
    };

    #[test]
    fn k_falls_under_positive_bias_and_rises_under_negative_bias() {
        let mut c = KController::new(MEMBER_GAINS, AntiWindup::BackCalculation, 0, 9);
        let mut previous = c.k();
        for _ in 0..10 {
            let k = c.observe(0.4);
            assert!(k <= previous);
            previous = k;
        }
        assert!(c.k() < 0, "K = {}", c.k());
        assert!(c.k() >= -9);
        let mut c = KController::new(MEMBER_GAINS, AntiWindup::BackCalculation, 0, 9);
        for _ in 0..10 {
            c.observe(-0.4);
        }
        assert!(c.k() > 0);
    }

    #[test]
    fn k_settles_where_the_bias_vanishes() {
        // A stand-in for Theorem 1: the bias grows with K and is zero at K = 3.
        let bias_at = |k: i64| 0.1 * (k - 3) as f64;
        let mut c = KController::new(MEMBER_GAINS, AntiWindup::BackCalculation, 0, 9);
        let mut trace = Vec::new();
        for _ in 0..60 {
            let k = c.k();
            c.observe(bias_at(k));
            trace.push(c.k());
        }
        assert!(
            trace[48..].iter().all(|&k| k == 3),
            "K did not settle at 3: {trace:?}"
        );
    }

    /// K after each of `biases`, from K = 0 with [`MEMBER_GAINS`] and K_max = 9.
    fn k_trace(anti_windup: AntiWindup, biases: &[f64]) -> Vec<i64> {
        let mut c = KController::new(MEMBER_GAINS, anti_windup, 0, 9);
        biases.iter().map(|&b| c.observe(b)).collect()
    }

    /// 60 probes with δ = 2, which saturate K at −9, then 40 with δ = −0.5.
    fn saturating_then_reversed() -> Vec<f64> {
        let mut biases = vec![2.0; 60];
        biases.extend([-0.5; 40]);
        biases
    }

    /// Probes after the reversal until K is off the rail.
    fn probes_to_leave_the_rail(trace: &[i64]) -> usize {
        trace[60..]
            .iter()
            .position(|&k| k > -9)
            .map_or(usize::MAX, |i| i + 1)
    }

    #[test]
    fn k_leaves_the_rail_at_once_with_anti_windup_and_late_without() {
        // By hand. While δ = 2: I = 2n, u = −(2·2 + 0.5·2n) = −(4 + n), so K
        // is −5 −6 −7 −8 −9 and then the rail. From there the schemes differ.
        let rising = [-5, -6, -7, -8, -9, -9, -9, -9, -9, -9, -9, -9];
        let biases = saturating_then_reversed();

        // Back-calculation holds I where u = −9: I = (−4 + 9)/0.5 = 10.
        // After the reversal I = 10 − 0.5 m, u = −(−1 + 0.5 I):
        // −3.75 −3.5 −3.25 −3 −2.75 → K = −4 −4 −3 −3 −3.
        let back = k_trace(AntiWindup::BackCalculation, &biases);
        assert_eq!(back[..12], rising);
        assert_eq!(back[60..65], [-4, -4, -3, -3, -3]);
        assert_eq!(probes_to_leave_the_rail(&back), 1);

        // Conditional integration stops at I = 10, where K first met the
        // rail, and goes on from there as back-calculation does here.
        let conditional = k_trace(AntiWindup::Conditional, &biases);
        assert_eq!(conditional[..12], rising);
        assert_eq!(conditional[60..65], [-4, -4, -3, -3, -3]);
        assert_eq!(probes_to_leave_the_rail(&conditional), 1);

        // The first round's clamp lets I reach 2·9/0.5 = 36; then
        // u = −(−1 + 0.5 (36 − 0.5 m)) = −17 + 0.25 m, above −8.5 only from
        // m = 35 on.
        let clamped = k_trace(AntiWindup::IntegralClamp, &biases);
        assert_eq!(clamped[..12], rising);
        assert!(clamped[60..94].iter().all(|&k| k == -9));
        assert_eq!(clamped[94..97], [-8, -8, -8]);
        assert_eq!(probes_to_leave_the_rail(&clamped), 35);
    }
}
