//! SAC's tanh-squashed Gaussian policy (Haarnoja et al. 2018, appendix C).

use tch::{nn, Kind, Tensor};

use crate::Mlp;

/// Bounds of the log standard deviation; the network's raw output is mapped
/// smoothly into them with a tanh (as CleanRL does) rather than clipped, so the
/// gradient never vanishes at the edges.
pub const LOG_STD_MIN: f64 = -5.0;
/// The largest log standard deviation.
pub const LOG_STD_MAX: f64 = 2.0;

/// A reparameterised sample and its log-probability.
#[derive(Debug)]
pub struct ActorSample {
    /// `[batch, act_dim]`, in (−1, 1).
    pub action: Tensor,
    /// `[batch, 1]`, the log-density of `action` including the tanh correction.
    pub log_prob: Tensor,
}

/// `obs → (mean, log_std)` from an MLP, `a = tanh(mean + std · ε)`.
#[derive(Debug)]
pub struct SquashedGaussianActor {
    trunk: Mlp,
    act_dim: i64,
}

impl SquashedGaussianActor {
    /// An actor for `obs_dim → act_dim` with the given hidden widths, under `p`.
    pub fn new(p: &nn::Path<'_>, obs_dim: usize, hidden: &[usize], act_dim: usize) -> Self {
        SquashedGaussianActor {
            trunk: Mlp::new(&(p / "trunk"), obs_dim, hidden, 2 * act_dim),
            act_dim: act_dim as i64,
        }
    }

    /// The same actor computing its hidden layers in `precision`.
    pub fn with_precision(mut self, precision: aec_core::Precision) -> Self {
        self.trunk = self.trunk.with_precision(precision);
        self
    }

    /// The trunk's layers as plain numbers, and the head: the mean is
    /// `out[:, :A]`, a sample is `tanh(mean + std ε)`.
    pub fn policy_parts(&self) -> (Vec<aec_core::DenseLayer>, aec_core::GaussianHead) {
        (
            self.trunk.dense_layers(),
            aec_core::GaussianHead {
                log_std_min: LOG_STD_MIN,
                log_std_max: LOG_STD_MAX,
                squashed_sample: true,
            },
        )
    }

    /// `obs: [batch, obs_dim]` → `(mean, log_std)`, each `[batch, act_dim]`.
    pub fn distribution(&self, obs: &Tensor) -> (Tensor, Tensor) {
        let out = self.trunk.forward(obs);
        let mean = out.narrow(1, 0, self.act_dim);
        let raw = out.narrow(1, self.act_dim, self.act_dim).tanh();
        let log_std = LOG_STD_MIN + 0.5 * (LOG_STD_MAX - LOG_STD_MIN) * (raw + 1.0);
        (mean, log_std)
    }

    /// A reparameterised sample with standard-normal `noise: [batch, act_dim]`.
    pub fn sample(&self, obs: &Tensor, noise: &Tensor) -> ActorSample {
        let (mean, log_std) = self.distribution(obs);
        let pre_tanh = &mean + log_std.exp() * noise;
        let log_prob = squashed_log_prob(&mean, &log_std, &pre_tanh);
        ActorSample {
            action: pre_tanh.tanh(),
            log_prob,
        }
    }

    /// The deterministic action `tanh(mean)`: `[batch, act_dim]`.
    pub fn mode(&self, obs: &Tensor) -> Tensor {
        self.distribution(obs).0.tanh()
    }
}

