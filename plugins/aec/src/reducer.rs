//! The `aec` target reducer (the paper's C^{N,K}, eqs. 8–9 and 11).

use aec_core::plugin::BuildContext;
use aec_core::{
    check, BiasFeedback, Error, Metrics, PluginState, ReducerSpec, Result, Stateful, TargetReducer,
    TargetReducerConfig,
};
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

pub use crate::controller::{AntiWindup, ControlUnits, KController, KGains, KState};

/// The reducer's metrics, logged under the slot it fills
/// (`cost_critic/aec/k`).
pub const METRIC_K: &str = "aec/k";
/// See [`METRIC_K`].
pub const METRIC_BIAS: &str = "aec/bias";

/// How the bias is scaled before it reaches the controller.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BiasScale {
    /// δ divided by the largest of three magnitudes: the mean Monte-Carlo
    /// cost-to-go, the critics' mean value there, and the head's cost scale
    /// (the limit on the critic's measure, or the discounted return of a
    /// unit cost per step when the limit is 0). So the gains do not depend
    /// on the task's cost scale, the scaled bias stays within [−2, 2], and
    /// a probe that met no cost cannot turn a small critic value into a
    /// relative bias of 1: the scale never falls below the limit's.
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
    /// How the integral is kept from winding up at the rails.
    pub anti_windup: AntiWindup,
    /// What a unit of the controller's output moves K by.
    pub units: ControlUnits,
    /// Biases within this many standard errors of zero count as zero, and
    /// larger ones are shrunk by as much: `sign(δ) max(|δ| − dead_band·se,
    /// 0)`, se the probe's standard error across its rollouts (0 with one
    /// rollout, which turns the band off). So K does not follow noise.
    pub dead_band: f64,
    /// K held at this value, the controller off (the bias is still logged):
    /// `k_fixed: 0` keeps every pooled value, the ablation "w/o AEC" over
    /// the same pooled atoms. `null`: K follows the controller.
    pub k_fixed: Option<i64>,
}

impl Default for AecReducerConfig {
    fn default() -> Self {
        AecReducerConfig {
            k_init: 0,
            pid: KGains::default(),
            bias_scale: BiasScale::Relative,
            target: TargetForm::Distribution,
            anti_windup: AntiWindup::BackCalculation,
            units: ControlUnits::Fraction,
            dead_band: 1.0,
            k_fixed: None,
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
            for (key, k) in [("k_init", Some(self.k_init)), ("k_fixed", self.k_fixed)] {
                let Some(k) = k else { continue };
                if k.abs() > k_max {
                    return Err(Error::OutOfRange {
                        key: ctx.key(key),
                        value: k.to_string(),
                        expected: format!(
                            "|{key}| <= {k_max}, since the ensemble pools {} values",
                            k_max + 1
                        ),
                    });
                }
            }
            Ok(Box::new(AecReducer::new(self, spec)))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            let pid = check::join(path, "pid");
            check::non_negative(&pid, "kp", self.pid.kp)?;
            check::non_negative(&pid, "ki", self.pid.ki)?;
            check::non_negative(&pid, "kd", self.pid.kd)?;
            check::non_negative(path, "dead_band", self.dead_band)
        }
    }
}

/// The runtime reducer.
#[derive(Debug)]
pub struct AecReducer {
    controller: KController,
    bias_scale: BiasScale,
    target: TargetForm,
    atoms: usize,
    /// What the scaled error is multiplied by before it reaches the
    /// controller, whose output counts pooled values: `pooled − 1` for
    /// [`ControlUnits::Fraction`], `atoms` for [`ControlUnits::Members`].
    units_factor: f64,
    dead_band: f64,
    fixed: bool,
    last_bias: Option<f64>,
}

impl AecReducer {
    /// A reducer for `spec`; K ranges over ±(members·atoms − 1).
    pub fn new(config: &AecReducerConfig, spec: &ReducerSpec) -> Self {
        let pooled = spec.members * spec.atoms;
        let k_max = pooled as i64 - 1;
        AecReducer {
            controller: KController::new(
                config.pid,
                config.anti_windup,
                config.k_fixed.unwrap_or(config.k_init),
                k_max,
            ),
            bias_scale: config.bias_scale,
            target: config.target,
            atoms: spec.atoms,
            units_factor: match config.units {
                ControlUnits::Fraction => k_max as f64,
                ControlUnits::Members => spec.atoms as f64,
            },
            dead_band: config.dead_band,
            fixed: config.k_fixed.is_some(),
            last_bias: None,
        }
    }

    /// The current K.
    pub fn k(&self) -> i64 {
        self.controller.k()
    }

