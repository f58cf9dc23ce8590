//! `type: augmented_lagrangian`: a MultiplierController with a growing
//! penalty weight, after the method of multipliers. Each update
//!
//! ```text
//! β ← clamp(β + ρ (Ĵc − b), 0, beta_max)
//! ρ ← min(ρ · rho_growth, rho_max)
//! ```
//!
//! so early steps are gentle and later ones firm. β and ρ are its state.

use aec_core::plugin::BuildContext;
use aec_core::{
    check, Metrics, MultiplierController, MultiplierControllerConfig, PluginState, Result, Stateful,
};
use serde::{Deserialize, Serialize};

// ANCHOR: config
/// The YAML block `{type: augmented_lagrangian, …}`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct AugmentedLagrangianConfig {
    /// β before the first update.
    pub beta_init: f64,
    /// The first penalty weight ρ.
    pub rho_init: f64,
    /// ρ's factor per update (≥ 1).
    pub rho_growth: f64,
    /// ρ's ceiling.
    pub rho_max: f64,
    /// β's ceiling.
    pub beta_max: f64,
}

impl Default for AugmentedLagrangianConfig {
    fn default() -> Self {
        AugmentedLagrangianConfig {
            beta_init: 0.0,
            rho_init: 1e-3,
            rho_growth: 1.01,
            rho_max: 0.1,
            beta_max: 100.0,
        }
    }
}
// ANCHOR_END: config

// ANCHOR: register
aec_core::plugin! {
    name: "augmented_lagrangian",
    summary: "beta += rho (Jc - b) with a penalty weight rho that grows each update (method of multipliers).",
    metrics: ["augmented_lagrangian/rho" => "the penalty weight ρ"],
    impl MultiplierControllerConfig for AugmentedLagrangianConfig {
        fn build(&self, _ctx: &BuildContext) -> Result<Box<dyn MultiplierController>> {
            Ok(Box::new(AugmentedLagrangian {
                config: self.clone(),
                beta: self.beta_init.min(self.beta_max),
                rho: self.rho_init,
            }))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::non_negative(path, "beta_init", self.beta_init)?;
            check::positive(path, "rho_init", self.rho_init)?;
            check::no_less(path, "rho_growth", self.rho_growth, 1.0)?;
            check::no_less(path, "rho_max", self.rho_max, self.rho_init)?;
            check::positive(path, "beta_max", self.beta_max)
        }
    }
}
// ANCHOR_END: register

/// The metric of ρ; the head logs it under its slot,
/// `cost_critic/augmented_lagrangian/rho`.
const RHO: &str = "augmented_lagrangian/rho";

// ANCHOR: runtime
/// The runtime controller.
#[derive(Clone, Debug, PartialEq)]
pub struct AugmentedLagrangian {
    config: AugmentedLagrangianConfig,
    beta: f64,
    rho: f64,
}

impl AugmentedLagrangian {
    /// The current penalty weight ρ.
    pub fn rho(&self) -> f64 {
        self.rho
    }
}

impl MultiplierController for AugmentedLagrangian {
    fn beta(&self) -> f64 {
        self.beta
    }

    fn update(&mut self, jc_estimate: f64, limit: f64) -> f64 {
        let stepped = self.beta + self.rho * (jc_estimate - limit);
        self.beta = stepped.clamp(0.0, self.config.beta_max);
        self.rho = (self.rho * self.config.rho_growth).min(self.config.rho_max);
        self.beta
    }

    fn metric_names(&self) -> Vec<&'static str> {
        vec![RHO]
    }

    fn metrics(&self, out: &mut Metrics) {
        out.push(RHO, self.rho);
    }
}

/// β and ρ change with every update, so a resumed run needs both.
impl Stateful for AugmentedLagrangian {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state.put("beta", self.beta).put("rho", self.rho);
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.beta = state.get("beta")?;
        self.rho = state.get("rho")?;
        Ok(())
    }
}
// ANCHOR_END: runtime

#[cfg(test)]
mod tests {
    use super::*;
    use aec_core::PluginConfig;

    fn controller() -> Box<dyn MultiplierController> {
        AugmentedLagrangianConfig {
            beta_init: 0.0,
            rho_init: 0.5,
            rho_growth: 2.0,
            rho_max: 1.5,
            beta_max: 10.0,
        }
        .build(&BuildContext::default())
        .unwrap()
    }

    #[test]
    fn beta_follows_the_hand_computed_sequence() {
        let mut c = controller();
        // Ĵc − b = 2: β = 0 + 0.5·2 = 1, ρ → 1.
        assert_eq!(c.update(12.0, 10.0), 1.0);
        // Ĵc − b = 2: β = 1 + 1·2 = 3, ρ → 1.5 (capped from 2).
        assert_eq!(c.update(12.0, 10.0), 3.0);
        // Ĵc − b = −4: β = 3 − 1.5·4 < 0 → 0.
        assert_eq!(c.update(6.0, 10.0), 0.0);
        // Ĵc − b = 20: β = 0 + 1.5·20 = 30 → capped at 10.
        assert_eq!(c.update(30.0, 10.0), 10.0);
    }

    #[test]
    fn saved_state_restores_beta_and_rho() {
        let mut a = controller();
        a.update(12.0, 10.0);
        let mut b = controller();
        b.load_state(&a.state().unwrap()).unwrap();
        assert_eq!(a.update(11.0, 10.0), b.update(11.0, 10.0));
    }

    #[test]
    fn a_shrinking_penalty_is_refused_with_the_key_path() {
        let config = AugmentedLagrangianConfig {
            rho_growth: 0.5,
            ..AugmentedLagrangianConfig::default()
        };
        let err = config.validate("agent.cost_critic.multiplier").unwrap_err();
        assert!(
            err.to_string()
                .contains("agent.cost_critic.multiplier.rho_growth"),
            "{err}"
        );
    }
}
