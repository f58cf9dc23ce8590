//! The toolkit's default plugins, in the spirit of Bevy's `DefaultPlugins`.
//!
//! - [`link_all`] references every built-in crate that registers plugins,
//!   envs and agents, so the linker keeps their registrations (a crate that
//!   nothing references is dropped, and its `inventory` entries with it).
//!   The CLI and every test call it once.
//! - The defaults of the slots an agent's config may leave empty are
//!   declared here, as YAML, and nowhere else: the agents crate asks for a
//!   slot ([`aec_core::defaults`]) and never names a plugin.
//!
//! | slot | default |
//! |---|---|
//! | `env` | `point_run` |
//! | `agent` | `sac` |
//! | `reward_critic.ensemble`, `reward_critic.reducer` | `mlp` (2 members), `min`: SAC's clipped double Q |
//! | `tqc.reward_critic.ensemble`, `tqc.reward_critic.reducer` | `quantile` (5 × 25), `tqc_truncation` |
//! | `cost_critic.ensemble` | `mlp` with 10 members |
//! | `cost_critic.reducer` | `aec` |
//! | `cost_critic.multiplier` | `pid` |
//! | `cost_critic.start_states` | `first_c_buffer` |
//! | `cvpo.cost_critic.ensemble`, `cvpo.cost_critic.reducer` | `mlp` (2 members), `min`: CVPO's cost critic pair |
//! | `gymnasium.cost` | `velocity` |
//! | `on_policy.multiplier` | `lagrangian` (Adam at rate 0.035, from 0.001): PPO-Lagrangian's λ |
//! | `on_policy.bounded_multiplier` | `lagrangian` as above, at most 2: FOCOPS' ν and CUP's λ |
//! | `on_policy.pid` | `pid` (from 0.001): PPO-PID's λ |
//!
//! The gymnasium bridge (`aec-gym`) embeds Python, so it is linked by the
//! binaries that want it (the `aec` CLI) rather than by this crate.
#![warn(missing_docs)]

use aec_core::default_plugin;
use aec_core::defaults::slots;

default_plugin!(slots::ENV, "{type: point_run}");
default_plugin!(slots::AGENT, "{type: sac}");
default_plugin!(slots::REWARD_ENSEMBLE, "{type: mlp}");
default_plugin!(slots::REWARD_REDUCER, "{type: min}");
default_plugin!(slots::DISTRIBUTIONAL_REWARD_ENSEMBLE, "{type: quantile}");
default_plugin!(
    slots::DISTRIBUTIONAL_REWARD_REDUCER,
    "{type: tqc_truncation}"
);
default_plugin!(slots::COST_ENSEMBLE, "{type: mlp, members: 10}");
default_plugin!(slots::COST_REDUCER, "{type: aec}");
default_plugin!(slots::COST_MULTIPLIER, "{type: pid}");
default_plugin!(slots::COST_START_STATES, "{type: first_c_buffer}");
default_plugin!(slots::CVPO_COST_ENSEMBLE, "{type: mlp, members: 1}");
default_plugin!(slots::CVPO_COST_REDUCER, "{type: min}");
default_plugin!(slots::GYMNASIUM_WRAPPER, "{type: velocity}");
// OmniSafe's Lagrange settings for its on-policy agents: λ from 0.001,
// Adam at rate 0.035; FOCOPS and CUP bound it by 2.
default_plugin!(
    slots::ON_POLICY_LAGRANGIAN,
    "{type: lagrangian, lr: 0.035, beta_init: 0.001, optimizer: adam}"
);
default_plugin!(
    slots::ON_POLICY_BOUNDED_LAGRANGIAN,
    "{type: lagrangian, lr: 0.035, beta_init: 0.001, beta_max: 2.0, optimizer: adam}"
);
default_plugin!(slots::ON_POLICY_PID, "{type: pid, beta_init: 0.001}");

/// References every built-in plugin crate, so that the linker keeps their
/// registrations. Call it once from a binary or a test before loading
/// configs.
pub fn link_all() {
    aec_plugin_basic::link();
    aec_plugin_aec::link();
    aec_plugin_pid::link();
    aec_plugin_fcb::link();
    aec_plugin_tqc::link();
    aec_plugin_costs::link();
    aec_envs::link();
    aec_agents::link();
    aec_on_policy::link();
}

#[cfg(test)]
mod tests {
    use aec_core::registry::{self, Role};

    #[test]
    fn every_default_names_a_registered_plugin_of_its_role() {
        super::link_all();
        let all = aec_core::defaults::all();
        assert_eq!(all.len(), 16, "{all:?}");
        for default in all {
            let yaml: serde_yaml_ng::Value = serde_yaml_ng::from_str(default.yaml).unwrap();
            let name = yaml["type"].as_str().unwrap();
            let found = Role::ALL
                .iter()
                .any(|role| registry::find(*role, name).is_ok());
            assert!(found, "slot `{}`: `{name}` is not registered", default.slot);
        }
    }
}
