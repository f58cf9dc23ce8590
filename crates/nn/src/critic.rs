//! The runtime shared by the ensemble critic plugins (`mlp`, `quantile`):
//! N MLP critics on `[s, a]` with `atoms` outputs each, their frozen target
//! copies, and one Adam over all members.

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
}

impl EnsembleCritic {
    /// Builds the networks (from libtorch's seeded generator) and copies the
    /// online weights into the targets.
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
        EnsembleCritic {
            online_store,
            target_store,
            online,
            target,
            online_params,
            target_params,
            atoms: shape.atoms,
            adam,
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
        self.online.forward(&joint_input(obs, act))
    }

    fn forward_input_grad(&self, obs: &Tensor, act: &Tensor) -> Tensor {
        self.online.forward_detached(&joint_input(obs, act))
    }

    fn forward_target(&self, obs: &Tensor, act: &Tensor) -> Tensor {
        tch::no_grad(|| self.target.forward(&joint_input(obs, act)))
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
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        load_store(state, "online", &self.online_store)?;
        load_store(state, "target", &self.target_store)?;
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