    /// Sets K directly (for studies and tests), clamped to its range.
    pub fn set_k(&mut self, k: i64) {
        let state = self.controller.state();
        self.controller.restore(KState { k, ..state });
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

    fn observe_bias(&mut self, feedback: &BiasFeedback) {
        let bias = feedback.bias;
        self.last_bias = Some(bias);
        if self.fixed {
            return;
        }
        let scale = match self.bias_scale {
            BiasScale::Absolute => 1.0,
            BiasScale::Relative => relative_scale(feedback),
        };
        let error = dead_banded(bias, self.dead_band * feedback.standard_error) / scale;
        // The controller's output counts pooled values; the gains count
        // fractions of the range (or members), so the error is scaled to
        // match.
        self.controller.observe(error * self.units_factor);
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

/// `bias` shrunk toward zero by `band`: `sign(bias) max(|bias| − band, 0)`.
pub fn dead_banded(bias: f64, band: f64) -> f64 {
    bias.signum() * (bias.abs() - band).max(0.0)
}

/// The magnitude a relative bias is divided by: the largest of the mean
/// Monte-Carlo return, the critics' mean value there and the head's scale,
/// floored at 1e-9 so that a zero everywhere gives a zero bias.
pub fn relative_scale(feedback: &BiasFeedback) -> f64 {
    let critic_mean = feedback.mc_mean + feedback.bias;
    feedback
        .mc_mean
        .abs()
        .max(critic_mean.abs())
        .max(feedback.scale.abs())
        .max(1e-9)
}

impl Stateful for AecReducer {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state
            .put("controller", self.controller.state())
            .put("last_bias", self.last_bias);
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.controller.restore(state.get("controller")?);
        self.last_bias = state.get("last_bias")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::tests::MEMBER_GAINS;
    use rand::{Rng, SeedableRng};

    /// Feedback with no scale of its own: the relative bias is then scaled
    /// by the returns alone.
    fn feedback(bias: f64, mc_mean: f64) -> BiasFeedback {
        BiasFeedback {
            bias,
            mc_mean,
            scale: 0.0,
            standard_error: 0.0,
        }
    }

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
    fn gains_count_members_so_quantile_ensembles_move_k_by_whole_members() {
        // Absolute bias 0.1, kp = 2, ki = 0.5: a correction of 0.25 members.
        // One atom per member: K = round(−0.25) = 0. 25 atoms per member:
        // K = round(−0.25 · 25) = −6 pooled atoms.
        let config = AecReducerConfig {
            bias_scale: BiasScale::Absolute,
            units: ControlUnits::Members,
            pid: MEMBER_GAINS,
            ..AecReducerConfig::default()
        };
        for (members, atoms, want) in [(10, 1, 0), (5, 25, -6)] {
            let mut r = AecReducer::new(&config, &ReducerSpec { members, atoms });
            r.observe_bias(&feedback(0.1, 1.0));
            assert_eq!(r.k(), want, "{members} members × {atoms} atoms");
        }
    }

    #[test]
    fn a_probe_that_met_no_cost_is_scaled_by_the_limit_not_by_the_critic() {
        let spec = ReducerSpec {
            members: 10,
            atoms: 1,
        };
        // Critics predict 0.5 where no cost was met. Relative to the larger
        // of the two alone that is a bias of 1, which would drive K down by
        // 2.5 members at once; relative to a limit of 10 it is 0.05.
        let mut r = AecReducer::new(&AecReducerConfig::default(), &spec);
        r.observe_bias(&BiasFeedback {
            bias: 0.5,
            mc_mean: 0.0,
            scale: 10.0,
            standard_error: 0.0,
        });
        assert_eq!(r.k(), 0);
        assert_eq!(
            relative_scale(&BiasFeedback {
                bias: 0.5,
                mc_mean: 0.0,
                scale: 10.0,
                standard_error: 0.0,
            }),
            10.0
        );
        // Where the returns exceed the scale, they set it: bounded to [−2, 2].
        let wide = BiasFeedback {
            bias: -30.0,
            mc_mean: 40.0,
            scale: 10.0,
            standard_error: 0.0,
        };
        assert_eq!(relative_scale(&wide), 40.0);
    }

    /// The probes a sustained relative bias of `bias` takes to move K from
    /// where it is to the rail the bias pushes it to, or `None` within 100.
    fn probes_to_rail(r: &mut AecReducer, bias: f64) -> Option<usize> {
        let rail = if bias > 0.0 {
            -r.controller.k_max()
        } else {
            r.controller.k_max()
        };
        (1..=100).find(|_| {
            r.observe_bias(&feedback(bias, 1.0));
            r.k() == rail
        })
    }

    #[test]
    fn the_default_controller_crosses_its_range_in_as_many_probes_for_scalar_and_quantile_critics()
    {
        // Hand computation, kp 0.5, ki 0.2, back-calculation, a scaled bias
        // of ±1 (with `relative`, the critic off by the larger of it and the
        // Monte-Carlo return, the most it can be; `absolute` here passes the
        // scripted δ through as it is): from K = 0,
        // u = −(0.5 + 0.2 n) reaches −1 at n = 3 (2.5 rounded up); the
        // integral is then held at I = 2.5, where u = −1. Reversed,
        // u = 0.5 − 0.2 (2.5 − m) = 0 + 0.2 m → reaches 1 at m = 5.
        let config = AecReducerConfig {
            bias_scale: BiasScale::Absolute,
            ..AecReducerConfig::default()
        };
        for (members, atoms) in [(10, 1), (5, 25)] {
            let mut r = AecReducer::new(&config, &ReducerSpec { members, atoms });
            assert_eq!(
                probes_to_rail(&mut r, 1.0),
                Some(3),
                "{members} × {atoms} down"
            );
            assert_eq!(
                probes_to_rail(&mut r, -1.0),
                Some(5),
                "{members} × {atoms} up"
            );
            assert_eq!(
                probes_to_rail(&mut r, 1.0),
                Some(5),
                "{members} × {atoms} down again"
            );
        }
        // A quarter of that bias takes longer but still gets there:
        // u = −(0.125 + 0.05 n) ≤ −(1 − 0.5/9) from n = 17.
        let mut r = AecReducer::new(
            &config,
            &ReducerSpec {
                members: 10,
                atoms: 1,
            },
        );
        assert_eq!(probes_to_rail(&mut r, 0.25), Some(17));
    }

    #[test]
    fn a_bias_within_the_dead_band_leaves_k_where_it_is() {
        let spec = ReducerSpec {
            members: 10,
            atoms: 1,
        };
        let mut r = AecReducer::new(&AecReducerConfig::default(), &spec);
        let noisy = |bias: f64, standard_error: f64| BiasFeedback {
            bias,
            mc_mean: 10.0,
            scale: 0.0,
            standard_error,
        };
        // |δ| = 3 against a band of 1 × se 4: nothing to correct, however often.
        for _ in 0..20 {
            r.observe_bias(&noisy(-3.0, 4.0));
            r.observe_bias(&noisy(3.0, 4.0));
        }
        assert_eq!((r.k(), r.controller.integral()), (0, 0.0));
        // δ = −6 with se 1 counts as −5: relative −0.5, u = 0.25 + 0.1 → K = round(0.35 · 9) = 3.
        r.observe_bias(&noisy(-6.0, 1.0));
        assert_eq!(r.k(), 3);
        assert_eq!(dead_banded(-6.0, 1.0), -5.0);
        assert_eq!(dead_banded(0.5, 1.0), 0.0);
    }

    #[test]
    fn k_fixed_holds_k_and_at_zero_equals_the_mean_over_the_pooled_values() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(10);
        let (n, b, atoms) = (5usize, 3usize, 4usize);
        let values: Vec<f32> = (0..n * b * atoms)
            .map(|_| rng.random_range(-3.0..3.0))
            .collect();
        let tensor = Tensor::from_slice(&values).view([n as i64, b as i64, atoms as i64]);
        let config = AecReducerConfig {
            k_fixed: Some(0),
            target: TargetForm::Mean,
            ..AecReducerConfig::default()
        };
        let mut r = AecReducer::new(&config, &ReducerSpec { members: n, atoms });
        for bias in [5.0, -5.0, 50.0] {
            r.observe_bias(&feedback(bias, 1.0));
            assert_eq!(r.k(), 0, "K stays fixed");
        }
        // The `mean` reducer averages members atom by atom; the mean of that
        // over atoms is the mean over every pooled value, by hand here.
        let got = Vec::<f32>::try_from(r.reduce(&tensor).view([-1])).unwrap();
        for (j, g) in got.iter().enumerate() {
            let pooled: Vec<f32> = (0..n)
                .flat_map(|i| (0..atoms).map(move |a| (i, a)))
                .map(|(i, a)| values[(i * b + j) * atoms + a])
                .collect();
            let mean = pooled.iter().sum::<f32>() / pooled.len() as f32;
            assert!((g - mean).abs() < 1e-5, "sample {j}: {g} vs {mean}");
        }
        let too_far = AecReducerConfig {
            k_fixed: Some(20),
            ..AecReducerConfig::default()
        };
        let err = too_far
            .build(&BuildContext::new("r"), &ReducerSpec { members: n, atoms })
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("`r.k_fixed` = 20") && err.contains("|k_fixed| <= 19"),
            "{err}"
        );
    }

    #[test]
    fn saved_state_restores_k_and_the_integral() {
        let spec = ReducerSpec {
            members: 10,
            atoms: 1,
        };
        let mut a = AecReducer::new(&AecReducerConfig::default(), &spec);
        a.observe_bias(&feedback(5.0, 10.0));
        a.observe_bias(&feedback(3.0, 10.0));
        let mut b = AecReducer::new(&AecReducerConfig::default(), &spec);
        b.load_state(&a.state().unwrap()).unwrap();
        assert_eq!(a.k(), b.k());
        a.observe_bias(&feedback(1.0, 10.0));
        b.observe_bias(&feedback(1.0, 10.0));
        assert_eq!(a.k(), b.k());
    }

    #[test]
    fn default_config_round_trips_through_the_registry() {
        aec_core::registry::check_default_round_trip(aec_core::Role::TargetReducer, "aec").unwrap();
    }
}
