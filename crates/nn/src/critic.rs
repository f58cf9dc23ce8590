//! The runtime shared by the ensemble critic plugins (`mlp`, `quantile`):
//! N MLP critics on `[s, a]` with `atoms` outputs each, their frozen target
//! copies, one Adam over all members, and optionally a fixed random prior
//! network per member.

use aec_core::{CriticEnsemble, PluginState, Precision, Result, Stateful};
use tch::{nn, Device, Tensor};

use crate::store_state::{load_store, save_store, sorted_variables};
use crate::{polyak_update, Adam, AdamConfig, EnsembleMlp};

/// Shape and optimiser of an [`EnsembleCritic`].
#[derive(Clone, Debug, PartialEq)]
pub struct EnsembleCriticShape {
    /// Input width: `obs_dim + act_dim`.
    pub input: usize,
    /// N, the number of critics.
    pub members: usize,
    /// Hidden layer widths, shared by all members.
    pub hidden: Vec<usize>,
    /// Outputs per member: 1 for a scalar critic, the quantile count for a
    /// distributional one.
    pub atoms: usize,
    /// Adam learning rate.
    pub lr: f64,
    /// The hidden layers' matmuls, online and target networks alike.
    pub precision: Precision,
    /// β of a randomised prior per member (Osband, Aslanides and Cassirer,
    /// 2018): member i computes `Q_i = f_i + β p_i`, where `p_i` is an
    /// untrained network of the same shape, drawn once and never updated.
    /// Where the data do not pin the members down, their priors keep them
    /// apart. 0: no prior.
    pub prior_scale: f64,
}

/// Online networks, target networks, and Adam.
#[derive(Debug)]
pub struct EnsembleCritic {
    online_store: nn::VarStore,
    target_store: nn::VarStore,
    online: EnsembleMlp,
    target: EnsembleMlp,
    online_params: Vec<Tensor>,
    target_params: Vec<Tensor>,
    atoms: usize,
    adam: Adam,
    prior: Option<Prior>,
}

/// The fixed random prior networks `p_i` and their weight β.
#[derive(Debug)]
struct Prior {
    store: nn::VarStore,
    network: EnsembleMlp,
    scale: f64,
}

impl Prior {
    /// `β p(x)`: `[N, B, atoms]`, with no gradient to the prior's weights.
    fn scaled(&self, x: &Tensor) -> Tensor {
        self.network.forward_detached(x) * self.scale
    }
}

impl EnsembleCritic {
    /// Builds the networks (from libtorch's seeded generator), copies the
    /// online weights into the targets, and then draws the priors (so that
    /// without one every other network's weights stay as they were).
    pub fn new(shape: &EnsembleCriticShape) -> Self {
        let build = |store: &nn::VarStore| {
            EnsembleMlp::new(
                &(store.root() / "q"),
                shape.members,
                shape.input,
                &shape.hidden,
                shape.atoms,
            )
            .with_precision(shape.precision)
        };
        let online_store = nn::VarStore::new(Device::Cpu);
        let online = build(&online_store);
        let mut target_store = nn::VarStore::new(Device::Cpu);
        let target = build(&target_store);
        target_store
            .copy(&online_store)
            .expect("online and target ensembles have the same variables");
        target_store.freeze();
        let params = |store: &nn::VarStore| -> Vec<Tensor> {
            sorted_variables(store)
                .into_iter()
                .map(|(_, t)| t)
                .collect()
        };
        let online_params = params(&online_store);
        let target_params = params(&target_store);
        let adam = Adam::new(
            online_params.iter().map(Tensor::shallow_clone).collect(),
            AdamConfig::with_lr(shape.lr),
        );
        let prior = (shape.prior_scale > 0.0).then(|| {
            let mut store = nn::VarStore::new(Device::Cpu);
            let network = build(&store);
            store.freeze();
            Prior {
                store,
                network,
                scale: shape.prior_scale,
            }
        });
        EnsembleCritic {
            online_store,
            target_store,
            online,
            target,
            online_params,
            target_params,
            atoms: shape.atoms,
            adam,
            prior,
        }
    }

    /// `network(x) + β p(x)`, or `network(x)` without a prior.
    fn with_prior(&self, x: &Tensor, network: Tensor) -> Tensor {
        match &self.prior {
            Some(prior) => network + prior.scaled(x),
            None => network,
        }
    }
}

