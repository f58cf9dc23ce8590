//! The `mlp` critic ensemble: N scalar critics `Q_i(s, a)`, each an MLP on
//! `[s, a]`, evaluated together by [`aec_nn::EnsembleMlp`], with two
//! optional ways to make the members disagree: bootstrap masks that let each
//! member learn from its own rows, and a fixed random prior per member.

use aec_core::plugin::BuildContext;
use aec_core::rng::{self, Rng, Stream};
use aec_core::{
    check, CriticEnsemble, CriticEnsembleConfig, CriticSpec, PluginState, Result, Stateful,
};
use aec_nn::{EnsembleCritic, EnsembleCriticShape};
use rand::Rng as _;
use serde::{Deserialize, Serialize};
use tch::Tensor;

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
    /// The probability that a member learns from a row of a batch, drawn
    /// per member and row for every batch (a bootstrap mask, as in
    /// Bootstrapped DQN). 1, the default: every member learns from every
    /// row, and no mask is drawn.
    pub bootstrap: f64,
    /// β of a randomised prior per member: member i is `f_i + β p_i`, with
    /// `p_i` a fixed random network of the same shape (Osband et al.,
    /// 2018). 0, the default: no prior.
    pub prior_scale: f64,
}

impl Default for MlpEnsembleConfig {
    fn default() -> Self {
        MlpEnsembleConfig {
            members: 2,
            hidden: vec![256, 256],
            lr: 3e-4,
            bootstrap: 1.0,
            prior_scale: 0.0,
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
            prior_scale: self.prior_scale,
        }
    }
}

aec_core::plugin! {
    name: "mlp",
    summary: "N scalar MLP critics Q_i(s, a) evaluated as one batched matmul per layer; optional bootstrap masks and randomised priors.",
    impl CriticEnsembleConfig for MlpEnsembleConfig {
        fn build(&self, _ctx: &BuildContext, spec: &CriticSpec) -> Result<Box<dyn CriticEnsemble>> {
            Ok(Box::new(MlpEnsemble::new(self, spec)))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::at_least(path, "members", self.members, 1)?;
            check::layer_widths(path, "hidden", &self.hidden)?;
            check::positive(path, "lr", self.lr)?;
            check::positive(path, "bootstrap", self.bootstrap)?;
            check::closed(path, "bootstrap", self.bootstrap, 0.0, 1.0)?;
            check::non_negative(path, "prior_scale", self.prior_scale)
        }
    }
}

/// The runtime ensemble: the networks, and the generator of the masks when
/// `bootstrap < 1`.
#[derive(Debug)]
pub struct MlpEnsemble {
    critic: EnsembleCritic,
    masks: Option<(f64, Rng)>,
}

impl MlpEnsemble {
    /// The networks for `spec` (from libtorch's seeded generator) and, with
    /// bootstrap masks, their generator seeded by `spec.seed`.
    pub fn new(config: &MlpEnsembleConfig, spec: &CriticSpec) -> Self {
        MlpEnsemble {
            critic: EnsembleCritic::new(&config.shape(spec)),
            masks: (config.bootstrap < 1.0).then(|| {
                (
                    config.bootstrap,
                    rng::stream(spec.seed, Stream::EnsembleMasks),
                )
            }),
        }
    }
}

impl CriticEnsemble for MlpEnsemble {
    fn members(&self) -> usize {
        self.critic.members()
    }

    fn atoms(&self) -> usize {
        self.critic.atoms()
    }

    fn forward(&self, obs: &Tensor, act: &Tensor) -> Tensor {
        self.critic.forward(obs, act)
    }

    fn forward_input_grad(&self, obs: &Tensor, act: &Tensor) -> Tensor {
        self.critic.forward_input_grad(obs, act)
    }

    fn forward_target(&self, obs: &Tensor, act: &Tensor) -> Tensor {
        self.critic.forward_target(obs, act)
    }

    fn optimize(&mut self, loss: &Tensor) {
        self.critic.optimize(loss);
    }

    fn update_targets(&mut self, tau: f64) {
        self.critic.update_targets(tau);
    }

