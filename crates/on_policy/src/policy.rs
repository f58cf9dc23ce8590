//! The on-policy networks: a Gaussian actor with a state-independent log
//! standard deviation, and the value heads V_r(s), V_c(s).

use aec_nn::{Activation, Mlp};
use tch::{nn, Kind, Tensor};

/// A diagonal Gaussian policy at a batch of states.
///
/// # Shapes
/// `mean`: `[B, A]`; `log_std`: `[A]` (the same at every state).
#[derive(Debug)]
pub struct Policy {
    /// μ(s), `[B, A]`.
    pub mean: Tensor,
    /// log σ, `[A]`.
    pub log_std: Tensor,
}

impl Policy {
    /// log π(a|s) summed over action dimensions: `action: [B, A]` → `[B]`.
    pub fn log_prob(&self, action: &Tensor) -> Tensor {
        let half_log_two_pi = 0.5 * (2.0 * std::f64::consts::PI).ln();
        let z = (action - &self.mean) * (-&self.log_std).exp();
        let density = z.square() * (-0.5) - &self.log_std - half_log_two_pi;
        density.sum_dim_intlist([-1i64].as_slice(), false, Kind::Float)
    }

    /// The entropy summed over action dimensions, one number (σ does not
    /// depend on the state): `Σ_d (½ log(2πe) + log σ_d)`.
    pub fn entropy(&self) -> Tensor {
        let half_log_two_pi_e = 0.5 * (2.0 * std::f64::consts::PI * std::f64::consts::E).ln();
        (&self.log_std + half_log_two_pi_e).sum(Kind::Float)
    }

    /// KL(other ‖ self) per state, summed over action dimensions, `[B]`:
    /// `Σ_d log(σ/σ_o) + (σ_o² + (μ_o − μ)²) / (2σ²) − ½`.
    pub fn kl_from(&self, other: &Policy) -> Tensor {
        let var = (&self.log_std * 2.0).exp();
        let other_var = (&other.log_std * 2.0).exp();
        let per_dim = (&self.log_std - &other.log_std)
            + (other_var + (&other.mean - &self.mean).square()) / (var * 2.0)
            - 0.5;
        per_dim.sum_dim_intlist([-1i64].as_slice(), false, Kind::Float)
    }

    /// The same distribution outside the autograd graph.
    pub fn detach(&self) -> Policy {
        Policy {
            mean: self.mean.detach(),
            log_std: self.log_std.detach(),
        }
    }
}

/// `obs → N(μ(obs), σ²)`: μ an MLP with tanh between layers and none after
/// the last, σ = exp(log_std) one learned vector. Actions are in the
/// actor's units: a sample is executed clipped to (−1, 1), and its
/// likelihood is that of the unclipped sample.
#[derive(Debug)]
pub struct GaussianPolicy {
    mean: Mlp,
    log_std: Tensor,
}

impl GaussianPolicy {
    /// The actor under `p`: the mean's layers with PyTorch's default
    /// initialisation, log σ = `init_log_std` in every dimension.
    pub fn new(
        p: &nn::Path<'_>,
        obs_dim: usize,
        hidden: &[usize],
        act_dim: usize,
        init_log_std: f64,
    ) -> Self {
        let mean =
            Mlp::new(&(p / "mean"), obs_dim, hidden, act_dim).with_activation(Activation::Tanh);
        let log_std = p.var("log_std", &[act_dim as i64], nn::Init::Const(init_log_std));
        GaussianPolicy { mean, log_std }
    }

    /// The policy at `obs: [B, O]`.
    pub fn at(&self, obs: &Tensor) -> Policy {
        Policy {
            mean: self.mean.forward(obs),
            log_std: self.log_std.shallow_clone(),
        }
    }

    /// log σ, `[A]`.
    pub fn log_std(&self) -> &Tensor {
        &self.log_std
    }
}

/// `obs → V(obs)`: an MLP with tanh between layers to one number.
#[derive(Debug)]
pub struct ValueHead {
    net: Mlp,
}

impl ValueHead {
    /// A value head under `p`.
    pub fn new(p: &nn::Path<'_>, obs_dim: usize, hidden: &[usize]) -> Self {
        ValueHead {
            net: Mlp::new(p, obs_dim, hidden, 1).with_activation(Activation::Tanh),
        }
    }

    /// `obs: [B, O]` → `[B]`.
    pub fn values(&self, obs: &Tensor) -> Tensor {
        self.net.forward(obs).squeeze_dim(-1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn policy(mean: &[f32], log_std: &[f32]) -> Policy {
        let a = log_std.len() as i64;
        Policy {
            mean: Tensor::from_slice(mean).view([-1, a]),
            log_std: Tensor::from_slice(log_std),
        }
    }

    #[test]
    fn log_prob_entropy_and_kl_match_their_closed_forms() {
        // One dimension, μ = 0.5, σ = e^0.2, at a = 1.
        let p = policy(&[0.5], &[0.2]);
        let sigma = 0.2f64.exp();
        let by_hand =
            -0.5 * ((1.0 - 0.5) / sigma).powi(2) - 0.2 - 0.5 * (2.0 * std::f64::consts::PI).ln();
        let lp = p.log_prob(&Tensor::from_slice(&[1.0f32]).view([1, 1]));
        assert!((lp.double_value(&[0]) - by_hand).abs() < 1e-6);
        let entropy = 0.5 * (2.0 * std::f64::consts::PI * std::f64::consts::E).ln() + 0.2;
        assert!((p.entropy().double_value(&[]) - entropy).abs() < 1e-6);
        // KL(N(0, 1) ‖ N(0.5, σ²)) = log σ + (1 + 0.25)/(2σ²) − ½.
        let q = policy(&[0.0], &[0.0]);
        let kl = 0.2 + 1.25 / (2.0 * sigma * sigma) - 0.5;
        assert!((p.kl_from(&q).double_value(&[0]) - kl).abs() < 1e-6);
        assert!(p.kl_from(&p).double_value(&[0]).abs() < 1e-7);
    }
}
