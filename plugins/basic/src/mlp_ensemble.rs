//! The `mlp` critic ensemble: N scalar critics `Q_i(s, a)`, each an MLP on
//! `[s, a]`, evaluated together by [`aec_nn::EnsembleMlp`].

use aec_core::{
    check, CriticEnsemble, CriticEnsembleConfig, CriticSpec, PluginState, Result, Stateful,
};
use aec_nn::{polyak_update, Adam, AdamConfig, EnsembleMlp};
use serde::{Deserialize, Serialize};
use tch::{nn, Device, Tensor};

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

#[typetag::serde(name = "mlp")]
impl CriticEnsembleConfig for MlpEnsembleConfig {
    fn build(&self, spec: &CriticSpec) -> Result<Box<dyn CriticEnsemble>> {
        Ok(Box::new(MlpEnsemble::new(self, spec)))
    }

    fn validate(&self, path: &str) -> Result<()> {
        check::at_least(path, "members", self.members, 1)?;
        check::layer_widths(path, "hidden", &self.hidden)?;
        check::positive(path, "lr", self.lr)
    }
}

aec_core::register_plugin!(
    CriticEnsemble,
    "mlp",
    "N scalar MLP critics Q_i(s, a) evaluated as one batched matmul per layer.",
    MlpEnsembleConfig
);

/// The runtime ensemble: online networks, target networks, and Adam.
#[derive(Debug)]
pub struct MlpEnsemble {
    online_store: nn::VarStore,
    target_store: nn::VarStore,
    online: EnsembleMlp,
    target: EnsembleMlp,
    online_params: Vec<Tensor>,
    target_params: Vec<Tensor>,
    adam: Adam,
}

/// The variables of `store` sorted by name, so online and target pair up.
fn sorted_variables(store: &nn::VarStore) -> Vec<(String, Tensor)> {
    let mut vars: Vec<_> = store.variables().into_iter().collect();
    vars.sort_by(|a, b| a.0.cmp(&b.0));
    vars
}

impl MlpEnsemble {
    /// Builds the networks (from libtorch's seeded generator) and copies the
    /// online weights into the targets.
    pub fn new(config: &MlpEnsembleConfig, spec: &CriticSpec) -> Self {
        let input = spec.obs_dim + spec.act_dim;
        let online_store = nn::VarStore::new(Device::Cpu);
        let online = EnsembleMlp::new(
            &(online_store.root() / "q"),
            config.members,
            input,
            &config.hidden,
            1,
        );
        let mut target_store = nn::VarStore::new(Device::Cpu);
        let target = EnsembleMlp::new(
            &(target_store.root() / "q"),
            config.members,
            input,
            &config.hidden,
            1,
        );
        target_store
            .copy(&online_store)
            .expect("online and target ensembles have the same variables");
        target_store.freeze();
        let online_params: Vec<Tensor> = sorted_variables(&online_store)
            .into_iter()
            .map(|(_, t)| t)
            .collect();
        let target_params = sorted_variables(&target_store)
            .into_iter()
            .map(|(_, t)| t)
            .collect();
        let adam = Adam::new(
            online_params.iter().map(Tensor::shallow_clone).collect(),
            AdamConfig::with_lr(config.lr),
        );
        MlpEnsemble {
            online_store,
            target_store,
            online,
            target,
            online_params,
            target_params,
            adam,
        }
    }
}

fn joint_input(obs: &Tensor, act: &Tensor) -> Tensor {
    Tensor::cat(&[obs, act], 1)
}

impl CriticEnsemble for MlpEnsemble {
    fn members(&self) -> usize {
        self.online.members()
    }

    fn atoms(&self) -> usize {
        1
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

impl Stateful for MlpEnsemble {
    fn state(&self) -> Result<PluginState> {
        let mut state =
            PluginState::nested(serde_json::json!({}), vec![("adam", self.adam.state()?)]);
        for (prefix, store) in [
            ("online", &self.online_store),
            ("target", &self.target_store),
        ] {
            for (name, t) in sorted_variables(store) {
                state.tensors.push((format!("{prefix}.{name}"), t));
            }
        }
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        tch::no_grad(|| -> Result<()> {
            for (prefix, store) in [
                ("online", &self.online_store),
                ("target", &self.target_store),
            ] {
                for (name, mut t) in sorted_variables(store) {
                    t.copy_(state.tensor(&format!("{prefix}.{name}"))?);
                }
            }
            Ok(())
        })?;
        self.adam.load_state(&state.part("adam"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use tch::Kind;

    fn spec() -> CriticSpec {
        CriticSpec {
            obs_dim: 3,
            act_dim: 2,
        }
    }

    #[test]
    fn forward_has_shape_members_batch_one_and_targets_start_equal() {
        tch::set_num_threads(1);
        tch::manual_seed(0);
        let config = MlpEnsembleConfig {
            members: 4,
            hidden: vec![8, 8],
            lr: 1e-3,
        };
        let ensemble = MlpEnsemble::new(&config, &spec());
        let obs = Tensor::randn([5, 3], (Kind::Float, Device::Cpu));
        let act = Tensor::randn([5, 2], (Kind::Float, Device::Cpu));
        let q = ensemble.forward(&obs, &act);
        assert_eq!(q.size(), vec![4, 5, 1]);
        let gap = (q - ensemble.forward_target(&obs, &act))
            .abs()
            .max()
            .double_value(&[]);
        assert!(gap < 1e-7);
    }

    #[test]
    fn optimising_a_regression_loss_reduces_it_and_targets_follow_slowly() {
        tch::set_num_threads(1);
        tch::manual_seed(1);
        let config = MlpEnsembleConfig {
            members: 3,
            hidden: vec![16],
            lr: 1e-2,
        };
        let mut ensemble = MlpEnsemble::new(&config, &spec());
        let obs = Tensor::randn([32, 3], (Kind::Float, Device::Cpu));
        let act = Tensor::randn([32, 2], (Kind::Float, Device::Cpu));
        let y = obs.sum_dim_intlist([1i64].as_slice(), true, Kind::Float);
        let loss = |e: &MlpEnsemble| (e.forward(&obs, &act) - &y).square().mean(Kind::Float);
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
        let config = MlpEnsembleConfig {
            members: 2,
            hidden: vec![8],
            lr: 1e-2,
        };
        let obs = Tensor::randn([16, 3], (Kind::Float, Device::Cpu));
        let act = Tensor::randn([16, 2], (Kind::Float, Device::Cpu));
        let step = |e: &mut MlpEnsemble| {
            let l = e.forward(&obs, &act).square().mean(Kind::Float);
            e.optimize(&l);
            e.update_targets(0.1);
        };
        let mut a = MlpEnsemble::new(&config, &spec());
        step(&mut a);
        let saved = a.state().unwrap();
        let copied = PluginState {
            values: saved.values.clone(),
            tensors: saved
                .tensors
                .iter()
                .map(|(n, t)| (n.clone(), t.copy()))
                .collect(),
        };
        tch::manual_seed(99);
        let mut b = MlpEnsemble::new(&config, &spec());
        b.load_state(&copied).unwrap();
        step(&mut a);
        step(&mut b);
        let gap = (a.forward(&obs, &act) - b.forward(&obs, &act))
            .abs()
            .max()
            .double_value(&[]);
        assert!(gap < 1e-7, "restored ensemble diverged by {gap}");
        let gap = (a.forward_target(&obs, &act) - b.forward_target(&obs, &act))
            .abs()
            .max()
            .double_value(&[]);
        assert!(gap < 1e-7);
    }
}
