//! TD3's deterministic policy (Fujimoto et al. 2018): `μ(s) = tanh(MLP(s))`.

use tch::{nn, Tensor};

use crate::Mlp;

/// `obs [batch, obs_dim] → action [batch, act_dim]` in (−1, 1).
#[derive(Debug)]
pub struct DeterministicActor {
    trunk: Mlp,
}

impl DeterministicActor {
    /// An actor for `obs_dim → act_dim` with the given hidden widths, under `p`.
    pub fn new(p: &nn::Path<'_>, obs_dim: usize, hidden: &[usize], act_dim: usize) -> Self {
        DeterministicActor {
            trunk: Mlp::new(&(p / "trunk"), obs_dim, hidden, act_dim),
        }
    }

    /// The same actor computing its hidden layers in `precision`.
    pub fn with_precision(mut self, precision: aec_core::Precision) -> Self {
        self.trunk = self.trunk.with_precision(precision);
        self
    }

    /// The trunk's layers as plain numbers (`μ = tanh(out)`).
    pub fn dense_layers(&self) -> Vec<aec_core::DenseLayer> {
        self.trunk.dense_layers()
    }

    /// `μ(s)`: `[batch, obs_dim]` → `[batch, act_dim]`.
    pub fn forward(&self, obs: &Tensor) -> Tensor {
        self.trunk.forward(obs).tanh()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::{Device, Kind};

    #[test]
    fn actions_are_bounded_and_differentiable_in_the_weights() {
        tch::set_num_threads(1);
        tch::manual_seed(0);
        let vs = nn::VarStore::new(Device::Cpu);
        let actor = DeterministicActor::new(&vs.root(), 3, &[8], 2);
        let obs = Tensor::randn([10, 3], (Kind::Float, Device::Cpu)) * 100.0;
        let action = actor.forward(&obs);
        assert_eq!(action.size(), vec![10, 2]);
        assert!(action.abs().max().double_value(&[]) <= 1.0);
        action.sum(Kind::Float).backward();
        assert!(vs.trainable_variables().iter().all(|v| v.grad().defined()));
    }
}
