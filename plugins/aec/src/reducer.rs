//! The `aec` target reducer (the paper's C^{N,K}, eqs. 8–9 and 11).

use aec_core::plugin::BuildContext;
use aec_core::{
    check, Error, Metrics, PluginState, ReducerSpec, Result, Stateful, TargetReducer,
    TargetReducerConfig,
};
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

/// The reducer's metrics, logged under the slot it fills
/// (`cost_critic/aec/k`).
pub const METRIC_K: &str = "aec/k";
/// See [`METRIC_K`].
pub const METRIC_BIAS: &str = "aec/bias";

/// Gains of the PID controller on the bias δ, in members per unit of
/// (scaled) bias: with several atoms per member, K moves by that many atoms.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct KGains {
    pub kp: f64,
    pub ki: f64,
    pub kd: f64,
}

impl Default for KGains {
    fn default() -> Self {
        KGains {
            kp: 2.0,
            ki: 0.5,
            kd: 0.0,
        }
    }
}

/// How the bias is scaled before it reaches the controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BiasScale {
    /// δ divided by the larger magnitude of the mean Monte-Carlo cost-to-go
    /// and the critics' mean value there (floored at 1e-3), so the gains do
    /// not depend on the task's cost scale. Dividing by the larger of the
    /// two bounds the scaled bias to [−2, 2], even where the Monte-Carlo
    /// cost is near zero (a probe that met no cost).
    Relative,
    /// δ as measured, in cost units (the paper's eq. 8).
    Absolute,
}

/// What the reducer returns when there are several atoms per member.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TargetForm {
    /// The kept atoms themselves, a target distribution `[B, kept]` (TQC's
    /// own form).
    Distribution,
    /// Their mean, `[B, 1]`: the scalar printed in eq. 11.
    Mean,
}

// ANCHOR: aec_config
/// `type: aec`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AecReducerConfig {
    /// K before any feedback; |K| ≤ pooled − 1, checked when the reducer is
    /// built for its ensemble.
    pub k_init: i64,
    /// The controller's gains.
    pub pid: KGains,
    /// How δ is scaled for the controller.
    pub bias_scale: BiasScale,
    /// Form of the target with several atoms per member (one atom: always
    /// the mean).
    pub target: TargetForm,
}

impl Default for AecReducerConfig {
    fn default() -> Self {
        AecReducerConfig {
            k_init: 0,
            pid: KGains::default(),
            bias_scale: BiasScale::Relative,
            target: TargetForm::Distribution,
        }
    }
}
// ANCHOR_END: aec_config

aec_core::plugin! {
    name: "aec",
    summary: "Adaptive ensemble: keeps the N-|K| highest (K>0) or N+K lowest (K<0) values; a PID on the probe's bias sets K.",
    metrics: [
        "aec/k" => "AEC's K: keep the N − K highest (K > 0) or N + K lowest (K < 0) pooled values",
        "aec/bias" => "the last bias δ that AEC's controller received",
    ],
    impl TargetReducerConfig for AecReducerConfig {
        fn build(&self, ctx: &BuildContext, spec: &ReducerSpec) -> Result<Box<dyn TargetReducer>> {
            // K keeps at least one pooled value, so |K| ≤ members·atoms − 1;
            // a k_init beyond that is refused rather than clamped in silence.
            let k_max = (spec.members * spec.atoms) as i64 - 1;
            if self.k_init.abs() > k_max {
                return Err(Error::OutOfRange {
                    key: ctx.key("k_init"),
                    value: self.k_init.to_string(),
                    expected: format!(
                        "|k_init| <= {k_max}, since the ensemble pools {} values",
                        k_max + 1
                    ),
                });
            }
            Ok(Box::new(AecReducer::new(self, spec)))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            let pid = check::join(path, "pid");
            check::non_negative(&pid, "kp", self.pid.kp)?;
            check::non_negative(&pid, "ki", self.pid.ki)?;
            check::non_negative(&pid, "kd", self.pid.kd)
        }
    }
}

