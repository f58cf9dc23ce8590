//! The `mlp` critic ensemble: N scalar critics `Q_i(s, a)`, each an MLP on
//! `[s, a]`, evaluated together by [`aec_nn::EnsembleMlp`].

use aec_core::plugin::BuildContext;
use aec_core::{check, CriticEnsemble, CriticEnsembleConfig, CriticSpec, Result};
use aec_nn::{EnsembleCritic, EnsembleCriticShape};
use serde::{Deserialize, Serialize};

/// The runtime ensemble: [`EnsembleCritic`] with one atom per member.
pub type MlpEnsemble = EnsembleCritic;

/// `type: mlp`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct MlpEnsembleConfig {
    /// N, the number of critics.
    pub members: usize,
    /// Hidden layer widths, shared by all members.
    pub hidden: Vec<usize>,
    /// Adam learning rate of the critics.
    pub lr: f64,
}

impl Default for MlpEnsembleConfig {
    fn default() -> Self {
        MlpEnsembleConfig {
            members: 2,
            hidden: vec![256, 256],
            lr: 3e-4,
        }
    }
}

impl MlpEnsembleConfig {
    /// The shape of the networks for `spec`.
    pub fn shape(&self, spec: &CriticSpec) -> EnsembleCriticShape {
        EnsembleCriticShape {
            input: spec.obs_dim + spec.act_dim,
            members: self.members,
            hidden: self.hidden.clone(),
            atoms: 1,
            lr: self.lr,
            precision: spec.precision,
        }
    }
}

aec_core::plugin! {
    name: "mlp",
    summary: "N scalar MLP critics Q_i(s, a) evaluated as one batched matmul per layer.",
    impl CriticEnsembleConfig for MlpEnsembleConfig {
        fn build(&self, _ctx: &BuildContext, spec: &CriticSpec) -> Result<Box<dyn CriticEnsemble>> {
            Ok(Box::new(MlpEnsemble::new(&self.shape(spec))))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::at_least(path, "members", self.members, 1)?;
            check::layer_widths(path, "hidden", &self.hidden)?;
            check::positive(path, "lr", self.lr)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::{Device, Kind, Tensor};

    #[test]
    fn built_ensemble_returns_one_atom_per_member() {
        tch::set_num_threads(1);
        tch::manual_seed(0);
        let config = MlpEnsembleConfig {
            members: 4,
            hidden: vec![8, 8],
            lr: 1e-3,
        };
        let spec = CriticSpec {
            obs_dim: 3,
            act_dim: 2,
            precision: aec_core::Precision::Fp32,
        };
        let ensemble = config
            .build(&aec_core::BuildContext::default(), &spec)
            .unwrap();
        assert_eq!((ensemble.members(), ensemble.atoms()), (4, 1));
        let obs = Tensor::randn([5, 3], (Kind::Float, Device::Cpu));
        let act = Tensor::randn([5, 2], (Kind::Float, Device::Cpu));
        assert_eq!(ensemble.forward(&obs, &act).size(), vec![4, 5, 1]);
    }
}
