//! Where a training step's time goes at the presets' small sizes: the
//! `point_run` presets of SAC and AECSAC ([64, 64] networks, batch 128)
//! trained past their warm-up with the loop's profile on
//! ([`aec_core::profile`]), long enough that an evaluation and a checkpoint
//! of the preset's own schedule fall inside.

use std::sync::{Arc, Mutex};

use aec_core::config::{self, Source};
use aec_core::profile::StepProfile;
use aec_train::{train, TrainOptions};
use serde::Serialize;

/// The presets profiled: (name, YAML).
const PRESETS: [(&str, &str); 2] = [
    (
        "SAC on point_run",
        include_str!("../../../examples/configs/point_run/sac.yaml"),
    ),
    ("AECSAC on point_run", crate::DEFAULT_CONFIG),
];

/// One phase of a profiled step.
#[derive(Debug, Serialize)]
pub struct Phase {
    /// The phase's name.
    pub phase: &'static str,
    /// Its time per step.
    pub ms_per_step: f64,
    /// Of the whole step.
    pub share: f64,
}

/// The profile of one preset's steps after its warm-up.
#[derive(Debug, Serialize)]
pub struct PresetProfile {
    /// The preset profiled.
    pub preset: &'static str,
    /// Steps after the warm-up.
    pub steps: u64,
    /// Time per step.
    pub ms_per_step: f64,
    /// Steps per second.
    pub steps_per_s: f64,
    /// The share of a step spent outside the agent's update (acting, the
    /// environment, the replay push, logging, the probe, evaluations,
    /// checkpoints).
    pub outside_update_share: f64,
    /// Every phase the loop timed, in the order the profile recorded them.
    pub phases: Vec<Phase>,
}

/// Profiles `steps` steps after each preset's warm-up, with 1 thread.
pub fn run(steps: usize) -> anyhow::Result<Vec<PresetProfile>> {
    PRESETS
        .iter()
        .map(|(name, text)| profile_preset(name, text, steps))
        .collect()
}

fn profile_preset(name: &'static str, text: &str, steps: usize) -> anyhow::Result<PresetProfile> {
    let preset = config::load(Source::Text { name, text }, &[])?;
    let warmup = preset.train.warmup_steps;
    let overrides = [
        format!("train.steps={}", warmup + steps),
        "train.threads=1".to_string(),
    ];
    let config = config::load(Source::Text { name, text }, &overrides)?;
    let dir = tempfile::tempdir()?;
    let sink = Arc::new(Mutex::new(StepProfile::default()));
    train(
        &config,
        &TrainOptions {
            progress: false,
            profile: Some(sink.clone()),
            ..TrainOptions::new(dir.path().join("run"))
        },
    )?;
    let recorded = sink.lock().unwrap_or_else(|e| e.into_inner()).clone();
    Ok(summarise(name, &recorded))
}

/// Per-step times and shares of `recorded`.
pub fn summarise(preset: &'static str, recorded: &StepProfile) -> PresetProfile {
    let steps = recorded.steps.max(1) as f64;
    let total_s = recorded.total().as_secs_f64();
    let share = |s: f64| if total_s > 0.0 { s / total_s } else { 0.0 };
    let phases: Vec<Phase> = recorded
        .phases
        .iter()
        .map(|(phase, time)| Phase {
            phase,
            ms_per_step: time.as_secs_f64() * 1e3 / steps,
            share: share(time.as_secs_f64()),
        })
        .collect();
    let outside: f64 = phases
        .iter()
        .filter(|p| !p.phase.starts_with("update"))
        .map(|p| p.share)
        .sum();
    let ms_per_step = total_s * 1e3 / steps;
    PresetProfile {
        preset,
        steps: recorded.steps,
        ms_per_step,
        steps_per_s: 1e3 / ms_per_step.max(1e-12),
        outside_update_share: outside,
        phases,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn shares_and_per_step_times_follow_from_the_totals() {
        let recorded = StepProfile {
            phases: vec![
                ("env step", Duration::from_millis(10)),
                ("update: actor", Duration::from_millis(60)),
                ("update: other", Duration::from_millis(20)),
                ("logging", Duration::from_millis(10)),
            ],
            steps: 10,
        };
        let p = summarise("x", &recorded);
        assert!((p.ms_per_step - 10.0).abs() < 1e-9);
        assert!((p.steps_per_s - 100.0).abs() < 1e-6);
        assert!((p.outside_update_share - 0.2).abs() < 1e-9);
        assert!((p.phases[1].ms_per_step - 6.0).abs() < 1e-9);
        assert!((p.phases.iter().map(|p| p.share).sum::<f64>() - 1.0).abs() < 1e-9);
    }
}