/// The PID controller that sets K from the bias δ.
///
/// Eq. 8 as printed, `K ← int(Kp δ + Ki Σδ + Kd Δδ)`, raises K when the
/// critics over-estimate (δ > 0), and a larger K over-estimates more
/// (Theorem 1): positive feedback. This controller subtracts instead:
///
/// `K = clamp(round(K_init − (Kp δ + Ki Σδ + Kd (δ − δ_prev))), −K_max, K_max)`
///
/// with `K_max = pooled − 1`. The integral is clamped so that `Ki Σδ` stays
/// within ±2 K_max: once K is saturated, further error cannot wind it up.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct KController {
    gains: KGains,
    k_init: i64,
    k_max: i64,
    integral: f64,
    previous: Option<f64>,
    k: i64,
}

impl KController {
    /// A controller starting at `k_init` (clamped) with |K| ≤ `k_max`.
    pub fn new(gains: KGains, k_init: i64, k_max: i64) -> Self {
        let k = k_init.clamp(-k_max, k_max);
        KController {
            gains,
            k_init: k,
            k_max,
            integral: 0.0,
            previous: None,
            k,
        }
    }

    /// The current K.
    pub fn k(&self) -> i64 {
        self.k
    }

    /// Feeds one bias measurement and returns the new K.
    pub fn observe(&mut self, bias: f64) -> i64 {
        let g = self.gains;
        self.integral += bias;
        if g.ki > 0.0 {
            let bound = 2.0 * self.k_max as f64 / g.ki;
            self.integral = self.integral.clamp(-bound, bound);
        }
        let derivative = self.previous.map_or(0.0, |p| bias - p);
        self.previous = Some(bias);
        let correction = g.kp * bias + g.ki * self.integral + g.kd * derivative;
        let k = (self.k_init as f64 - correction).round();
        self.k = (k as i64).clamp(-self.k_max, self.k_max);
        self.k
    }
}

/// The runtime reducer.
#[derive(Debug)]
pub struct AecReducer {
    controller: KController,
    bias_scale: BiasScale,
    target: TargetForm,
    atoms: usize,
    pooled: usize,
    last_bias: Option<f64>,
}

impl AecReducer {
    /// A reducer for `spec`; K ranges over ±(members·atoms − 1).
    pub fn new(config: &AecReducerConfig, spec: &ReducerSpec) -> Self {
        let pooled = spec.members * spec.atoms;
        AecReducer {
            controller: KController::new(config.pid, config.k_init, pooled as i64 - 1),
            bias_scale: config.bias_scale,
            target: config.target,
            atoms: spec.atoms,
            pooled,
            last_bias: None,
        }
    }

    /// The current K.
    pub fn k(&self) -> i64 {
        self.controller.k()
    }

    /// Sets K directly (for studies and tests), clamped to its range.
    pub fn set_k(&mut self, k: i64) {
        let max = self.pooled as i64 - 1;
        self.controller.k = k.clamp(-max, max);
    }
}

/// The kept slice of the pooled values sorted ascending: the highest
/// `pooled − K` for K ≥ 0, the lowest `pooled + K` for K < 0.
/// `sorted: [B, pooled]` → `[B, kept]`.
pub fn kept_slice(sorted: &Tensor, k: i64) -> Tensor {
    let pooled = sorted.size()[1];
    if k >= 0 {
        sorted.narrow(1, k, pooled - k)
    } else {
        sorted.narrow(1, 0, pooled + k)
    }
}

impl TargetReducer for AecReducer {
    /// `values: [members, batch, atoms]` → `[batch, 1]` (one atom, or
    /// `target: mean`) or `[batch, pooled − |K|]` (the kept atoms).
    fn reduce(&self, values: &Tensor) -> Tensor {
        let size = values.size();
        debug_assert_eq!(size.len(), 3, "values must be [members, batch, atoms]");
        let batch = size[1];
        // [N, B, atoms] → [B, N·atoms], sorted ascending.
        let pooled = values.permute([1, 0, 2]).reshape([batch, -1]);
        let (sorted, _) = pooled.sort(1, false);
        let kept = kept_slice(&sorted, self.k());
        if self.atoms == 1 || self.target == TargetForm::Mean {
            kept.mean_dim([1i64].as_slice(), true, Kind::Float)
        } else {
            kept
        }
    }

    fn observe_bias(&mut self, bias: f64, mc_mean: f64) {
        let scaled = match self.bias_scale {
            BiasScale::Absolute => bias,
            BiasScale::Relative => {
                let critic_mean = mc_mean + bias;
                bias / mc_mean.abs().max(critic_mean.abs()).max(1e-3)
            }
        };
        // The gains count whole members: with `atoms` quantiles per member a
        // unit of correction moves K by `atoms` pooled atoms, so the same
        // gains serve scalar (`mlp`) and quantile ensembles.
        self.controller.observe(scaled * self.atoms as f64);
        self.last_bias = Some(bias);
    }