/// log π(tanh(u)) for `u ~ N(mean, exp(log_std)²)`, summed over action
/// dimensions: `[batch, act_dim]` inputs → `[batch, 1]`.
///
/// The change of variables `a = tanh(u)` subtracts `log(1 − tanh(u)²)`, written
/// as `2 (log 2 − u − softplus(−2u))`, which stays finite where tanh saturates.
pub fn squashed_log_prob(mean: &Tensor, log_std: &Tensor, pre_tanh: &Tensor) -> Tensor {
    let half_log_two_pi = 0.5 * (2.0 * std::f64::consts::PI).ln();
    let z: Tensor = (pre_tanh - mean) / log_std.exp();
    let gaussian: Tensor = z.square() * (-0.5) - log_std - half_log_two_pi;
    let softplus: Tensor = (pre_tanh * (-2.0)).softplus();
    let log_det: Tensor = (-(pre_tanh + softplus) + std::f64::consts::LN_2) * 2.0;
    (gaussian - log_det).sum_dim_intlist([-1i64].as_slice(), true, Kind::Float)
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::Device;

    /// Standard normal CDF through erf, in f64.
    fn normal_cdf(x: f64) -> f64 {
        let t = Tensor::from_slice(&[x / std::f64::consts::SQRT_2]);
        0.5 * (1.0 + t.erf().double_value(&[0]))
    }

    #[test]
    fn log_prob_equals_the_numerical_derivative_of_the_squashed_cdf() {
        // P(tanh(u) <= a) = Φ((atanh(a) − μ)/σ); its derivative in a is the density.
        let (mu, log_sigma) = (0.3f64, -0.4f64);
        let sigma = log_sigma.exp();
        let cdf = |a: f64| normal_cdf((a.atanh() - mu) / sigma);
        for &u in &[-2.5f64, -1.0, -0.2, 0.0, 0.7, 1.9] {
            let a = u.tanh();
            let h = 1e-6;
            let numeric = ((cdf(a + h) - cdf(a - h)) / (2.0 * h)).ln();
            let t = |v: f64| Tensor::from_slice(&[v as f32]).view([1, 1]);
            let analytic = squashed_log_prob(&t(mu), &t(log_sigma), &t(u)).double_value(&[0, 0]);
            assert!(
                (numeric - analytic).abs() < 2e-3,
                "u = {u}: numeric {numeric}, analytic {analytic}"
            );
        }
    }

    #[test]
    fn log_prob_sums_over_action_dimensions() {
        let mean = Tensor::from_slice(&[0.1f32, -0.2]).view([1, 2]);
        let log_std = Tensor::from_slice(&[0.0f32, -1.0]).view([1, 2]);
        let u = Tensor::from_slice(&[0.5f32, 0.4]).view([1, 2]);
        let joint = squashed_log_prob(&mean, &log_std, &u).double_value(&[0, 0]);
        let separate: f64 = (0..2)
            .map(|i| {
                squashed_log_prob(
                    &mean.narrow(1, i, 1),
                    &log_std.narrow(1, i, 1),
                    &u.narrow(1, i, 1),
                )
                .double_value(&[0, 0])
            })
            .sum();
        assert!((joint - separate).abs() < 1e-5);
    }

    #[test]
    fn samples_lie_in_the_open_unit_box_and_mode_is_deterministic() {
        tch::set_num_threads(1);
        tch::manual_seed(0);
        let vs = nn::VarStore::new(Device::Cpu);
        let actor = SquashedGaussianActor::new(&vs.root(), 3, &[16], 2);
        let obs = Tensor::randn([32, 3], (Kind::Float, Device::Cpu));
        let noise = Tensor::randn([32, 2], (Kind::Float, Device::Cpu)) * 3.0;
        let s = actor.sample(&obs, &noise);
        assert_eq!(s.action.size(), vec![32, 2]);
        assert_eq!(s.log_prob.size(), vec![32, 1]);
        assert!(s.action.abs().max().double_value(&[]) <= 1.0);
        assert!(bool::try_from(s.log_prob.isfinite().all()).unwrap());
        let diff = (actor.mode(&obs) - actor.mode(&obs))
            .abs()
            .max()
            .double_value(&[]);
        assert_eq!(diff, 0.0);
    }
    #[test]
    fn the_policy_graphs_gaussian_is_the_actors_distribution() {
        tch::set_num_threads(1);
        tch::manual_seed(5);
        let vs = tch::nn::VarStore::new(tch::Device::Cpu);
        let actor = SquashedGaussianActor::new(&vs.root(), 3, &[8, 8], 2);
        let obs = Tensor::randn([6, 3], (Kind::Float, tch::Device::Cpu)) * 2.0;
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
        let (m, s) = tch::no_grad(|| actor.distribution(&obs));
        for (ours, theirs) in [(mean, m), (log_std, s)] {
            let theirs = Vec::<f32>::try_from(theirs.reshape([-1])).unwrap();
            let worst = ours
                .iter()
                .zip(&theirs)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0f32, f32::max);
            assert!(worst < 1e-5, "differs by {worst}");
        }
        let action = Vec::<f32>::try_from(tch::no_grad(|| actor.mode(&obs)).view([-1])).unwrap();
        let by_graph = graph.actions(&flat);
        let worst = action
            .iter()
            .zip(&by_graph)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0f32, f32::max);
        assert!(worst < 1e-5, "mode differs by {worst}");
    }
}
