//! The critic pair every agent is made of: a [`CriticEnsemble`] plus the
//! [`TargetReducer`] of its targets, with its config beside it. One type
//! serves the reward critic of SAC, TQC and TD3 and the cost critic of the
//! constraint head, so the TD target, the loss and the actor's value are
//! each written once, and a `quantile` ensemble trains the same way wherever
//! it is plugged in.

use std::cell::Cell;

use aec_core::defaults;
use aec_core::metrics::{in_slot, names};
use aec_core::{
    check, Batch, BuildContext, CriticEnsemble, CriticEnsembleConfig, CriticSpec, Metrics,
    PluginState, ReducerSpec, Result, TargetReducer, TargetReducerConfig,
};
use serde::{Deserialize, Deserializer, Serialize};
use tch::{Kind, Tensor};

// ANCHOR: critic_config
/// A critic block: `{ ensemble: {type: …}, reducer: {type: …} }`. A block
/// left out, or a key left out of it, takes the default of its slot (see
/// [`aec_core::defaults`]): SAC's and TD3's reward critic `mlp` × 2 with
/// `min`, TQC's `quantile` with `tqc_truncation`, the constraint head's
/// cost critic `mlp` × 10 with `aec`.
#[derive(Debug, Serialize)]
pub struct CriticConfig {
    /// The CriticEnsemble plugin.
    pub ensemble: Box<dyn CriticEnsembleConfig>,
    /// The TargetReducer plugin.
    pub reducer: Box<dyn TargetReducerConfig>,
}
// ANCHOR_END: critic_config

/// The two default slots of one critic block.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CriticSlots {
    /// The slot of the CriticEnsemble (`reward_critic.ensemble`).
    pub ensemble: &'static str,
    /// The slot of its TargetReducer.
    pub reducer: &'static str,
}

impl CriticSlots {
    /// SAC's and TD3's reward critic.
    pub const REWARD: CriticSlots = CriticSlots {
        ensemble: defaults::slots::REWARD_ENSEMBLE,
        reducer: defaults::slots::REWARD_REDUCER,
    };
    /// TQC's distributional reward critic.
    pub const DISTRIBUTIONAL_REWARD: CriticSlots = CriticSlots {
        ensemble: defaults::slots::DISTRIBUTIONAL_REWARD_ENSEMBLE,
        reducer: defaults::slots::DISTRIBUTIONAL_REWARD_REDUCER,
    };
    /// The constraint head's cost critic.
    pub const COST: CriticSlots = CriticSlots {
        ensemble: defaults::slots::COST_ENSEMBLE,
        reducer: defaults::slots::COST_REDUCER,
    };
}

impl CriticConfig {
    /// The defaults of `slots`.
    pub fn defaults(slots: CriticSlots) -> Self {
        CriticConfig {
            ensemble: defaults::plugin(slots.ensemble),
            reducer: defaults::plugin(slots.reducer),
        }
    }

    /// Deserialises a critic block whose missing plugins take the defaults
    /// of `slots`.
    pub fn deserialize_with_defaults<'de, D: Deserializer<'de>>(
        deserializer: D,
        slots: CriticSlots,
    ) -> std::result::Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(deny_unknown_fields)]
        struct Block {
            ensemble: Option<Box<dyn CriticEnsembleConfig>>,
            reducer: Option<Box<dyn TargetReducerConfig>>,
        }
        let block = Block::deserialize(deserializer)?;
        Ok(CriticConfig {
            ensemble: block
                .ensemble
                .unwrap_or_else(|| defaults::plugin(slots.ensemble)),
            reducer: block
                .reducer
                .unwrap_or_else(|| defaults::plugin(slots.reducer)),
        })
    }

    /// Checks the plugins' ranges under `path`.
    pub fn validate(&self, path: &str) -> Result<()> {
        self.ensemble.validate(&check::join(path, "ensemble"))?;
        self.reducer.validate(&check::join(path, "reducer"))
    }
}

impl Clone for CriticConfig {
    fn clone(&self) -> Self {
        CriticConfig {
            ensemble: aec_core::config::clone_via_yaml(&self.ensemble),
            reducer: aec_core::config::clone_via_yaml(&self.reducer),
        }
    }
}

/// A built critic: the ensemble, its reducer, and the slot it fills, which
/// prefixes the reducer's metrics (`reward_critic/…`, `cost_critic/…`).
#[derive(Debug)]
pub struct Critic {
    ensemble: Box<dyn CriticEnsemble>,
    reducer: Box<dyn TargetReducer>,
    slot: &'static str,
    /// The ensemble's spread at the last target, for ensembles of more
    /// than one pooled value ([`names::critic`]). A `Cell`, since the target
    /// is computed through `&self`.
    spread: Cell<Option<Spread>>,
}