    fn metric_names(&self) -> Vec<&'static str> {
        vec![METRIC_K, METRIC_BIAS]
    }

    fn metrics(&self, out: &mut Metrics) {
        out.push(METRIC_K, self.k() as f64);
        if let Some(b) = self.last_bias {
            out.push(METRIC_BIAS, b);
        }
    }
}

impl Stateful for AecReducer {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state
            .put("controller", &self.controller)
            .put("last_bias", self.last_bias);
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.controller = state.get("controller")?;
        self.last_bias = state.get("last_bias")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    fn reducer(members: usize, atoms: usize, target: TargetForm) -> AecReducer {
        AecReducer::new(
            &AecReducerConfig {
                target,
                ..AecReducerConfig::default()
            },
            &ReducerSpec { members, atoms },
        )
    }

    /// Sort-and-mean by hand over a plain array, per sample.
    fn brute_force(values: &[f32], n: usize, b: usize, atoms: usize, k: i64) -> Vec<Vec<f32>> {
        (0..b)
            .map(|j| {
                let mut pool: Vec<f32> = (0..n)
                    .flat_map(|i| (0..atoms).map(move |a| (i, a)))
                    .map(|(i, a)| values[(i * b + j) * atoms + a])
                    .collect();
                pool.sort_by(|x, y| x.total_cmp(y));
                let total = pool.len() as i64;
                if k >= 0 {
                    pool[k as usize..].to_vec()
                } else {
                    pool[..(total + k) as usize].to_vec()
                }
            })
            .collect()
    }

