//! The `fixed` and `lagrangian` multiplier controllers.

use aec_core::plugin::BuildContext;
use aec_core::{
    check, MultiplierController, MultiplierControllerConfig, PluginState, Result, Stateful,
};
use serde::{Deserialize, Serialize};

/// `type: fixed`: β never changes (bias studies such as the paper's Figure 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FixedMultiplierConfig {
    /// The constant β.
    pub beta: f64,
}

impl Default for FixedMultiplierConfig {
    fn default() -> Self {
        FixedMultiplierConfig { beta: 0.0 }
    }
}

aec_core::plugin! {
    name: "fixed",
    summary: "A constant beta, for bias studies.",
    impl MultiplierControllerConfig for FixedMultiplierConfig {
        fn build(&self, _ctx: &BuildContext) -> Result<Box<dyn MultiplierController>> {
            Ok(Box::new(FixedMultiplier { beta: self.beta }))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::non_negative(path, "beta", self.beta)
        }
    }
}

/// The runtime `fixed` controller.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FixedMultiplier {
    beta: f64,
}

impl Stateful for FixedMultiplier {}

impl MultiplierController for FixedMultiplier {
    fn beta(&self) -> f64 {
        self.beta
    }

    fn update(&mut self, _jc_estimate: f64, _limit: f64) -> f64 {
        self.beta
    }
}

/// What the `lagrangian` controller's gradient step moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Parametrization {
    /// `β ← max(0, β + lr (Ĵc − b))`.
    Beta,
    /// `log β ← log β + lr (Ĵc − b)`: multiplicative steps, β > 0 always.
    LogBeta,
}

/// `type: lagrangian`: gradient ascent of the Lagrangian in β, the usual
/// SAC-Lagrangian update.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct LagrangianMultiplierConfig {
    /// Step size.
    pub lr: f64,
    /// β before the first update (> 0 for `log_beta`).
    pub beta_init: f64,
    /// Which variable takes the gradient step.
    pub parametrization: Parametrization,
    /// Upper bound of β.
    pub beta_max: f64,
}

impl Default for LagrangianMultiplierConfig {
    fn default() -> Self {
        LagrangianMultiplierConfig {
            lr: 1e-3,
            beta_init: 0.0,
            parametrization: Parametrization::Beta,
            beta_max: 100.0,
        }
    }
}

aec_core::plugin! {
    name: "lagrangian",
    summary: "Gradient ascent on beta (or log beta) with its own step size: the SAC-Lagrangian update.",
    impl MultiplierControllerConfig for LagrangianMultiplierConfig {
        fn build(&self, _ctx: &BuildContext) -> Result<Box<dyn MultiplierController>> {
            Ok(Box::new(LagrangianMultiplier {
                config: self.clone(),
                beta: self.beta_init.min(self.beta_max),
            }))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::positive(path, "lr", self.lr)?;
            check::positive(path, "beta_max", self.beta_max)?;
            match self.parametrization {
                Parametrization::Beta => check::non_negative(path, "beta_init", self.beta_init),
                Parametrization::LogBeta => check::positive(path, "beta_init", self.beta_init),
            }
        }
    }
}

/// The runtime `lagrangian` controller.
#[derive(Clone, Debug, PartialEq)]
pub struct LagrangianMultiplier {
    config: LagrangianMultiplierConfig,
    beta: f64,
}

impl MultiplierController for LagrangianMultiplier {
    fn beta(&self) -> f64 {
        self.beta
    }

    fn update(&mut self, jc_estimate: f64, limit: f64) -> f64 {
        let step = self.config.lr * (jc_estimate - limit);
        let beta = match self.config.parametrization {
            Parametrization::Beta => self.beta + step,
            Parametrization::LogBeta => (self.beta.ln() + step).exp(),
        };
        self.beta = beta.clamp(0.0, self.config.beta_max);
        self.beta
    }
}

impl Stateful for LagrangianMultiplier {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state.put("beta", self.beta);
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.beta = state.get("beta")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lagrangian_beta_follows_the_gradient_of_the_constraint_violation() {
        let mut c = LagrangianMultiplierConfig {
            lr: 0.1,
            ..Default::default()
        }
        .build(&aec_core::BuildContext::default())
        .unwrap();
        // β: 0 → 0.1·(15 − 10) = 0.5 → 0.5 + 0.1·(12 − 10) = 0.7 → max(0, 0.7 − 1.0) = 0.
        assert!((c.update(15.0, 10.0) - 0.5).abs() < 1e-12);
        assert!((c.update(12.0, 10.0) - 0.7).abs() < 1e-12);
        assert_eq!(c.update(0.0, 10.0), 0.0);
    }

    #[test]
    fn log_beta_steps_are_multiplicative() {
        let mut c = LagrangianMultiplierConfig {
            lr: 0.1,
            beta_init: 2.0,
            parametrization: Parametrization::LogBeta,
            beta_max: 100.0,
        }
        .build(&aec_core::BuildContext::default())
        .unwrap();
        let beta = c.update(20.0, 10.0);
        assert!((beta - 2.0 * 1.0f64.exp()).abs() < 1e-12);
        let beta = c.update(0.0, 10.0);
        assert!((beta - 2.0).abs() < 1e-12);
    }

    #[test]
    fn fixed_beta_ignores_the_estimate() {
        let mut c = FixedMultiplierConfig { beta: 0.5 }
            .build(&aec_core::BuildContext::default())
            .unwrap();
        assert_eq!(c.update(1e6, 0.0), 0.5);
    }
}
