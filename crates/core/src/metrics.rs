//! Metric names (public API) and a small collector.
//!
//! The trainer's and agents' own metrics are the constants in [`names`].
//! A plugin's metrics are declared by the plugin (its registry entry and its
//! role's `metric_names`) and logged under the slot it fills:
//! [`Metrics::scoped`] turns the `aec` reducer's `aec/k` into
//! `cost_critic/aec/k` in the cost critic and `reward_critic/aec/k` in the
//! reward critic, so two of them never share a column.

use std::borrow::Cow;

use crate::error::{Error, Result};

/// Checks that `name` can be a column of `metrics.csv` and a TensorBoard
/// tag: not empty, and free of commas, quotes, whitespace and control
/// characters, any of which would corrupt the CSV.
pub fn check_name(name: &str) -> Result<()> {
    let reason = if name.is_empty() {
        Some("it is empty")
    } else if name.contains(',') {
        Some("it contains a comma, the CSV separator")
    } else if name.contains('"') {
        Some("it contains a quote")
    } else if name.chars().any(|c| c.is_whitespace() || c.is_control()) {
        Some("it contains whitespace or a control character")
    } else {
        None
    };
    match reason {
        Some(reason) => Err(Error::BadMetricName {
            name: name.to_string(),
            reason,
        }),
        None => Ok(()),
    }
}

/// `slot/name`: a plugin's metric as logged in the slot it fills.
pub fn in_slot(slot: &str, name: &str) -> String {
    format!("{slot}/{name}")
}

/// The public metric names, as they appear in `metrics.csv` and TensorBoard.
pub mod names {
    /// The return of a finished training episode.
    pub const TRAIN_EPISODE_RETURN: &str = "train/episode_return";
    /// The cost of a finished training episode.
    pub const TRAIN_EPISODE_COST: &str = "train/episode_cost";
    /// Mean return of the deterministic policy's evaluation.
    pub const EVAL_RETURN: &str = "eval/return";
    /// Mean cost per episode of the deterministic policy's evaluation.
    pub const EVAL_COST: &str = "eval/cost";
    /// Its mean cost return discounted at γ_c.
    pub const EVAL_DISCOUNTED_COST: &str = "eval/discounted_cost";
    /// Mean return of the stochastic policy's evaluation.
    pub const EVAL_STOCHASTIC_RETURN: &str = "eval/stochastic_return";
    /// Mean cost per episode of the stochastic policy's evaluation.
    pub const EVAL_STOCHASTIC_COST: &str = "eval/stochastic_cost";
    /// Its mean cost return discounted at γ_c.
    pub const EVAL_STOCHASTIC_DISCOUNTED_COST: &str = "eval/stochastic_discounted_cost";
    /// The actor's loss.
    pub const LOSS_ACTOR: &str = "loss/actor";
    /// The reward critics' TD loss.
    pub const LOSS_REWARD_CRITIC: &str = "loss/reward_critic";
    /// The cost critics' TD loss.
    pub const LOSS_COST_CRITIC: &str = "loss/cost_critic";
    /// The Lagrange multiplier β.
    pub const CONSTRAINT_BETA: &str = "constraint/beta";
    /// The estimate Ĵc that β follows.
    pub const CONSTRAINT_JC_ESTIMATE: &str = "constraint/jc_estimate";
    /// The limit on Ĵc's measure.
    pub const CONSTRAINT_LIMIT: &str = "constraint/limit";
    /// The reward critics' bias against Monte-Carlo returns (eq. 7).
    pub const PROBE_Q_BIAS: &str = "probe/q_bias";
    /// The cost critics' bias against Monte-Carlo cost returns (eq. 7).
    pub const PROBE_C_BIAS: &str = "probe/c_bias";
    /// The standard error of `probe/c_bias` across the probe's rollouts.
    pub const PROBE_C_BIAS_SE: &str = "probe/c_bias_se";
    /// The entropy coefficient α.
    pub const ENTROPY_ALPHA: &str = "entropy/alpha";
    /// Environment steps per second since the last row.
    pub const PERF_STEPS_PER_S: &str = "perf/steps_per_s";
    /// Env workers replaced after a crash so far in the run; a column only
    /// of runs whose env may restart ([`crate::Env::restarts`]).
    pub const ENV_RESTARTS: &str = "env/restarts";

