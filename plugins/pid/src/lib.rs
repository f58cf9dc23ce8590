//! `type: pid`, the PID Lagrangian multiplier (Stooke, Achiam & Abbeel 2020,
//! "Responsive Safety in Reinforcement Learning by PID Lagrangian Methods",
//! Algorithm 2), fed with the estimate Ĵc.
//!
//! With the error `Δ = Ĵc − b` (the paper's FCB section prints `b − Ĵc`,
//! which would lower β while the policy is unsafe):
//!
//! ```text
//! P   ← α_p P + (1 − α_p) Δ                  EMA-smoothed proportional term
//! J   ← α_d J + (1 − α_d) Ĵc                 EMA-smoothed cost
//! D   ← max(0, J − J_{delay updates ago})    one-sided derivative on the cost
//! I   ← clamp(I + Ki Δ, 0, max(0, β_max − Kp P − Kd D))   integral, anti-windup
//! β   ← min(β_max, max(0, Kp P + I + Kd D))
//! ```
//!
//! The derivative only ever raises β: it reacts to a rising cost before the
//! integral has caught up, and never pushes β down on a falling one.
//!
//! **Anti-windup.** The upper clamp of I is back-calculation: once the
//! output reaches β_max, the integral holds exactly the share of β_max the
//! other two terms leave, so the first estimate below the limit lowers β at
//! once. Without it (Stooke et al.'s I ← max(0, I + Ki Δ)) β stays at β_max
//! until an integral that kept growing while β was capped has drained.
//!
//! The gains come from the config; only I, the EMAs, the cost history and β
//! are saved, so a resumed run with new gains applies them to that state.
#![warn(missing_docs)]

use std::collections::VecDeque;

use aec_core::plugin::BuildContext;
use aec_core::{
    check, MultiplierController, MultiplierControllerConfig, PluginState, Result, Stateful,
};
use serde::{Deserialize, Serialize};

// ANCHOR: pid_config
/// `type: pid`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PidMultiplierConfig {
    /// Proportional gain.
    pub kp: f64,
    /// Integral gain.
    pub ki: f64,
    /// Derivative gain.
    pub kd: f64,
    /// EMA coefficient α_p of the proportional term (0: no smoothing).
    pub p_ema: f64,
    /// EMA coefficient α_d of the cost in the derivative term.
    pub d_ema: f64,
    /// Updates between the two costs the derivative compares.
    pub d_delay: usize,
    /// β before the first update.
    pub beta_init: f64,
    /// Upper bound of β.
    pub beta_max: f64,
}

impl Default for PidMultiplierConfig {
    fn default() -> Self {
        PidMultiplierConfig {
            kp: 0.1,
            ki: 0.01,
            kd: 0.01,
            p_ema: 0.95,
            d_ema: 0.95,
            d_delay: 10,
            beta_init: 0.0,
            beta_max: 100.0,
        }
    }
}
// ANCHOR_END: pid_config

aec_core::plugin! {
    name: "pid",
    summary: "PID Lagrangian (Stooke et al. 2020): EMA proportional, integral >= 0, one-sided delayed derivative.",
    impl MultiplierControllerConfig for PidMultiplierConfig {
        fn build(&self, _ctx: &BuildContext) -> Result<Box<dyn MultiplierController>> {
            Ok(Box::new(PidMultiplier::new(self.clone())))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            check::non_negative(path, "kp", self.kp)?;
            check::non_negative(path, "ki", self.ki)?;
            check::non_negative(path, "kd", self.kd)?;
            check::half_open(path, "p_ema", self.p_ema, 0.0, 1.0)?;
            check::half_open(path, "d_ema", self.d_ema, 0.0, 1.0)?;
            check::at_least(path, "d_delay", self.d_delay, 1)?;
            check::non_negative(path, "beta_init", self.beta_init)?;
            check::positive(path, "beta_max", self.beta_max)
        }
    }
}

/// The runtime controller.
#[derive(Clone, Debug)]
pub struct PidMultiplier {
    config: PidMultiplierConfig,
    state: PidState,
}

/// What [`PidMultiplier`] saves: its dynamic state, not its gains.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PidState {
    integral: f64,
    proportional: Option<f64>,
    smoothed_cost: Option<f64>,
    cost_history: VecDeque<f64>,
    beta: f64,
}

impl PidMultiplier {
    /// A controller at `beta_init`.
    pub fn new(config: PidMultiplierConfig) -> Self {
        PidMultiplier {
            state: PidState {
                beta: config.beta_init.min(config.beta_max),
                integral: 0.0,
                proportional: None,
                smoothed_cost: None,
                cost_history: VecDeque::new(),
            },
            config,
        }
    }

    /// The integral term I.
    pub fn integral(&self) -> f64 {
        self.state.integral
    }
}

/// One EMA step; the first value initialises the average.
fn ema(previous: Option<f64>, alpha: f64, value: f64) -> f64 {
    previous.map_or(value, |p| alpha * p + (1.0 - alpha) * value)
}

impl MultiplierController for PidMultiplier {
    fn beta(&self) -> f64 {
        self.state.beta
    }

