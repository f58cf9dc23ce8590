//! The `fixed` and `lagrangian` multiplier controllers.

use aec_core::plugin::BuildContext;
use aec_core::{
    check, MultiplierController, MultiplierControllerConfig, PluginState, Result, Stateful,
};
use aec_nn::ScalarAdam;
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

/// How the `lagrangian` controller turns the gradient `Ĵc − b` into a step.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MultiplierOptimizer {
    /// `lr (Ĵc − b)`: a step in proportion to the violation.
    Sgd,
    /// Adam (β₁ 0.9, β₂ 0.999, ε 1e-8) on the loss `−β (Ĵc − b)`, as
    /// OmniSafe's Lagrange multipliers step: each step is about `lr`
    /// whatever the violation's scale, then β is clamped to [0, β_max].
    Adam,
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
    /// How the gradient becomes a step.
    pub optimizer: MultiplierOptimizer,
}

impl Default for LagrangianMultiplierConfig {
    fn default() -> Self {
        LagrangianMultiplierConfig {
            lr: 1e-3,
            beta_init: 0.0,
            parametrization: Parametrization::Beta,
            beta_max: 100.0,
            optimizer: MultiplierOptimizer::Sgd,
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
                adam: ScalarAdam::default(),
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
    adam: ScalarAdam,
}

impl MultiplierController for LagrangianMultiplier {
    fn beta(&self) -> f64 {
        self.beta
    }

    fn update(&mut self, jc_estimate: f64, limit: f64) -> f64 {
        let violation = jc_estimate - limit;
        let step = match self.config.optimizer {
            MultiplierOptimizer::Sgd => self.config.lr * violation,
            MultiplierOptimizer::Adam => self.adam.step(-violation, self.config.lr),
        };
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
        if self.config.optimizer == MultiplierOptimizer::Adam {
            state.put("adam", self.adam);
        }
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.beta = state.get("beta")?;
        if self.config.optimizer == MultiplierOptimizer::Adam {
            self.adam = state.get("adam")?;
        }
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
    fn adam_steps_are_about_lr_whatever_the_violation() {
        let mut c = LagrangianMultiplierConfig {
            lr: 0.035,
            beta_init: 0.001,
            optimizer: MultiplierOptimizer::Adam,
            ..Default::default()
        }
        .build(&aec_core::BuildContext::default())
        .unwrap();
        // The first bias-corrected Adam step is lr · g/|g|: β rises by
        // 0.035 for a violation of 250 as for one of 1.
        let beta = c.update(275.0, 25.0);
        assert!((beta - (0.001 + 0.035)).abs() < 1e-9, "{beta}");
        // By hand, the second with g = −1 after g = −250:
        // m = 0.9·(−25) + 0.1·(−1) = −22.6, v = 0.999·62.5 + 0.001 = 62.4385;
        // m̂ = −22.6/0.19, v̂ = 62.4385/(1 − 0.999²).
        let m_hat = -22.6 / (1.0 - 0.81);
        let v_hat: f64 = 62.4385 / (1.0 - 0.998001);
        let want = 0.036 - 0.035 * m_hat / (v_hat.sqrt() + 1e-8);
        let beta = c.update(26.0, 25.0);
        assert!((beta - want).abs() < 1e-9, "{beta} vs {want}");
        // β stays at 0 or above.
        for _ in 0..100 {
            c.update(0.0, 25.0);
        }
        assert_eq!(c.beta(), 0.0);
    }

    #[test]
    fn log_beta_steps_are_multiplicative() {
        let mut c = LagrangianMultiplierConfig {
            lr: 0.1,
            beta_init: 2.0,
            parametrization: Parametrization::LogBeta,
            beta_max: 100.0,
            optimizer: MultiplierOptimizer::Sgd,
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
