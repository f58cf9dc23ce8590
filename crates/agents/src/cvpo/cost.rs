//! CVPO's use of the shared cost side ([`CostSide`]): the E-step's cost
//! bound q_c and the diagnostics the constraint head gives the other agents,
//! Ĵc at start states and the Monte-Carlo bias probe that AEC's K follows.
//!
//! There is no multiplier: the constraint is enforced by the E-step's λ.
//!
//! **The bound q_c.** The E-step bounds `mean_s E_q[Q_c(s, a)]` over
//! replayed states. For a per-episode budget b over T-step episodes, q_c is
//! the discounted value of b spread evenly over the episode,
//! `b (1 − γ_c^T) / ((1 − γ_c) T)` (FSRL's threshold); for a discounted
//! limit, the limit itself: [`CostSide::discounted_bound`].

use aec_core::config::clone_via_yaml;
use aec_core::{ConstraintInfo, Metrics, ProbeSettings, ReplayBuffer};
use tch::Tensor;

use super::config::CvpoCostConfig;
use crate::cost_side::{CostSide, CostSideSettings};
use crate::critic::CriticConfig;

impl CvpoCostConfig {
    /// The keys CVPO's cost critic shares with the constraint head.
    pub(crate) fn cost_side(&self) -> CostSideSettings {
        CostSideSettings {
            gamma: self.gamma,
            critic: CriticConfig {
                ensemble: clone_via_yaml(&self.ensemble),
                reducer: clone_via_yaml(&self.reducer),
            },
            start_states: clone_via_yaml(&self.start_states),
            jc_every: self.jc_every,
            jc_batch: self.jc_batch,
            probe: ProbeSettings {
                every: self.probe_every,
                horizon: self.probe_horizon,
                tail_weight: self.probe_tail_weight,
                episodes: self.probe_episodes,
            },
        }
    }
}

/// What CVPO bounds, for `summary.json` and the start of a run.
pub(crate) fn info(cost: &CostSide) -> ConstraintInfo {
    ConstraintInfo {
        measure: format!(
            "E-step bound on E_q[C(s, a)] at replayed states, cost return discounted at {}",
            cost.gamma()
        ),
        bound: cost.discounted_bound(),
        cost_gamma: cost.gamma(),
        per_episode: false,
        warnings: Vec::new(),
    }
}

/// Counts an update; every `jc_every` updates, estimates Ĵc = mean C(s0,
/// π(s0)) over start states with actions from `policy` (`[B, O] → [B, A]`),
/// a diagnostic. Logs the reducer's metrics.
pub(crate) fn after_update(
    cost: &mut CostSide,
    replay: &mut ReplayBuffer,
    policy: impl FnOnce(&Tensor) -> Tensor,
    metrics: &mut Metrics,
) {
    if cost.count_update() {
        if let Some(jc) = cost.estimate_at_start_states(replay, policy, None) {
            cost.record_jc(jc, metrics);
        }
    }
    cost.critic_metrics(metrics);
}