/// How far an ensemble's members disagree at a batch of target pairs, in
/// the critic's units, each the mean over the batch ([`names::critic`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Spread {
    /// The standard deviation across members of their values (each
    /// member's mean over atoms; the population form, over N).
    pub std: f64,
    /// The members' largest minus smallest value.
    pub range: f64,
    /// The largest minus the smallest pooled value: AEC's kept mean at
    /// K = +(pooled − 1) minus at K = −(pooled − 1).
    pub reachable_correction: f64,
}

impl Spread {
    /// The spread of `values: [members, batch, atoms]`.
    pub fn of(values: &Tensor) -> Spread {
        let mean = |t: Tensor| t.mean(Kind::Double).double_value(&[]);
        let members = values.mean_dim([2i64].as_slice(), false, Kind::Float); // [N, B]
        Spread {
            std: mean(members.std_dim([0i64].as_slice(), false, false)),
            range: mean(
                members.amax([0i64].as_slice(), false) - members.amin([0i64].as_slice(), false),
            ),
            reachable_correction: mean(
                values.amax([0i64, 2].as_slice(), false) - values.amin([0i64, 2].as_slice(), false),
            ),
        }
    }
}

impl Critic {
    /// Builds both plugins for `spec`; `ctx` is the block's key path
    /// (`agent.reward_critic`), `slot` its metric prefix.
    pub fn build(
        config: &CriticConfig,
        ctx: &BuildContext,
        spec: &CriticSpec,
        slot: &'static str,
    ) -> Result<Self> {
        let ensemble = config.ensemble.build(&ctx.child("ensemble"), spec)?;
        let reducer = config.reducer.build(
            &ctx.child("reducer"),
            &ReducerSpec {
                members: ensemble.members(),
                atoms: ensemble.atoms(),
            },
        )?;
        Ok(Critic {
            ensemble,
            reducer,
            slot,
            spread: Cell::new(None),
        })
    }

    /// Whether the ensemble pools more than one value, so that its spread
    /// is logged.
    fn pools_several(&self) -> bool {
        self.ensemble.members() * self.ensemble.atoms() > 1
    }

    /// The reduced target critics at the next pairs, `[B, kept]`, outside
    /// the autograd graph: `reduce(Q'(s', a'))`. Keeps the members' spread
    /// there for [`Critic::metrics`].
    pub fn target(&self, next_obs: &Tensor, next_action: &Tensor) -> Tensor {
        tch::no_grad(|| {
            let values = self.ensemble.forward_target(next_obs, next_action); // [N, B, atoms]
            if self.pools_several() {
                self.spread.set(Some(Spread::of(&values)));
            }
            self.reducer.reduce(&values)
        })
    }

    /// The critics' loss at `(obs, action)` against `target`
    /// ([`critic_loss`]), each member's rows weighted by the ensemble's
    /// bootstrap mask when it has one.
    pub fn td_loss(&mut self, obs: &Tensor, action: &Tensor, target: &Tensor) -> Tensor {
        let weights = self.ensemble.loss_weights(obs.size()[0] as usize);
        critic_loss(
            &self.ensemble.forward(obs, action),
            target,
            weights.as_ref(),
        )
    }

    /// One TD step: trains the critics at `(batch.obs, action)` toward
    /// `signal + γ (1 − terminated) reduce(Q'(s', a'))` ([`td_target`]),
    /// `signal` the reward or the cost `[B, 1]`, `action` and `next_action`
    /// in the actor's units `[B, A]`. Returns the loss.
    pub fn td_step(
        &mut self,
        batch: &Batch,
        signal: &Tensor,
        action: &Tensor,
        next_action: &Tensor,
        gamma: f64,
    ) -> f64 {
        let next_value = self.target(&batch.next_obs, next_action); // [B, kept]
        let target = tch::no_grad(|| td_target(signal, &batch.terminated, &next_value, gamma));
        let loss = self.td_loss(&batch.obs, action, &target);
        self.optimize(&loss)
    }

    /// The reducer's value of the online critics, the mean of what it keeps:
    /// `[B]`, outside the autograd graph (CVPO's E-step values its sampled
    /// actions with it).
    pub fn reduced_value(&self, obs: &Tensor, action: &Tensor) -> Tensor {
        tch::no_grad(|| {
            self.reducer
                .reduce(&self.ensemble.forward(obs, action))
                .mean_dim([-1i64].as_slice(), false, Kind::Float)
        })
    }