/// `[s, a]`: `[B, obs_dim + act_dim]`.
fn joint_input(obs: &Tensor, act: &Tensor) -> Tensor {
    Tensor::cat(&[obs, act], 1)
}

impl CriticEnsemble for EnsembleCritic {
    fn members(&self) -> usize {
        self.online.members()
    }

    fn atoms(&self) -> usize {
        self.atoms
    }

    fn forward(&self, obs: &Tensor, act: &Tensor) -> Tensor {
        let x = joint_input(obs, act);
        self.with_prior(&x, self.online.forward(&x))
    }

    fn forward_input_grad(&self, obs: &Tensor, act: &Tensor) -> Tensor {
        let x = joint_input(obs, act);
        self.with_prior(&x, self.online.forward_detached(&x))
    }

    /// The target networks plus the same fixed priors.
    fn forward_target(&self, obs: &Tensor, act: &Tensor) -> Tensor {
        let x = joint_input(obs, act);
        tch::no_grad(|| self.with_prior(&x, self.target.forward(&x)))
    }

    fn optimize(&mut self, loss: &Tensor) {
        self.adam.backward_step(loss);
    }

    fn update_targets(&mut self, tau: f64) {
        polyak_update(&self.target_params, &self.online_params, tau);
    }
}

impl Stateful for EnsembleCritic {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state.with_part("adam", self.adam.state()?);
        save_store(&mut state, "online", &self.online_store);
        save_store(&mut state, "target", &self.target_store);
        if let Some(prior) = &self.prior {
            save_store(&mut state, "prior", &prior.store);
        }
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        load_store(state, "online", &self.online_store)?;
        load_store(state, "target", &self.target_store)?;
        if let Some(prior) = &self.prior {
            load_store(state, "prior", &prior.store)?;
        }
        self.adam.load_state(&state.part("adam")?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::Kind;

    fn shape(members: usize, hidden: &[usize], atoms: usize, lr: f64) -> EnsembleCriticShape {
        EnsembleCriticShape {
            input: 5,
            members,
            hidden: hidden.to_vec(),
            atoms,
            lr,
            precision: Precision::Fp32,
            prior_scale: 0.0,
        }
    }

    fn inputs(batch: i64) -> (Tensor, Tensor) {
        (
            Tensor::randn([batch, 3], (Kind::Float, Device::Cpu)),
            Tensor::randn([batch, 2], (Kind::Float, Device::Cpu)),
        )
    }

    #[test]
    fn forward_has_shape_members_batch_atoms_and_targets_start_equal() {
        tch::set_num_threads(1);
        tch::manual_seed(0);
        for atoms in [1, 7] {
            let ensemble = EnsembleCritic::new(&shape(4, &[8, 8], atoms, 1e-3));
            let (obs, act) = inputs(5);
            let q = ensemble.forward(&obs, &act);
            assert_eq!(q.size(), vec![4, 5, atoms as i64]);
            let gap = (q - ensemble.forward_target(&obs, &act))
                .abs()
                .max()
                .double_value(&[]);
            assert!(gap < 1e-7);
        }
    }

    #[test]
    fn optimising_a_regression_loss_reduces_it_and_targets_follow_slowly() {
        tch::set_num_threads(1);
        tch::manual_seed(1);
        let mut ensemble = EnsembleCritic::new(&shape(3, &[16], 1, 1e-2));
        let (obs, act) = inputs(32);
        let y = obs.sum_dim_intlist([1i64].as_slice(), true, Kind::Float);
        let loss = |e: &EnsembleCritic| (e.forward(&obs, &act) - &y).square().mean(Kind::Float);
        let before = loss(&ensemble).double_value(&[]);
        for _ in 0..100 {
            let l = loss(&ensemble);
            ensemble.optimize(&l);
            ensemble.update_targets(0.01);
        }
        let after = loss(&ensemble).double_value(&[]);
        assert!(after < 0.5 * before, "loss {before} -> {after}");
        let lag = (ensemble.forward(&obs, &act) - ensemble.forward_target(&obs, &act))
            .abs()
            .max()
            .double_value(&[]);
        assert!(lag > 1e-4, "targets moved as fast as the online networks");
    }

    #[test]
    fn a_prior_adds_beta_times_a_fixed_network_to_online_and_target_alike() {
        tch::set_num_threads(1);
        tch::manual_seed(3);
        let beta = 2.5;
        let mut ensemble = EnsembleCritic::new(&EnsembleCriticShape {
            prior_scale: beta,
            ..shape(3, &[8], 2, 1e-2)
        });
        let (obs, act) = inputs(6);
        let x = joint_input(&obs, &act);
        // Computed apart: the prior's own network on the same input.
        let prior = |e: &EnsembleCritic| e.prior.as_ref().unwrap().network.forward(&x).detach();
        let prior_before = prior(&ensemble);
        let gap = |a: Tensor, b: Tensor| (a - b).abs().max().double_value(&[]);
        let q = ensemble.forward(&obs, &act);
        assert!(gap(q, ensemble.online.forward(&x) + &prior_before * beta) < 1e-6);
        for _ in 0..20 {
            let l = ensemble.forward(&obs, &act).square().mean(Kind::Float);
            ensemble.optimize(&l);
        }
        // Training moved the online networks, never the prior, and the
        // targets (not updated, tau 0) still add the same prior.
        assert_eq!(gap(prior(&ensemble), prior_before.shallow_clone()), 0.0);
        let target = ensemble.forward_target(&obs, &act);
        assert!(
            gap(
                target,
                ensemble.target.forward(&x).detach() + &prior_before * beta
            ) < 1e-6
        );
        // The priors differ by member: without training, they spread the
        // members apart.
        let by_member = prior_before.std_dim([0i64].as_slice(), false, false);
        assert!(by_member.min().double_value(&[]) > 0.0);
        // A resumed ensemble gets the same prior back.
        let saved = ensemble.state().unwrap().deep_copy();
        tch::manual_seed(99);
        let mut restored = EnsembleCritic::new(&EnsembleCriticShape {
            prior_scale: beta,
            ..shape(3, &[8], 2, 1e-2)
        });
        restored.load_state(&saved).unwrap();
        assert_eq!(
            gap(restored.forward(&obs, &act), ensemble.forward(&obs, &act)),
            0.0
        );
    }

    #[test]
    fn without_a_prior_the_state_holds_no_prior_and_init_is_unchanged() {
        tch::set_num_threads(1);
        tch::manual_seed(4);
        let plain = EnsembleCritic::new(&shape(2, &[8], 1, 1e-2));
        tch::manual_seed(4);
        let with_prior = EnsembleCritic::new(&EnsembleCriticShape {
            prior_scale: 1.0,
            ..shape(2, &[8], 1, 1e-2)
        });
        let (obs, act) = inputs(4);
        let x = joint_input(&obs, &act);
        let gap = (plain.online.forward(&x) - with_prior.online.forward(&x))
            .abs()
            .max()
            .double_value(&[]);
        assert_eq!(gap, 0.0, "the prior is drawn after the critics");
        let has_prior = |e: &EnsembleCritic| {
            let state = e.state().unwrap();
            let found = state.tensors().iter().any(|(k, _)| k.starts_with("prior."));
            found
        };
        assert!(!has_prior(&plain));
        assert!(has_prior(&with_prior));
    }

    #[test]
    fn saved_state_restores_networks_and_optimiser() {
        tch::set_num_threads(1);
        tch::manual_seed(2);
        let config = shape(2, &[8], 3, 1e-2);
        let (obs, act) = inputs(16);
        let step = |e: &mut EnsembleCritic| {
            let l = e.forward(&obs, &act).square().mean(Kind::Float);
            e.optimize(&l);
            e.update_targets(0.1);
        };
        let mut a = EnsembleCritic::new(&config);
        step(&mut a);
        let saved = a.state().unwrap();
        let copied = saved.deep_copy();
        tch::manual_seed(99);
        let mut b = EnsembleCritic::new(&config);
        b.load_state(&copied).unwrap();
        step(&mut a);
        step(&mut b);
        for (x, y) in [
            (a.forward(&obs, &act), b.forward(&obs, &act)),
            (a.forward_target(&obs, &act), b.forward_target(&obs, &act)),
        ] {
            let gap = (x - y).abs().max().double_value(&[]);
            assert!(gap < 1e-7, "restored ensemble diverged by {gap}");
        }
    }
}