    /// Every public name, in the column order of `metrics.csv`.
    pub const ALL: &[&str] = &[
        TRAIN_EPISODE_RETURN,
        TRAIN_EPISODE_COST,
        EVAL_RETURN,
        EVAL_COST,
        EVAL_DISCOUNTED_COST,
        EVAL_STOCHASTIC_RETURN,
        EVAL_STOCHASTIC_COST,
        EVAL_STOCHASTIC_DISCOUNTED_COST,
        LOSS_ACTOR,
        LOSS_REWARD_CRITIC,
        LOSS_COST_CRITIC,
        CONSTRAINT_BETA,
        CONSTRAINT_JC_ESTIMATE,
        CONSTRAINT_LIMIT,
        PROBE_Q_BIAS,
        PROBE_C_BIAS,
        PROBE_C_BIAS_SE,
        ENTROPY_ALPHA,
        PERF_STEPS_PER_S,
    ];

    /// The evaluation columns of one policy: the return, the cost per
    /// episode and the discounted cost return.
    #[derive(Clone, Copy, Debug, PartialEq, Eq)]
    pub struct EvalColumns {
        /// The return column.
        pub ret: &'static str,
        /// The cost-per-episode column.
        pub cost: &'static str,
        /// The discounted cost column.
        pub discounted_cost: &'static str,
    }

    impl EvalColumns {
        /// The column of the cost a limit bounds: the discounted cost
        /// return for a discounted limit, else the cost per episode.
        pub fn cost_on(&self, discounted: bool) -> &'static str {
            if discounted {
                self.discounted_cost
            } else {
                self.cost
            }
        }
    }

    /// The evaluation columns of the stochastic policy, or of the
    /// deterministic one.
    pub fn eval_columns(stochastic: bool) -> EvalColumns {
        if stochastic {
            EvalColumns {
                ret: EVAL_STOCHASTIC_RETURN,
                cost: EVAL_STOCHASTIC_COST,
                discounted_cost: EVAL_STOCHASTIC_DISCOUNTED_COST,
            }
        } else {
            EvalColumns {
                ret: EVAL_RETURN,
                cost: EVAL_COST,
                discounted_cost: EVAL_DISCOUNTED_COST,
            }
        }
    }

    /// The diagnostics of every critic ensemble of more than one pooled
    /// value, logged under its slot (`cost_critic/spread_std`): measured on
    /// the target critics at the sampled next pairs of each update, in the
    /// critic's units, the mean over the batch.
    pub mod critic {
        /// The standard deviation across members of their values (each
        /// member's mean over atoms).
        pub const SPREAD_STD: &str = "spread_std";
        /// The members' largest minus their smallest value.
        pub const SPREAD_RANGE: &str = "spread_range";
        /// The reachable correction: the mean of what AEC keeps at K =
        /// +(pooled − 1) minus at K = −(pooled − 1), which is the largest
        /// pooled value minus the smallest. No K can move the one-step
        /// target further than this.
        pub const REACHABLE_CORRECTION: &str = "reachable_correction";
        /// All three, in column order.
        pub const ALL: [&str; 3] = [SPREAD_STD, SPREAD_RANGE, REACHABLE_CORRECTION];

        /// What each measures, for the metric reference.
        pub fn describe(name: &str) -> Option<&'static str> {
            Some(match name {
                SPREAD_STD => "the standard deviation across members of the target critics at the sampled next pairs (each member's mean over atoms), mean over the batch",
                SPREAD_RANGE => "the members' largest minus smallest target value there",
                REACHABLE_CORRECTION => "the largest minus the smallest pooled target value there: AEC's kept mean at K = +(pooled − 1) minus at K = −(pooled − 1), the most any K can move the one-step target",
                _ => return None,
            })
        }
    }

    /// What each public name measures (the book's metric reference is
    /// generated from this).
    pub fn describe(name: &str) -> Option<&'static str> {
        Some(match name {
            TRAIN_EPISODE_RETURN => "undiscounted return of the training episodes that ended in the interval",
            TRAIN_EPISODE_COST => "undiscounted cost of the training episodes that ended in the interval",
            EVAL_RETURN => "mean return of the deterministic policy over `train.eval_episodes` episodes from fixed seeds",
            EVAL_COST => "mean undiscounted cost of those evaluation episodes",
            EVAL_DISCOUNTED_COST => "mean cost return of those episodes discounted at the cost measure's γ (the cost critic's γ_c, or a discounted limit's)",
            EVAL_STOCHASTIC_RETURN => "mean return of the stochastic (training) policy over the same episodes' start states",
            EVAL_STOCHASTIC_COST => "mean undiscounted cost of the stochastic policy's evaluation episodes: what a per-episode budget bounds",
            EVAL_STOCHASTIC_DISCOUNTED_COST => "their mean discounted cost return: what a discounted limit bounds",
            LOSS_ACTOR => "the actor's loss, including the β C term when constrained",
            LOSS_REWARD_CRITIC => "the reward critics' loss (squared error, or quantile Huber for quantile critics)",
            LOSS_COST_CRITIC => "the cost critics' loss",
            CONSTRAINT_BETA => "the Lagrange multiplier β",
            CONSTRAINT_JC_ESTIMATE => "Ĵc, the estimate β follows: the cost critics at start states (discounted at γ_c), or the mean cost of recent training episodes",
            CONSTRAINT_LIMIT => "the limit on Ĵc's measure (`summary.json`'s `cost_limit.measure` says which)",
            PROBE_Q_BIAS => "the probe's mean of (reward critic − Monte-Carlo return), a diagnostic",
            PROBE_C_BIAS => "the probe's mean of (cost critic − Monte-Carlo cost-to-go), eq. 7: the mean of its rollouts' biases",
            PROBE_C_BIAS_SE => "the standard error of `probe/c_bias` across the probe's rollouts (logged when it has several)",
            ENTROPY_ALPHA => "SAC's and TQC's entropy coefficient α",
            PERF_STEPS_PER_S => "environment steps per second over the interval, updates included",
            ENV_RESTARTS => "times the training env's worker was replaced after a crash so far in the run (`env.restart_on_crash`), resumed processes included; a column only when the env may restart",
            _ => return None,
        })
    }
}