    /// One optimiser step on `loss`; returns its value.
    pub fn optimize(&mut self, loss: &Tensor) -> f64 {
        self.ensemble.optimize(loss);
        loss.double_value(&[])
    }

    /// The online critics' values, the mean over atoms, `[N, B]`, outside
    /// the autograd graph.
    pub fn values(&self, obs: &Tensor, action: &Tensor) -> Tensor {
        tch::no_grad(|| {
            self.ensemble
                .forward(obs, action)
                .mean_dim([-1i64].as_slice(), false, Kind::Float)
        })
    }

    /// The value the actor climbs, `[B, 1]`, with the critics' weights
    /// detached (gradients reach `action` only).
    pub fn actor_value(&self, form: ActorValue, obs: &Tensor, action: &Tensor) -> Tensor {
        actor_value(
            form,
            &self.ensemble.forward_input_grad(obs, action),
            self.reducer.as_ref(),
        )
    }

    /// The ensemble's shape, for a reducer built beside the critic's own.
    pub fn reducer_spec(&self) -> ReducerSpec {
        ReducerSpec {
            members: self.ensemble.members(),
            atoms: self.ensemble.atoms(),
        }
    }

    /// `reducer`'s value of the online critics, the mean over atoms of
    /// what it keeps, `[B, 1]`, with the critics' weights detached
    /// (gradients reach `action` only): the constraint head's
    /// `policy_reducer` (CAL's upper confidence bound).
    pub fn value_by(&self, reducer: &dyn TargetReducer, obs: &Tensor, action: &Tensor) -> Tensor {
        reducer
            .reduce(&self.ensemble.forward_input_grad(obs, action))
            .mean_dim([-1i64].as_slice(), true, Kind::Float)
    }

    /// The mean over members and atoms, `[B, 1]`, with the critics' weights
    /// detached.
    pub fn mean_value(&self, obs: &Tensor, action: &Tensor) -> Tensor {
        self.ensemble
            .forward_input_grad(obs, action)
            .mean_dim([0i64, 2].as_slice(), false, Kind::Float)
            .unsqueeze(1)
    }

    /// Polyak averaging of the target critics.
    pub fn update_targets(&mut self, tau: f64) {
        self.ensemble.update_targets(tau);
    }

    /// Feeds a probe's bias to the reducer (AEC's K).
    pub fn observe_bias(&mut self, feedback: &aec_core::BiasFeedback) {
        self.reducer.observe_bias(feedback);
    }

    /// The reducer's metric names and the spread's under this critic's slot.
    pub fn metric_names(&self) -> Vec<String> {
        let spread = if self.pools_several() {
            names::critic::ALL.as_slice()
        } else {
            &[]
        };
        self.reducer
            .metric_names()
            .into_iter()
            .chain(spread.iter().copied())
            .map(|name| in_slot(self.slot, name))
            .collect()
    }

    /// Logs the reducer's metrics and the last target's spread under this
    /// critic's slot.
    pub fn metrics(&self, out: &mut Metrics) {
        out.scoped(self.slot, |out| {
            self.reducer.metrics(out);
            if let Some(spread) = self.spread.get() {
                out.push(names::critic::SPREAD_STD, spread.std);
                out.push(names::critic::SPREAD_RANGE, spread.range);
                out.push(
                    names::critic::REACHABLE_CORRECTION,
                    spread.reachable_correction,
                );
            }
        });
    }
}

impl Critic {
    /// Adds the ensemble's and the reducer's states to `state` as the parts
    /// `ensemble` and `reducer` (checkpoints name them by their role in the
    /// agent: `reward`/`reducer`, `critic`/`reducer`).
    pub fn save_into(&self, state: &mut PluginState, ensemble: &str, reducer: &str) -> Result<()> {
        state
            .with_part(ensemble, self.ensemble.state()?)
            .with_part(reducer, self.reducer.state()?);
        Ok(())
    }

    /// Restores what [`Critic::save_into`] saved.
    pub fn load_from(&mut self, state: &PluginState, ensemble: &str, reducer: &str) -> Result<()> {
        self.ensemble.load_state(&state.part(ensemble)?)?;
        self.reducer.load_state(&state.part(reducer)?)
    }
}

