//! Truncated Quantile Critics (Kuznetsov et al. 2020), `agent: {type: tqc}`.
//!
//! TQC is SAC with distributional critics, so it runs on SAC's runtime
//! ([`crate::Sac`]) with other defaults:
//!
//! - the reward critic is `quantile` (N1 = 5 networks × N2 = 25 atoms,
//!   hidden [512, 512, 512]) with `tqc_truncation` (drop d = 2 atoms per
//!   network): the target is the distribution of the N1·(N2 − d) smallest
//!   pooled atoms, `y_j = r + γ (1 − terminated)(z_j − α log π(a'|s'))`;
//! - the critics' loss is the quantile Huber loss of every atom against every
//!   target atom (chosen because the ensemble has more than one atom);
//! - the actor maximises the mean over all N1·N2 atoms (`actor_value: mean`),
//!   untruncated, as in the reference implementations.
//!
//! With `cost_critic` it is AECTQC (eq. 12, corrected as in DESIGN.md:
//! `α log π − mean(θ_q) + β mean(θ_c)`): the cost critic may be `mlp` or
//! `quantile`, and the `aec` reducer works on pooled atoms.

use aec_core::AgentConfig;

use crate::critic::{ActorValue, CriticSlots};
use crate::sac::config::sac_family_agent;
use crate::sac::{SacFamilyConfig, SacPreset};

/// TQC's reward critic and actor value.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TqcDefaults;

impl SacPreset for TqcDefaults {
    const REWARD_CRITIC: CriticSlots = CriticSlots::DISTRIBUTIONAL_REWARD;

    fn actor_value() -> ActorValue {
        ActorValue::Mean
    }
}

/// `agent: { type: tqc }`: the keys of [`SacFamilyConfig`].
pub type TqcConfig = SacFamilyConfig<TqcDefaults>;

sac_family_agent!(
    TqcConfig,
    "tqc",
    "Truncated Quantile Critics: SAC with quantile critics and truncated targets; with `cost_critic`, AECTQC."
);
