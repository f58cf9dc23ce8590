//! The `quantile` critic ensemble: N1 distributional critics, each an MLP on
//! `[s, a]` whose N2 outputs are the return's quantiles at
//! `τ_i = (i + 0.5)/N2`. All members run as one batched matmul per layer.

use aec_core::plugin::BuildContext;
use aec_core::{check, CriticEnsemble, CriticEnsembleConfig, CriticSpec, Result};
use aec_nn::{EnsembleCritic, EnsembleCriticShape};
use serde::{Deserialize, Serialize};

/// The runtime ensemble: [`EnsembleCritic`] with `quantiles` atoms per
/// member. Train it with [`aec_nn::quantile_huber_loss`].
pub type QuantileEnsemble = EnsembleCritic;

// ANCHOR: quantile_config
/// `type: quantile`. Defaults are TQC's (5 × 25, three hidden layers of 512).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct QuantileEnsembleConfig {
    /// N1, the number of networks.
    pub members: usize,
    /// N2, the quantile atoms per network.
    pub quantiles: usize,
    /// Hidden layer widths, shared by all members.
    pub hidden: Vec<usize>,
    /// Adam learning rate of the critics.
    pub lr: f64,
    /// β of a randomised prior per network: each network's quantiles are
    /// its own plus β times those of a fixed random network of the same
    /// shape (Osband et al., 2018). 0, the default: no prior.
    pub prior_scale: f64,
}

impl Default for QuantileEnsembleConfig {
    fn default() -> Self {
        QuantileEnsembleConfig {
            members: 5,
            quantiles: 25,
            hidden: vec![512, 512, 512],
            lr: 3e-4,
            prior_scale: 0.0,
        }
    }
}
// ANCHOR_END: quantile_config

impl QuantileEnsembleConfig {
    /// The shape of the networks for `spec`.
    pub fn shape(&self, spec: &CriticSpec) -> EnsembleCriticShape {
        EnsembleCriticShape {
            input: spec.obs_dim + spec.act_dim,
            members: self.members,
            hidden: self.hidden.clone(),
            atoms: self.quantiles,
            lr: self.lr,
            precision: spec.precision,
            prior_scale: self.prior_scale,
        }
    }
}

aec_core::plugin! {
    name: "quantile",
    summary: "N1 distributional critics with N2 quantile atoms each (TQC), as one batched matmul per layer.",
    impl CriticEnsembleConfig for QuantileEnsembleConfig {
        fn build(&self, _ctx: &BuildContext, spec: &CriticSpec) -> Result<Box<dyn CriticEnsemble>> {
            Ok(Box::new(QuantileEnsemble::new(&self.shape(spec))))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::at_least(path, "members", self.members, 1)?;
            check::at_least(path, "quantiles", self.quantiles, 1)?;
            check::layer_widths(path, "hidden", &self.hidden)?;
            check::positive(path, "lr", self.lr)?;
            check::non_negative(path, "prior_scale", self.prior_scale)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aec_core::registry::{check_default_round_trip, Role};
    use tch::{Device, Kind, Tensor};

    #[test]
    fn built_ensemble_returns_members_batch_quantiles() {
        tch::set_num_threads(1);
        tch::manual_seed(0);
        let config = QuantileEnsembleConfig {
            members: 3,
            quantiles: 7,
            hidden: vec![16],
            lr: 1e-3,
            ..Default::default()
        };
        let spec = CriticSpec {
            obs_dim: 4,
            act_dim: 2,
            precision: aec_core::Precision::Fp32,
            seed: 0,
        };
        let ensemble = config
            .build(&aec_core::BuildContext::default(), &spec)
            .unwrap();
        assert_eq!((ensemble.members(), ensemble.atoms()), (3, 7));
        let obs = Tensor::randn([5, 4], (Kind::Float, Device::Cpu));
        let act = Tensor::randn([5, 2], (Kind::Float, Device::Cpu));
        assert_eq!(ensemble.forward(&obs, &act).size(), vec![3, 5, 7]);
        assert_eq!(ensemble.forward_target(&obs, &act).size(), vec![3, 5, 7]);
    }

    #[test]
    fn quantile_regression_orders_the_atoms_of_a_noisy_target() {
        // Targets y = x + U(−5, 5): after fitting, atom i estimates the
        // τ_i-quantile x − 5 + 10 τ_i (the Huber zone κ = 1 is narrow against
        // the noise's width, so the fit is close to the true quantiles).
        tch::set_num_threads(1);
        tch::manual_seed(1);
        let config = QuantileEnsembleConfig {
            members: 2,
            quantiles: 5,
            hidden: vec![32],
            lr: 1e-2,
            ..Default::default()
        };
        let spec = CriticSpec {
            obs_dim: 1,
            act_dim: 1,
            precision: aec_core::Precision::Fp32,
            seed: 0,
        };
        let mut ensemble = config
            .build(&aec_core::BuildContext::default(), &spec)
            .unwrap();
        let act = Tensor::zeros([256, 1], (Kind::Float, Device::Cpu));
        for _ in 0..1500 {
            let obs = Tensor::rand([256, 1], (Kind::Float, Device::Cpu));
            let noise = Tensor::rand([256, 1], (Kind::Float, Device::Cpu)) * 10.0 - 5.0;
            let y = &obs + noise; // one target atom per sample: [B, 1]
            let loss = aec_nn::quantile_huber_loss(&ensemble.forward(&obs, &act), &y);
            ensemble.optimize(&loss);
        }
        let obs = Tensor::full([1, 1], 0.5, (Kind::Float, Device::Cpu));
        let atoms = ensemble.forward(&obs, &act.narrow(0, 0, 1));
        for member in 0..2 {
            let got = Vec::<f32>::try_from(atoms.get(member).view([-1])).unwrap();
            for (i, g) in got.iter().enumerate() {
                let want = 0.5 - 5.0 + 10.0 * (i as f32 + 0.5) / 5.0;
                assert!(
                    (g - want).abs() < 0.5,
                    "member {member} atom {i}: {g} vs {want}"
                );
            }
        }
    }

    #[test]
    fn default_config_round_trips_through_the_registry() {
        check_default_round_trip(Role::CriticEnsemble, "quantile").unwrap();
    }
}