/// The TD target `signal + γ (1 − terminated) next_value`, `[B, kept]`:
/// `signal` is the reward or the cost `[B, 1]`, `next_value` the reduced
/// target critics (minus SAC's entropy term for the reward). Truncated
/// transitions bootstrap: only `terminated` stops it.
pub fn td_target(signal: &Tensor, terminated: &Tensor, next_value: &Tensor, gamma: f64) -> Tensor {
    let not_done: Tensor = 1.0 - terminated; // [B, 1]
    signal + not_done * next_value * gamma
}

/// The critics' loss: `current: [N, B, atoms]` (differentiable) against
/// `target: [B, kept]` (detached), with optional per-member row weights
/// `weights: [N, B, 1]` (a bootstrap mask).
///
/// - Scalar critics (`atoms` = 1): the squared error to the mean of the kept
///   values, averaged over the batch and summed over members, so each
///   member's gradient is that of its own mean squared error. With weights,
///   member i's average is over its own rows: `Σ_b w_ib e_ib² / Σ_b w_ib`.
/// - Distributional critics (`atoms` > 1): the quantile Huber loss of every
///   current atom against every kept target atom
///   ([`aec_nn::quantile_huber_loss`], the mean over all pairs as in TQC).
///   Row weights are for scalar critics only.
pub fn critic_loss(current: &Tensor, target: &Tensor, weights: Option<&Tensor>) -> Tensor {
    let size = current.size();
    debug_assert_eq!(size.len(), 3, "critic values must be [N, B, atoms]");
    if size[2] == 1 {
        let scalar_target = target.mean_dim([-1i64].as_slice(), true, Kind::Float); // [B, 1]
        let squared = (current - scalar_target.unsqueeze(0)).square(); // [N, B, 1]
        match weights {
            None => squared.mean(Kind::Float) * size[0] as f64,
            Some(w) => {
                let rows = w.sum_dim_intlist([1i64, 2].as_slice(), false, Kind::Float); // [N]
                ((squared * w).sum_dim_intlist([1i64, 2].as_slice(), false, Kind::Float)
                    / rows.clamp_min(1.0))
                .sum(Kind::Float)
            }
        }
    } else {
        debug_assert!(weights.is_none(), "row weights are for scalar critics");
        aec_nn::quantile_huber_loss(current, target)
    }
}

/// The seed of a critic's own draws ([`CriticSpec::seed`]): the run's seed
/// mixed with the critic's slot, so that the reward and the cost critics of
/// one run draw different masks.
pub fn critic_seed(seed: u64, slot: &str) -> u64 {
    // FNV-1a over the slot's bytes, then mixed with the seed.
    let slot_hash = slot.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    });
    seed ^ slot_hash
}

/// Which value of the reward critic the actor maximises.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ActorValue {
    /// The mean of the reward reducer's output: SAC's min over its two
    /// critics.
    Reduced,
    /// The mean over every member and atom: TQC's actor, which does not
    /// truncate.
    Mean,
    /// The first member only (mean over its atoms): TD3's `Q_1`.
    First,
}