    /// A fresh mask `[members, batch, 1]` of 0/1, each entry 1 with
    /// probability `bootstrap`.
    fn loss_weights(&mut self, batch: usize) -> Option<Tensor> {
        let members = self.critic.members();
        let (keep, rng) = self.masks.as_mut()?;
        let mask: Vec<f32> = (0..members * batch)
            .map(|_| f32::from(rng.random::<f64>() < *keep))
            .collect();
        Some(Tensor::from_slice(&mask).view([members as i64, batch as i64, 1]))
    }
}

impl Stateful for MlpEnsemble {
    fn state(&self) -> Result<PluginState> {
        let mut state = self.critic.state()?;
        if let Some((_, rng)) = &self.masks {
            state.put("mask_rng", rng);
        }
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.critic.load_state(state)?;
        if let Some((_, rng)) = &mut self.masks {
            *rng = state.get("mask_rng")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aec_core::PluginConfig;
    use tch::{Device, Kind};

    fn spec() -> CriticSpec {
        CriticSpec {
            obs_dim: 3,
            act_dim: 2,
            precision: aec_core::Precision::Fp32,
            seed: 7,
        }
    }

    fn config(members: usize, bootstrap: f64) -> MlpEnsembleConfig {
        MlpEnsembleConfig {
            members,
            hidden: vec![8, 8],
            lr: 1e-3,
            bootstrap,
            prior_scale: 0.0,
        }
    }

    #[test]
    fn built_ensemble_returns_one_atom_per_member() {
        tch::set_num_threads(1);
        tch::manual_seed(0);
        let mut ensemble = config(4, 1.0)
            .build(&aec_core::BuildContext::default(), &spec())
            .unwrap();
        assert_eq!((ensemble.members(), ensemble.atoms()), (4, 1));
        let obs = Tensor::randn([5, 3], (Kind::Float, Device::Cpu));
        let act = Tensor::randn([5, 2], (Kind::Float, Device::Cpu));
        assert_eq!(ensemble.forward(&obs, &act).size(), vec![4, 5, 1]);
        assert!(ensemble.loss_weights(5).is_none(), "no mask by default");
    }

    #[test]
    fn bootstrap_masks_differ_by_member_keep_their_share_and_resume() {
        tch::manual_seed(0);
        let mut a = MlpEnsemble::new(&config(4, 0.5), &spec());
        let first = a.loss_weights(2000).unwrap();
        assert_eq!(first.size(), vec![4, 2000, 1]);
        let share = first.mean(Kind::Double).double_value(&[]);
        assert!((share - 0.5).abs() < 0.03, "kept share {share}");
        let members: Vec<Vec<f32>> = (0..4)
            .map(|i| Vec::<f32>::try_from(first.get(i).view([-1])).unwrap())
            .collect();
        assert_ne!(members[0], members[1], "members see different rows");
        // Restored mid-run, the masks continue where they were.
        let mut b = MlpEnsemble::new(&config(4, 0.5), &spec());
        b.load_state(&a.state().unwrap()).unwrap();
        let (next_a, next_b) = (a.loss_weights(50).unwrap(), b.loss_weights(50).unwrap());
        assert!(next_a.equal(&next_b));
    }

    #[test]
    fn a_prior_spreads_the_members_at_init_and_is_checked() {
        tch::set_num_threads(1);
        let spread = |prior_scale: f64| {
            tch::manual_seed(5);
            let ensemble = MlpEnsemble::new(
                &MlpEnsembleConfig {
                    prior_scale,
                    ..config(6, 1.0)
                },
                &spec(),
            );
            let obs = Tensor::randn([64, 3], (Kind::Float, Device::Cpu));
            let act = Tensor::randn([64, 2], (Kind::Float, Device::Cpu));
            let q = ensemble.forward(&obs, &act);
            q.std_dim([0i64].as_slice(), false, false)
                .mean(Kind::Float)
                .double_value(&[])
        };
        // Independent priors add variance: the members' spread grows with β.
        let (none, some, more) = (spread(0.0), spread(3.0), spread(10.0));
        assert!(none < some && some < more, "{none} {some} {more}");
        let err = MlpEnsembleConfig {
            prior_scale: -1.0,
            ..config(2, 1.0)
        }
        .validate("c")
        .unwrap_err()
        .to_string();
        assert!(err.contains("prior_scale"), "{err}");
    }
}