/// Named scalar values reported by one update or one evaluation.
#[derive(Clone, Debug, Default)]
pub struct Metrics {
    entries: Vec<(Cow<'static, str>, f64)>,
}

impl Metrics {
    /// An empty collection.
    pub fn new() -> Self {
        Self::default()
    }

    /// Records `value` under `name`.
    pub fn push(&mut self, name: impl Into<Cow<'static, str>>, value: f64) {
        self.entries.push((name.into(), value));
    }

    /// The recorded values, in order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, f64)> {
        self.entries.iter().map(|(n, v)| (n.as_ref(), *v))
    }

    /// The last value recorded under `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.entries
            .iter()
            .rev()
            .find(|(n, _)| n == name)
            .map(|(_, v)| *v)
    }

    /// Removes every entry.
    pub fn clear(&mut self) {
        self.entries.clear();
    }

    /// Runs `report` and prefixes every name it records with `slot/`: the
    /// metrics of the plugin that fills `slot`.
    pub fn scoped(&mut self, slot: &str, report: impl FnOnce(&mut Metrics)) {
        let start = self.entries.len();
        report(self);
        for (name, _) in &mut self.entries[start..] {
            *name = Cow::Owned(in_slot(slot, name));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::names;

    #[test]
    fn every_public_name_has_a_description_and_unknown_names_none() {
        for name in names::ALL.iter().chain([&names::ENV_RESTARTS]) {
            assert!(
                names::describe(name).is_some(),
                "`{name}` has no description"
            );
        }
        assert_eq!(names::describe("no/such_metric"), None);
    }

    #[test]
    fn names_that_would_corrupt_the_csv_are_refused() {
        for name in names::ALL {
            super::check_name(name).unwrap();
        }
        super::check_name("cost_critic/aec/k").unwrap();
        for bad in ["", "a,b", "a\nb", "two words", "q\"uote", "tab\t"] {
            let err = super::check_name(bad).unwrap_err();
            assert!(err.to_string().contains("metric name"), "{err}");
        }
    }

    #[test]
    fn scoped_metrics_carry_their_slot() {
        let mut m = super::Metrics::new();
        m.push("loss/actor", 1.0);
        m.scoped("cost_critic", |m| m.push("aec/k", 2.0));
        m.scoped("reward_critic", |m| m.push("aec/k", 3.0));
        let got: Vec<(&str, f64)> = m.iter().collect();
        assert_eq!(
            got,
            vec![
                ("loss/actor", 1.0),
                ("cost_critic/aec/k", 2.0),
                ("reward_critic/aec/k", 3.0)
            ]
        );
    }
}