/// The actor's value `[B, 1]` from `values: [N, B, atoms]`.
pub fn actor_value(form: ActorValue, values: &Tensor, reducer: &dyn TargetReducer) -> Tensor {
    match form {
        ActorValue::Reduced => {
            reducer
                .reduce(values)
                .mean_dim([-1i64].as_slice(), true, Kind::Float)
        }
        ActorValue::Mean => values
            .mean_dim([0i64, 2].as_slice(), false, Kind::Float)
            .unsqueeze(1),
        ActorValue::First => values
            .get(0)
            .mean_dim([-1i64].as_slice(), true, Kind::Float),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use aec_core::Stateful;
    use tch::Device;

    #[derive(Debug)]
    struct MinOverMembers;
    impl Stateful for MinOverMembers {}
    impl TargetReducer for MinOverMembers {
        fn reduce(&self, values: &Tensor) -> Tensor {
            values.amin([0i64].as_slice(), false)
        }
    }

    /// `[2, 2, 2]`: member 0 = [[1, 3], [5, 7]], member 1 = [[2, 0], [4, 4]].
    fn values() -> Tensor {
        Tensor::from_slice(&[1.0f32, 3.0, 5.0, 7.0, 2.0, 0.0, 4.0, 4.0]).view([2, 2, 2])
    }

    fn column(t: &Tensor) -> Vec<f32> {
        Vec::<f32>::try_from(t.view([-1])).unwrap()
    }

    #[test]
    fn the_spread_and_the_reachable_correction_are_the_hand_computed_ones() {
        // Member 0 = [[1, 3], [5, 7]], member 1 = [[2, 0], [4, 4]]: member
        // means per sample (2, 1) and (6, 4). Population std across two
        // members is half their gap: (0.5 + 1) / 2 = 0.75; range (1 + 2) / 2
        // = 1.5. Pooled sample 0 {1, 3, 2, 0}: 3 − 0; sample 1 {5, 7, 4, 4}:
        // 7 − 4; mean 3.
        let spread = Spread::of(&values());
        assert!((spread.std - 0.75).abs() < 1e-6, "{spread:?}");
        assert!((spread.range - 1.5).abs() < 1e-6, "{spread:?}");
        assert!(
            (spread.reachable_correction - 3.0).abs() < 1e-6,
            "{spread:?}"
        );
        // It is the gap AEC's target can span: kept mean at K = +3 (the
        // highest pooled value) minus at K = −3 (the lowest), by brute force.
        let pooled = [[1.0f64, 3.0, 2.0, 0.0], [5.0, 7.0, 4.0, 4.0]];
        let gap: f64 = pooled
            .iter()
            .map(|row| {
                let mut sorted = row.to_vec();
                sorted.sort_by(f64::total_cmp);
                sorted[3] - sorted[0]
            })
            .sum::<f64>()
            / 2.0;
        assert_eq!(gap, spread.reachable_correction);
    }

    #[test]
    fn a_masked_member_learns_from_its_own_rows_only() {
        // Two members, three rows, targets 0: member 0 sees rows 0 and 1,
        // member 1 row 2 only. Loss = (1² + 2²)/2 + 6²/1 = 2.5 + 36.
        let current = Tensor::from_slice(&[1.0f32, 2.0, 3.0, 4.0, 5.0, 6.0])
            .view([2, 3, 1])
            .set_requires_grad(true);
        let target = Tensor::zeros([3, 1], (Kind::Float, Device::Cpu));
        let mask = Tensor::from_slice(&[1.0f32, 1.0, 0.0, 0.0, 0.0, 1.0]).view([2, 3, 1]);
        let loss = critic_loss(&current, &target, Some(&mask));
        assert!((loss.double_value(&[]) - 38.5).abs() < 1e-5);
        loss.backward();
        // d/dc of e²/n: 2c/n on a member's own rows, 0 on the others.
        let grad = Vec::<f32>::try_from(current.grad().view([-1])).unwrap();
        assert_eq!(grad, [1.0, 2.0, 0.0, 0.0, 0.0, 12.0]);
        // A mask of ones is the unmasked loss.
        let ones = Tensor::ones([2, 3, 1], (Kind::Float, Device::Cpu));
        let plain = critic_loss(&current, &target, None).double_value(&[]);
        let full = critic_loss(&current, &target, Some(&ones)).double_value(&[]);
        assert!((plain - full).abs() < 1e-4, "{plain} vs {full}");
    }

    #[test]
    fn actor_values_are_the_documented_means() {
        let v = values();
        // min over members: [[1, 0], [4, 4]] → means [0.5, 4].
        assert_eq!(
            column(&actor_value(ActorValue::Reduced, &v, &MinOverMembers)),
            [0.5, 4.0]
        );
        // all atoms of sample 0: (1+3+2+0)/4; sample 1: (5+7+4+4)/4.
        assert_eq!(
            column(&actor_value(ActorValue::Mean, &v, &MinOverMembers)),
            [1.5, 5.0]
        );
        // member 0 only: (1+3)/2, (5+7)/2.
        assert_eq!(
            column(&actor_value(ActorValue::First, &v, &MinOverMembers)),
            [2.0, 6.0]
        );
    }

    #[test]
    fn scalar_critics_regress_to_the_mean_of_the_kept_values() {
        // Two members with values 1 and 3 for one sample; kept target atoms
        // 0 and 4 (mean 2): each member's squared error is 1.
        let current = Tensor::from_slice(&[1.0f32, 3.0]).view([2, 1, 1]);
        let target = Tensor::from_slice(&[0.0f32, 4.0]).view([1, 2]);
        let loss = critic_loss(&current, &target, None).double_value(&[]);
        assert!((loss - 2.0).abs() < 1e-6, "{loss}");
        let quantiles = Tensor::zeros([1, 1, 3], (Kind::Float, Device::Cpu));
        let want = aec_nn::quantile_huber_loss(&quantiles, &target).double_value(&[]);
        let got = critic_loss(&quantiles, &target, None).double_value(&[]);
        assert_eq!(got, want, "several atoms use the quantile Huber loss");
    }
}
