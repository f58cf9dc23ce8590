//! The `cal_lagrangian` multiplier controller: CAL's primal-dual
//! update (Wu et al., "Off-Policy Primal-Dual Safe Reinforcement Learning",
//! ICLR 2024, reference code ZifanWu/CAL), an augmented Lagrangian. (The
//! name `augmented_lagrangian` is the plugin tutorial's example crate's,
//! and a name is registered once per role.)
//!
//! CAL's actor minimises `α log π − Q + (λ − r) C_ucb(s, π(s))` with the
//! rectification `r = min(c (b − Ĵc), λ)`: the weight of the cost is
//!
//! ```text
//! β = λ − min(c (b − Ĵc), λ) = max(0, λ + c (Ĵc − b)),
//! ```
//!
//! the augmented Lagrangian's multiplier of a one-sided constraint, with c
//! its convexity (penalty) parameter. β grows with the violation at once,
//! without waiting for λ, and falls to 0 as soon as the estimate is c·λ
//! below the limit. The dual λ itself takes Adam steps on log λ for the
//! loss `λ (b − Ĵc)` (so it rises while Ĵc > b), at CAL's rate 3e-4 from
//! λ = ln 2. With `jc_every: 1` both follow every update, as CAL's do.

use aec_core::metrics::Metrics;
use aec_core::plugin::BuildContext;
use aec_core::{
    check, MultiplierController, MultiplierControllerConfig, PluginState, Result, Stateful,
};
use aec_nn::ScalarAdam;
use serde::{Deserialize, Serialize};

/// The metric of the dual λ, before the slot's prefix.
pub const METRIC_LAMBDA: &str = "cal_lagrangian/lambda";

/// `type: cal_lagrangian`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CalLagrangianConfig {
    /// Adam's rate on log λ (CAL: 3e-4).
    pub lr: f64,
    /// λ before the first update (CAL: ln 2 ≈ 0.6931), > 0.
    pub lambda_init: f64,
    /// c, the convexity parameter (CAL: 10; 100 for Ant, 1000 for
    /// HalfCheetah and Humanoid).
    pub c: f64,
    /// Upper bound of λ and of β (CAL has none; the default 10⁶ only
    /// keeps them finite).
    pub beta_max: f64,
}

impl Default for CalLagrangianConfig {
    fn default() -> Self {
        CalLagrangianConfig {
            lr: 3e-4,
            lambda_init: std::f64::consts::LN_2,
            c: 10.0,
            beta_max: 1e6,
        }
    }
}

aec_core::plugin! {
    name: "cal_lagrangian",
    summary: "CAL's augmented Lagrangian: beta = max(0, lambda + c (Jc - b)), lambda by Adam steps on log lambda.",
    metrics: [
        "cal_lagrangian/lambda" => "the dual λ; β = max(0, λ + c (Ĵc − b))",
    ],
    impl MultiplierControllerConfig for CalLagrangianConfig {
        fn build(&self, _ctx: &BuildContext) -> Result<Box<dyn MultiplierController>> {
            Ok(Box::new(CalLagrangian::new(self.clone())))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::positive(path, "lr", self.lr)?;
            check::positive(path, "beta_max", self.beta_max)?;
            check::non_negative(path, "c", self.c)?;
            check::closed(path, "lambda_init", self.lambda_init, f64::MIN_POSITIVE, self.beta_max)
        }
    }
}

/// The runtime controller.
#[derive(Clone, Debug, PartialEq)]
pub struct CalLagrangian {
    config: CalLagrangianConfig,
    log_lambda: f64,
    adam: ScalarAdam,
    /// `Ĵc − b` at the last update (0 before the first).
    violation: f64,
}

impl CalLagrangian {
    /// The controller at λ = `lambda_init`, before any estimate.
    pub fn new(config: CalLagrangianConfig) -> Self {
        CalLagrangian {
            log_lambda: config.lambda_init.ln(),
            config,
            adam: ScalarAdam::default(),
            violation: 0.0,
        }
    }

    /// The dual λ.
    pub fn lambda(&self) -> f64 {
        self.log_lambda.exp()
    }
}

impl MultiplierController for CalLagrangian {
    fn beta(&self) -> f64 {
        (self.lambda() + self.config.c * self.violation).clamp(0.0, self.config.beta_max)
    }

    fn update(&mut self, jc_estimate: f64, limit: f64) -> f64 {
        self.violation = jc_estimate - limit;
        // d/d log λ of λ (b − Ĵc) is λ (b − Ĵc).
        let gradient = -self.lambda() * self.violation;
        self.log_lambda = (self.log_lambda + self.adam.step(gradient, self.config.lr))
            .min(self.config.beta_max.ln());
        self.beta()
    }

    fn metric_names(&self) -> Vec<&'static str> {
        vec![METRIC_LAMBDA]
    }

    fn metrics(&self, out: &mut Metrics) {
        out.push(METRIC_LAMBDA, self.lambda());
    }
}

impl Stateful for CalLagrangian {
    fn state(&self) -> Result<PluginState> {
        let mut state = PluginState::new();
        state
            .put("log_lambda", self.log_lambda)
            .put("adam", self.adam)
            .put("violation", self.violation);
        Ok(state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.log_lambda = state.get("log_lambda")?;
        self.adam = state.get("adam")?;
        self.violation = state.get("violation")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn controller(c: f64) -> CalLagrangian {
        CalLagrangian::new(CalLagrangianConfig {
            lr: 0.01,
            lambda_init: 0.5,
            c,
            beta_max: 100.0,
        })
    }

    /// β against CAL's formula written out, `λ − min(c (b − Ĵc), λ)`, with
    /// λ after the step computed by hand: the first Adam step on log λ is
    /// `−lr · g/(|g| + 1e-8)`, so λ = 0.5·e^{0.01} to 1e-8 when Ĵc > b.
    #[test]
    fn beta_is_lambda_minus_cal_s_rectification() {
        let mut c = controller(10.0);
        assert_eq!(c.beta(), 0.5, "λ before any estimate");
        let beta = c.update(3.0, 2.5);
        let lambda = 0.5 * 0.01f64.exp();
        assert!((c.lambda() - lambda).abs() < 1e-8);
        let rect = (10.0f64 * (2.5 - 3.0)).min(lambda);
        assert!(
            (beta - (c.lambda() - rect.min(c.lambda()))).abs() < 1e-12,
            "{beta}"
        );
        assert!((beta - (lambda + 5.0)).abs() < 1e-8);
        // Below the limit by more than λ/c: the rectification takes all of λ.
        let mut c = controller(10.0);
        let beta = c.update(2.0, 2.5);
        assert!((c.lambda() - 0.5 * (-0.01f64).exp()).abs() < 1e-8);
        assert_eq!(beta, 0.0);
        // c = 0 is the plain Lagrangian on log λ.
        let mut c = controller(0.0);
        assert!((c.update(9.0, 2.5) - 0.5 * 0.01f64.exp()).abs() < 1e-8);
    }

    #[test]
    fn the_state_round_trips_and_the_default_config_too() {
        let mut a = controller(10.0);
        for jc in [3.0, 2.0, 2.7] {
            a.update(jc, 2.5);
        }
        let mut b = controller(10.0);
        b.load_state(&a.state().unwrap()).unwrap();
        assert_eq!(a, b);
        assert_eq!(a.update(2.6, 2.5), b.update(2.6, 2.5));
        aec_core::registry::check_default_round_trip(
            aec_core::Role::MultiplierController,
            "cal_lagrangian",
        )
        .unwrap();
    }
}
