//! Default plugins by slot.
//!
//! An agent's config has slots that hold a plugin (`reward_critic.ensemble`,
//! `cost_critic.reducer`, …). When a YAML file leaves a slot out, the agent
//! asks this module for the slot's default. The defaults themselves are
//! declared elsewhere, by [`default_plugin!`](crate::default_plugin!) in a
//! crate that links the plugins (the toolkit's `aec-plugins`), so neither
//! core nor the agents crate names a plugin.
//!
//! A slot whose default is not linked into the binary resolves to a
//! stand-in ([`crate::plugin::Unlinked`]) that fails validation with an
//! error naming the key path and the slot, instead of panicking.

use serde::de::DeserializeOwned;

use crate::plugin::RoleConfig;

/// The slots the toolkit's own configs fill from defaults.
pub mod slots {
    /// `env`: the task of a run that names none.
    pub const ENV: &str = "env";
    /// `agent`: the learner of a run that names none.
    pub const AGENT: &str = "agent";
    /// The reward critic's ensemble of the SAC and TD3 families.
    pub const REWARD_ENSEMBLE: &str = "reward_critic.ensemble";
    /// The reward critic's reducer of the SAC and TD3 families.
    pub const REWARD_REDUCER: &str = "reward_critic.reducer";
    /// TQC's reward critic ensemble (distributional).
    pub const DISTRIBUTIONAL_REWARD_ENSEMBLE: &str = "tqc.reward_critic.ensemble";
    /// TQC's reward critic reducer.
    pub const DISTRIBUTIONAL_REWARD_REDUCER: &str = "tqc.reward_critic.reducer";
    /// The constraint head's cost ensemble.
    pub const COST_ENSEMBLE: &str = "cost_critic.ensemble";
    /// The constraint head's cost reducer.
    pub const COST_REDUCER: &str = "cost_critic.reducer";
    /// The constraint head's multiplier controller.
    pub const COST_MULTIPLIER: &str = "cost_critic.multiplier";
    /// The constraint head's start-state buffer.
    pub const COST_START_STATES: &str = "cost_critic.start_states";
    /// CVPO's cost critic ensemble (the constraint head's default, 10
    /// members, is AEC's; CVPO's own critics are a plain pair).
    pub const CVPO_COST_ENSEMBLE: &str = "cvpo.cost_critic.ensemble";
    /// CVPO's cost critic reducer.
    pub const CVPO_COST_REDUCER: &str = "cvpo.cost_critic.reducer";
    /// The cost wrapper of a `gymnasium` env that names none.
    pub const GYMNASIUM_WRAPPER: &str = "gymnasium.wrapper";
    /// The Lagrange multiplier of PPO-Lagrangian, FOCOPS and CUP.
    pub const ON_POLICY_LAGRANGIAN: &str = "on_policy.multiplier";
    /// The bounded Lagrange multiplier of FOCOPS and CUP.
    pub const ON_POLICY_BOUNDED_LAGRANGIAN: &str = "on_policy.bounded_multiplier";
    /// The PID multiplier of PPO-PID.
    pub const ON_POLICY_PID: &str = "on_policy.pid";
}

/// One slot's default: a YAML block with a registered `type`.
#[derive(Debug)]
pub struct DefaultPlugin {
    /// The slot it fills (`cost_critic.reducer`).
    pub slot: &'static str,
    /// The block it fills the slot with, as YAML (`{type: aec}`).
    pub yaml: &'static str,
}

inventory::collect!(DefaultPlugin);

/// Declares the default plugin of a slot, as YAML:
/// `aec_core::default_plugin!(slots::COST_REDUCER, "{type: aec}");`
#[macro_export]
macro_rules! default_plugin {
    ($slot:expr, $yaml:literal) => {
        $crate::inventory::submit! {
            $crate::defaults::DefaultPlugin { slot: $slot, yaml: $yaml }
        }
    };
}

/// The YAML of `slot`'s default, if one is linked.
pub fn yaml(slot: &str) -> Option<&'static str> {
    inventory::iter::<DefaultPlugin>
        .into_iter()
        .find(|d| d.slot == slot)
        .map(|d| d.yaml)
}

/// Every declared default, sorted by slot.
pub fn all() -> Vec<&'static DefaultPlugin> {
    let mut all: Vec<_> = inventory::iter::<DefaultPlugin>.into_iter().collect();
    all.sort_by_key(|d| d.slot);
    all
}

/// The default config of `slot`, as the trait object `T` of its role. With
/// no default linked, or one whose plugin is not linked, a stand-in that
/// fails validation with a message naming the slot.
pub fn plugin<T>(slot: &str) -> Box<T>
where
    T: ?Sized + RoleConfig,
    Box<T>: DeserializeOwned,
{
    yaml(slot)
        .and_then(|text| serde_yaml_ng::from_str(text).ok())
        .unwrap_or_else(|| T::unlinked(slot))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plugin::BuildContext;
    use crate::roles::{ReducerSpec, TargetReducerConfig};

    #[test]
    fn a_slot_without_a_linked_default_fails_with_its_key_and_slot() {
        // No crate of this test binary declares defaults.
        let config: Box<dyn TargetReducerConfig> = plugin("cost_critic.reducer");
        let err = config.validate("agent.cost_critic.reducer").unwrap_err();
        let text = err.to_string();
        assert!(text.contains("`agent.cost_critic.reducer`"), "{text}");
        assert!(text.contains("slot `cost_critic.reducer`"), "{text}");
        let ctx = BuildContext::new("agent.cost_critic.reducer");
        let spec = ReducerSpec {
            members: 2,
            atoms: 1,
        };
        let err = config.build(&ctx, &spec).unwrap_err();
        assert!(err.to_string().contains("link_all"), "{err}");
    }
}
