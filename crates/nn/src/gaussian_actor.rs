//! CVPO's Gaussian policy (Liu et al. 2022, after MPO): an unsquashed
//! diagonal Gaussian whose mean is bounded by a tanh and whose standard
//! deviation depends on the state. Samples are clipped to the action box
//! when executed, so the likelihood the M-step fits is the plain Gaussian's.

use tch::{Kind, Tensor};

use crate::squashed_gaussian_actor::{LOG_STD_MAX, LOG_STD_MIN};
use crate::Mlp;

/// The variance floor of [`decoupled_gaussian_kl`], which keeps the KL
/// finite when a standard deviation collapses.
pub const KL_VARIANCE_FLOOR: f64 = 1e-6;

/// `obs → (mean, std)`: `mean = tanh(MLP(s)[:A])` in (−1, 1), `log std` the
/// other half mapped smoothly into `[LOG_STD_MIN, LOG_STD_MAX]`.
#[derive(Debug)]
pub struct GaussianActor {
    trunk: Mlp,
    act_dim: i64,
}

/// A diagonal Gaussian, `[batch, act_dim]` each.
#[derive(Debug)]
pub struct Gaussian {
    /// The mean, `[batch, act_dim]`.
    pub mean: Tensor,
    /// The standard deviation, `[batch, act_dim]`.
    pub std: Tensor,
}

impl Gaussian {
    /// The same distribution outside the autograd graph.
    pub fn detach(&self) -> Gaussian {
        Gaussian {
            mean: self.mean.detach(),
            std: self.std.detach(),
        }
    }

    /// `samples: [K, batch, act_dim]` drawn as `mean + std · noise` from
    /// standard-normal `noise` of that shape.
    pub fn sample(&self, noise: &Tensor) -> Tensor {
        self.mean.unsqueeze(0) + self.std.unsqueeze(0) * noise
    }

    /// log N(x; mean, std²) summed over action dimensions: `x: [..., batch,
    /// act_dim]` (the distribution broadcasts over leading axes) →
    /// `[..., batch]`.
    pub fn log_prob(&self, x: &Tensor) -> Tensor {
        let half_log_two_pi = 0.5 * (2.0 * std::f64::consts::PI).ln();
        let z: Tensor = (x - &self.mean) / &self.std;
        let density: Tensor = z.square() * (-0.5) - self.std.log() - half_log_two_pi;
        density.sum_dim_intlist([-1i64].as_slice(), false, Kind::Float)
    }
}

impl GaussianActor {
    /// An actor for `obs_dim → act_dim` with the given hidden widths, under `p`.
    pub fn new(p: &tch::nn::Path<'_>, obs_dim: usize, hidden: &[usize], act_dim: usize) -> Self {
        GaussianActor {
            trunk: Mlp::new(&(p / "trunk"), obs_dim, hidden, 2 * act_dim),
            act_dim: act_dim as i64,
        }
    }

    /// The same actor computing its hidden layers in `precision`.
    pub fn with_precision(mut self, precision: aec_core::Precision) -> Self {
        self.trunk = self.trunk.with_precision(precision);
        self
    }

    /// `obs: [batch, obs_dim]` → the policy at each state.
    pub fn distribution(&self, obs: &Tensor) -> Gaussian {
        let out = self.trunk.forward(obs);
        let mean = out.narrow(1, 0, self.act_dim).tanh();
        let raw = out.narrow(1, self.act_dim, self.act_dim).tanh();
        let log_std = LOG_STD_MIN + 0.5 * (LOG_STD_MAX - LOG_STD_MIN) * (raw + 1.0);
        Gaussian {
            mean,
            std: log_std.exp(),
        }
    }

    /// An action to execute: `clip(mean + std · noise, −1, 1)`, `noise:
    /// [batch, act_dim]`.
    pub fn sample_clipped(&self, obs: &Tensor, noise: &Tensor) -> Tensor {
        let policy = self.distribution(obs);
        (policy.mean + policy.std * noise).clamp(-1.0, 1.0)
    }