    fn update(&mut self, jc_estimate: f64, limit: f64) -> f64 {
        let c = &self.config;
        let s = &mut self.state;
        let error = jc_estimate - limit;
        let proportional = ema(s.proportional, c.p_ema, error);
        s.proportional = Some(proportional);
        let smoothed = ema(s.smoothed_cost, c.d_ema, jc_estimate);
        s.smoothed_cost = Some(smoothed);
        let reference = s.cost_history.front().copied().unwrap_or(smoothed);
        let derivative = (smoothed - reference).max(0.0);
        s.cost_history.push_back(smoothed);
        if s.cost_history.len() > c.d_delay {
            s.cost_history.pop_front();
        }
        let others = c.kp * proportional + c.kd * derivative;
        let headroom = (c.beta_max - others).max(0.0);
        s.integral = (s.integral + c.ki * error).clamp(0.0, headroom);
        s.beta = (others + s.integral).clamp(0.0, c.beta_max);
        s.beta
    }
}

impl Stateful for PidMultiplier {
    fn state(&self) -> Result<PluginState> {
        PluginState::of(&self.state)
    }

    fn load_state(&mut self, state: &PluginState) -> Result<()> {
        self.state = state.read()?;
        Ok(())
    }
}

/// Call from a binary to make sure the linker keeps this crate's plugin
/// registrations.
pub fn link() {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pid_reproduces_a_hand_computed_beta_sequence() {
        let config = PidMultiplierConfig {
            kp: 0.5,
            ki: 0.1,
            kd: 1.0,
            p_ema: 0.5,
            d_ema: 0.5,
            d_delay: 2,
            beta_init: 0.0,
            beta_max: 100.0,
        };
        let mut pid = PidMultiplier::new(config);
        let limit = 10.0;
        // By hand, with Δ = Ĵc − 10:
        // t1 Ĵc=14: Δ=4;  I=0.4;  P=4;    J=14;   D=max(0,14−14)=0   β=0.5·4+0.4+0      = 2.4
        // t2 Ĵc=18: Δ=8;  I=1.2;  P=6;    J=16;   D=16−14=2          β=3+1.2+2          = 6.2
        // t3 Ĵc=6:  Δ=−4; I=0.8;  P=1;    J=11;   D=max(0,11−14)=0   β=0.5+0.8          = 1.3
        // t4 Ĵc=2:  Δ=−8; I=0.0;  P=−3.5; J=6.5;  D=max(0,6.5−16)=0  β=max(0,−1.75+0)   = 0
        // t5 Ĵc=30: Δ=20; I=2.0;  P=8.25; J=18.25;D=18.25−11=7.25   β=4.125+2+7.25     = 13.375
        let expected = [2.4, 6.2, 1.3, 0.0, 13.375];
        for (jc, want) in [14.0, 18.0, 6.0, 2.0, 30.0].into_iter().zip(expected) {
            let got = pid.update(jc, limit);
            assert!(
                (got - want).abs() < 1e-12,
                "Ĵc={jc}: β={got}, expected {want}"
            );
        }
    }

    #[test]
    fn beta_is_capped_and_never_negative() {
        let mut pid = PidMultiplier::new(PidMultiplierConfig {
            beta_max: 3.0,
            ..PidMultiplierConfig::default()
        });
        for _ in 0..1000 {
            pid.update(1000.0, 0.0);
        }
        assert_eq!(pid.beta(), 3.0);
        for _ in 0..1000 {
            pid.update(0.0, 1000.0);
        }
        assert_eq!(pid.beta(), 0.0);
    }

    #[test]
    fn beta_leaves_beta_max_at_the_first_estimate_under_the_limit() {
        let config = PidMultiplierConfig {
            kp: 0.5,
            ki: 0.5,
            kd: 0.0,
            p_ema: 0.5,
            d_ema: 0.5,
            d_delay: 2,
            beta_init: 0.0,
            beta_max: 10.0,
        };
        let mut pid = PidMultiplier::new(config.clone());
        // By hand, limit 10, Ĵc = 30 for four updates (Δ = 20), then 9:
        // t1: P = 20, Kp P = 10 leaves no headroom: I = 0, β = 10.
        // t2–t4: P = 20, I stays 0, β = 10.
        // t5 Ĵc = 9: Δ = −1, P = 0.5·20 + 0.5·(−1) = 9.5, I = 0,
        //    β = 0.5·9.5 = 4.75: below β_max at once.
        for _ in 0..4 {
            assert_eq!(pid.update(30.0, 10.0), 10.0);
            assert_eq!(pid.integral(), 0.0);
        }
        assert!((pid.update(9.0, 10.0) - 4.75).abs() < 1e-12);

        // The integral's share: Kp P = 5 leaves a headroom of 5, which the
        // integral fills (Ki Δ = 10 a step) and then holds.
        let mut pid = PidMultiplier::new(PidMultiplierConfig { kp: 0.25, ..config });
        for _ in 0..6 {
            assert_eq!(pid.update(30.0, 10.0), 10.0);
        }
        assert_eq!(pid.integral(), 5.0);
        // Ĵc = 9: P = 9.5, Kp P = 2.375; I = 5 − 0.5 = 4.5; β = 6.875.
        assert!((pid.update(9.0, 10.0) - 6.875).abs() < 1e-12);
    }

    #[test]
    fn restored_state_continues_exactly() {
        let mut a = PidMultiplier::new(PidMultiplierConfig::default());
        for jc in [60.0, 70.0, 40.0] {
            a.update(jc, 50.0);
        }
        let mut b = PidMultiplier::new(PidMultiplierConfig::default());
        b.load_state(&a.state().unwrap()).unwrap();
        for jc in [80.0, 20.0, 55.0] {
            assert_eq!(a.update(jc, 50.0), b.update(jc, 50.0));
        }
    }

    #[test]
    fn default_config_round_trips_through_the_registry() {
        aec_core::registry::check_default_round_trip(aec_core::Role::MultiplierController, "pid")
            .unwrap();
    }
}