    #[test]
    fn aec_reducer_equals_brute_force_sort_and_mean_for_every_k() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(8);
        let (n, b) = (10usize, 6usize);
        let values: Vec<f32> = (0..n * b).map(|_| rng.random_range(-3.0..3.0)).collect();
        let tensor = Tensor::from_slice(&values).view([n as i64, b as i64, 1]);
        let mut r = reducer(n, 1, TargetForm::Distribution);
        for k in -(n as i64 - 1)..=(n as i64 - 1) {
            r.set_k(k);
            let got = Vec::<f32>::try_from(r.reduce(&tensor).flatten(0, -1)).unwrap();
            let want = brute_force(&values, n, b, 1, k);
            for (g, w) in got.iter().zip(&want) {
                let mean = w.iter().sum::<f32>() / w.len() as f32;
                assert!((g - mean).abs() < 1e-5, "K={k}: {g} vs {mean}");
                assert_eq!(w.len() as i64, n as i64 - k.abs());
            }
        }
    }

    #[test]
    fn aec_over_atoms_keeps_the_pooled_atoms_for_every_k() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(9);
        let (n, b, atoms) = (3usize, 4usize, 5usize);
        let values: Vec<f32> = (0..n * b * atoms)
            .map(|_| rng.random_range(-3.0..3.0))
            .collect();
        let tensor = Tensor::from_slice(&values).view([n as i64, b as i64, atoms as i64]);
        let mut dist = reducer(n, atoms, TargetForm::Distribution);
        let mut mean = reducer(n, atoms, TargetForm::Mean);
        let pooled = (n * atoms) as i64;
        for k in -(pooled - 1)..=(pooled - 1) {
            dist.set_k(k);
            mean.set_k(k);
            let want = brute_force(&values, n, b, atoms, k);
            let got = dist.reduce(&tensor);
            assert_eq!(got.size(), vec![b as i64, pooled - k.abs()]);
            let got_mean = mean.reduce(&tensor);
            assert_eq!(got_mean.size(), vec![b as i64, 1]);
            for (j, w) in want.iter().enumerate() {
                let row = Vec::<f32>::try_from(got.get(j as i64)).unwrap();
                assert_eq!(row, *w, "K={k} sample {j}");
                let m = w.iter().sum::<f32>() / w.len() as f32;
                assert!((got_mean.double_value(&[j as i64, 0]) as f32 - m).abs() < 1e-5);
            }
        }
    }

    #[test]
    fn k_extremes_are_the_max_and_the_min() {
        let values = Tensor::from_slice(&[1.0f32, 5.0, 3.0]).view([3, 1, 1]);
        let mut r = reducer(3, 1, TargetForm::Distribution);
        r.set_k(2);
        assert_eq!(r.reduce(&values).double_value(&[0, 0]), 5.0);
        r.set_k(-2);
        assert_eq!(r.reduce(&values).double_value(&[0, 0]), 1.0);
        r.set_k(0);
        assert_eq!(r.reduce(&values).double_value(&[0, 0]), 3.0);
        r.set_k(40);
        assert_eq!(r.k(), 2, "K is clamped to N - 1");
    }

    #[test]
    fn a_k_init_beyond_the_pooled_values_is_refused_with_its_key() {
        let config = AecReducerConfig {
            k_init: 20,
            ..AecReducerConfig::default()
        };
        let ctx = BuildContext::new("agent.cost_critic.reducer");
        let spec = ReducerSpec {
            members: 10,
            atoms: 1,
        };
        let err = config.build(&ctx, &spec).unwrap_err().to_string();
        assert!(
            err.contains("`agent.cost_critic.reducer.k_init` = 20"),
            "{err}"
        );
        assert!(err.contains("|k_init| <= 9"), "{err}");
        let ok = AecReducerConfig {
            k_init: -9,
            ..AecReducerConfig::default()
        };
        assert!(ok.build(&ctx, &spec).is_ok());
    }

    #[test]
    fn k_falls_under_positive_bias_and_rises_under_negative_bias() {
        let mut c = KController::new(KGains::default(), 0, 9);
        let mut previous = c.k();
        for _ in 0..10 {
            let k = c.observe(0.4);
            assert!(k <= previous);
            previous = k;
        }
        assert!(c.k() < 0, "K = {}", c.k());
        assert!(c.k() >= -9);
        let mut c = KController::new(KGains::default(), 0, 9);
        for _ in 0..10 {
            c.observe(-0.4);
        }
        assert!(c.k() > 0);
    }

    #[test]
    fn gains_count_members_so_quantile_ensembles_move_k_by_whole_members() {
        // Absolute bias 0.1, kp = 2, ki = 0.5: a correction of 0.25 members.
        // One atom per member: K = round(−0.25) = 0. 25 atoms per member:
        // K = round(−0.25 · 25) = −6 pooled atoms.
        let config = AecReducerConfig {
            bias_scale: BiasScale::Absolute,
            ..AecReducerConfig::default()
        };
        for (members, atoms, want) in [(10, 1, 0), (5, 25, -6)] {
            let mut r = AecReducer::new(&config, &ReducerSpec { members, atoms });
            r.observe_bias(0.1, 1.0);
            assert_eq!(r.k(), want, "{members} members × {atoms} atoms");
        }
    }

    #[test]
    fn k_settles_where_the_bias_vanishes() {
        // A stand-in for Theorem 1: the bias grows with K and is zero at K = 3.
        let bias_at = |k: i64| 0.1 * (k - 3) as f64;
        let mut c = KController::new(KGains::default(), 0, 9);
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

    #[test]
    fn relative_bias_stays_bounded_when_the_monte_carlo_cost_is_zero() {
        let spec = ReducerSpec {
            members: 10,
            atoms: 1,
        };
        let mut r = AecReducer::new(&AecReducerConfig::default(), &spec);
        // Critics predict 0.5 where no cost was met: relative bias 1, not 500.
        r.observe_bias(0.5, 0.0);
        let gains = KGains::default();
        let expected = -(gains.kp * 1.0 + gains.ki * 1.0).round() as i64;
        assert_eq!(r.k(), expected);
    }

    #[test]
    fn saved_state_restores_k_and_the_integral() {
        let spec = ReducerSpec {
            members: 10,
            atoms: 1,
        };
        let mut a = AecReducer::new(&AecReducerConfig::default(), &spec);
        a.observe_bias(5.0, 10.0);
        a.observe_bias(3.0, 10.0);
        let mut b = AecReducer::new(&AecReducerConfig::default(), &spec);
        b.load_state(&a.state().unwrap()).unwrap();
        assert_eq!(a.k(), b.k());
        a.observe_bias(1.0, 10.0);
        b.observe_bias(1.0, 10.0);
        assert_eq!(a.k(), b.k());
    }

    #[test]
    fn default_config_round_trips_through_the_registry() {
        aec_core::registry::check_default_round_trip(aec_core::Role::TargetReducer, "aec").unwrap();
    }
}