    /// The trunk's layers as plain numbers, and the head: the mean is
    /// `tanh(out[:, :A])`, a sample `mean + std ε` is clamped.
    pub fn policy_parts(&self) -> (Vec<aec_core::DenseLayer>, aec_core::GaussianHead) {
        (
            self.trunk.dense_layers(),
            aec_core::GaussianHead {
                log_std_min: LOG_STD_MIN,
                log_std_max: LOG_STD_MAX,
                squashed_sample: false,
            },
        )
    }

    /// The deterministic action, the mean: `[batch, act_dim]`.
    pub fn mode(&self, obs: &Tensor) -> Tensor {
        self.distribution(obs).mean
    }
}

/// MPO's decoupled KL terms (Abdolmaleki et al. 2018, §4.2.1) between the
/// old policy and a new one, each summed over action dimensions and averaged
/// over the batch:
///
/// - `kl_mean = KL(N(μ_old, σ_old) ‖ N(μ, σ_old)) = Σ_d (μ − μ_old)² / (2 σ_old²)`;
/// - `kl_std = KL(N(μ_old, σ_old) ‖ N(μ_old, σ)) = Σ_d ½ (log(σ²/σ_old²) + σ_old²/σ² − 1)`.
///
/// The mean term moves only the mean and the other only the spread, so each
/// trust region bounds one of them. Variances are floored at
/// [`KL_VARIANCE_FLOOR`]. Returns scalar tensors `(kl_mean, kl_std)`.
pub fn decoupled_gaussian_kl(old: &Gaussian, new: &Gaussian) -> (Tensor, Tensor) {
    let var_old = old.std.square().clamp_min(KL_VARIANCE_FLOOR);
    let var = new.std.square().clamp_min(KL_VARIANCE_FLOOR);
    let per_dim_mean: Tensor = (&new.mean - &old.mean).square() / (&var_old * 2.0);
    let per_dim_std: Tensor = ((&var / &var_old).log() + &var_old / &var - 1.0) * 0.5;
    let reduce = |t: Tensor| {
        t.sum_dim_intlist([-1i64].as_slice(), false, Kind::Float)
            .mean(Kind::Float)
    };
    (reduce(per_dim_mean), reduce(per_dim_std))
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::{nn, Device};

    fn row(values: &[f32]) -> Tensor {
        Tensor::from_slice(values).view([1, -1])
    }

    /// The full KL between diagonal Gaussians, in f64, written out per
    /// dimension: log(σ₂/σ₁) + (σ₁² + (μ₁ − μ₂)²)/(2σ₂²) − ½.
    fn full_kl(m1: &[f64], s1: &[f64], m2: &[f64], s2: &[f64]) -> f64 {
        (0..m1.len())
            .map(|d| {
                (s2[d] / s1[d]).ln()
                    + (s1[d].powi(2) + (m1[d] - m2[d]).powi(2)) / (2.0 * s2[d].powi(2))
                    - 0.5
            })
            .sum()
    }

    #[test]
    fn decoupled_terms_are_the_closed_form_kls_with_one_parameter_moved() {
        let (m_old, s_old) = ([0.1f64, -0.4, 0.7], [0.5f64, 0.2, 1.3]);
        let (m_new, s_new) = ([0.3f64, -0.1, 0.65], [0.6f64, 0.15, 1.0]);
        let f32s = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<_>>();
        let gauss = |m: &[f64], s: &[f64]| Gaussian {
            mean: row(&f32s(m)),
            std: row(&f32s(s)),
        };
        let (kl_mean, kl_std) =
            decoupled_gaussian_kl(&gauss(&m_old, &s_old), &gauss(&m_new, &s_new));
        let want_mean = full_kl(&m_old, &s_old, &m_new, &s_old);
        let want_std = full_kl(&m_old, &s_old, &m_old, &s_new);
        assert!((kl_mean.double_value(&[]) - want_mean).abs() < 1e-5);
        assert!((kl_std.double_value(&[]) - want_std).abs() < 1e-5);
        // Both vanish when nothing moved.
        let (zero_mean, zero_std) =
            decoupled_gaussian_kl(&gauss(&m_old, &s_old), &gauss(&m_old, &s_old));
        assert!(zero_mean.double_value(&[]).abs() < 1e-7);
        assert!(zero_std.double_value(&[]).abs() < 1e-7);
    }

    #[test]
    fn log_prob_is_the_gaussian_density_summed_over_dimensions() {
        let policy = Gaussian {
            mean: row(&[0.2, -0.5]),
            std: row(&[0.3, 1.5]),
        };
        let x = Tensor::from_slice(&[0.4f32, 0.1, -0.3, -2.0]).view([2, 1, 2]);
        let got = Vec::<f32>::try_from(policy.log_prob(&x).view([-1])).unwrap();
        let density = |x: f64, m: f64, s: f64| {
            (-(x - m).powi(2) / (2.0 * s * s)).exp() / (s * (2.0 * std::f64::consts::PI).sqrt())
        };
        for (k, pair) in [[0.4, 0.1], [-0.3, -2.0]].iter().enumerate() {
            let want = density(pair[0], 0.2, 0.3).ln() + density(pair[1], -0.5, 1.5).ln();
            assert!((got[k] as f64 - want).abs() < 1e-5, "{} vs {want}", got[k]);
        }
    }

    #[test]
    fn means_and_executed_actions_lie_in_the_unit_box() {
        tch::set_num_threads(1);
        tch::manual_seed(0);
        let vs = nn::VarStore::new(Device::Cpu);
        let actor = GaussianActor::new(&vs.root(), 3, &[16], 2);
        let obs = Tensor::randn([32, 3], (Kind::Float, Device::Cpu)) * 10.0;
        let noise = Tensor::randn([32, 2], (Kind::Float, Device::Cpu)) * 5.0;
        assert!(actor.mode(&obs).abs().max().double_value(&[]) <= 1.0);
        let action = actor.sample_clipped(&obs, &noise);
        assert_eq!(action.size(), vec![32, 2]);
        assert!(action.abs().max().double_value(&[]) <= 1.0);
        let std = actor.distribution(&obs).std;
        assert!(std.min().double_value(&[]) >= LOG_STD_MIN.exp() * 0.999);
        assert!(std.max().double_value(&[]) <= LOG_STD_MAX.exp() * 1.001);
    }

    #[test]
    fn the_policy_graphs_gaussian_is_the_actors_distribution() {
        tch::set_num_threads(1);
        tch::manual_seed(6);
        let vs = nn::VarStore::new(Device::Cpu);
        let actor = GaussianActor::new(&vs.root(), 3, &[8], 2);
        let obs = Tensor::randn([6, 3], (Kind::Float, Device::Cpu)) * 2.0;
        let (layers, head) = actor.policy_parts();
        let graph = aec_core::PolicyGraph {
            obs_dim: 3,
            act_dim: 2,
            layers,
            action_low: vec![-1.0; 2],
            action_high: vec![1.0; 2],
            gaussian: Some(head),
        };
        let flat = Vec::<f32>::try_from(obs.view([-1])).unwrap();
        let (mean, log_std) = graph.gaussian(&flat).unwrap();
        let policy = tch::no_grad(|| actor.distribution(&obs));
        for (ours, theirs) in [(mean, policy.mean), (log_std, policy.std.log())] {
            let theirs = Vec::<f32>::try_from(theirs.reshape([-1])).unwrap();
            let worst = ours
                .iter()
                .zip(&theirs)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0f32, f32::max);
            assert!(worst < 1e-5, "differs by {worst}");
        }
    }
}
