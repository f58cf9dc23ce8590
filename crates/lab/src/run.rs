//! The run façade: where a run's config comes from, training it into a
//! folder of its own, resuming it, evaluating its checkpoints, and what a
//! finished or stopped run reports. `aec train`, `aec resume`, `aec eval`,
//! the grid worker and the Python package all go through these functions.

use std::path::{Path, PathBuf};

use aec_core::config::{self, Source};
use aec_train::{Outcome, TrainOptions};
use anyhow::Context;

/// How a training session runs: from a terminal, a grid worker or Python.
#[derive(Clone, Copy, Debug)]
pub struct Session {
    /// No progress output.
    pub quiet: bool,
    /// Checkpoint and stop after this many steps.
    pub pause_at: Option<u64>,
}

/// Where a run's config comes from.
#[derive(Clone, Copy, Debug)]
pub enum ConfigSource<'a> {
    /// The embedded default ([`crate::DEFAULT_CONFIG`]).
    Default,
    /// A YAML file; its name (`aecsac` of `aecsac.yaml`) starts default run names.
    File(&'a Path),
    /// YAML text, from the Python binding's dicts: `name` is used in
    /// messages, `preset` starts default run names.
    Text {
        /// What messages call it.
        name: &'a str,
        /// The YAML.
        text: &'a str,
        /// What default run names start with.
        preset: &'a str,
    },
}

impl ConfigSource<'_> {
    /// Loads the config and applies `overrides`.
    pub fn load(self, overrides: &[String]) -> aec_core::Result<config::RunConfig> {
        let source = match self {
            ConfigSource::Default => Source::Text {
                name: "the embedded default config",
                text: crate::DEFAULT_CONFIG,
            },
            ConfigSource::File(path) => Source::File(path),
            ConfigSource::Text { name, text, .. } => Source::Text { name, text },
        };
        config::load(source, overrides)
    }

    fn preset(self) -> String {
        match self {
            ConfigSource::Default => crate::DEFAULT_CONFIG_NAME.to_string(),
            ConfigSource::File(path) => path.file_stem().map_or_else(
                || crate::DEFAULT_CONFIG_NAME.to_string(),
                |stem| stem.to_string_lossy().into_owned(),
            ),
            ConfigSource::Text { preset, .. } => preset.to_string(),
        }
    }
}

/// Loads the config, claims the run directory (`out`, or a new
/// `runs/<preset>-<env>-<UTC time>`) and trains with the options that
/// `options` makes for it. A run that fails before writing anything leaves
/// no folder behind.
pub fn train(
    source: ConfigSource<'_>,
    overrides: &[String],
    out: Option<PathBuf>,
    options: impl FnOnce(&Path) -> TrainOptions,
) -> anyhow::Result<(PathBuf, Outcome)> {
    train_warning_with(source, overrides, out, options, |warning| {
        eprintln!("warning: {warning}")
    })
}

/// [`train`], with the config's warnings ([`aec_core::config::RunConfig::warnings`])
/// given to `warn` before the run starts instead of printed (the Python
/// package raises them as Python warnings).
pub fn train_warning_with(
    source: ConfigSource<'_>,
    overrides: &[String],
    out: Option<PathBuf>,
    options: impl FnOnce(&Path) -> TrainOptions,
    mut warn: impl FnMut(&str),
) -> anyhow::Result<(PathBuf, Outcome)> {
    let run_config = source.load(overrides)?;
    for warning in run_config.warnings() {
        warn(&warning);
    }
    let (run_dir, claimed) = match out {
        Some(dir) => (dir, false),
        None => (
            aec_train::run_dir::claim(&default_run_name(&source.preset(), &run_config)?)?,
            true,
        ),
    };
    let outcome = aec_train::train(&run_config, &options(&run_dir));
    if outcome.is_err() && claimed {
        let _ = std::fs::remove_dir(&run_dir);
    }
    let outcome = outcome.with_context(|| format!("training run {}", run_dir.display()))?;
    Ok((run_dir, outcome))
}

/// Continues the run in `options.run_dir` from its newest valid checkpoint.
pub fn resume(options: TrainOptions, overrides: &[String]) -> anyhow::Result<Outcome> {
    aec_train::resume(&options, overrides)
        .with_context(|| format!("resuming run {}", options.run_dir.display()))
}

/// Evaluates a checkpoint of `run_dir`.
pub fn evaluate(
    run_dir: &Path,
    request: aec_train::EvalRequest,
) -> anyhow::Result<aec_train::CheckpointEvaluation> {
    aec_train::evaluate_checkpoint(run_dir, request)
        .with_context(|| format!("evaluating run {}", run_dir.display()))
}

/// The options of a run in `run_dir` trained from a terminal or a worker:
/// SIGINT and SIGTERM stop it with a checkpoint.
pub fn options(run_dir: &Path, session: Session) -> TrainOptions {
    TrainOptions {
        run_dir: run_dir.to_path_buf(),
        progress: !session.quiet,
        stop: Some(aec_train::stop_on_signals()),
        pause_at: session.pause_at,
        observer: None,
        profile: None,
        tracking: aec_train::TrackingDefaults::default(),
    }
}

/// What `aec train` and `aec resume` print: the summary of a finished run,
/// the step and checkpoint of a stopped one.
pub fn outcome_json(outcome: &Outcome) -> serde_json::Value {
    match outcome {
        Outcome::Finished(summary) => serde_json::to_value(summary).expect("summaries serialise"),
        Outcome::Stopped { step, checkpoint } => serde_json::json!({
            "stopped_at_step": step,
            "checkpoint": checkpoint,
        }),
    }
}

/// `runs/<preset>-<env>-<UTC time>`: the preset (the config file's name,
/// `aecsac` for the embedded default) says which algorithm ran.
fn default_run_name(preset: &str, config: &aec_core::config::RunConfig) -> anyhow::Result<PathBuf> {
    let tree: serde_yaml_ng::Value = serde_yaml_ng::to_value(config)?;
    let env = tree["env"]["type"].as_str().unwrap_or("env");
    Ok(PathBuf::from("runs").join(format!("{preset}-{env}-{}", utc_stamp())))
}

/// `YYYYmmdd-HHMMSS` in UTC, from the civil-from-days algorithm.
fn utc_stamp() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs() as i64)
        .unwrap_or(0);
    let (days, rem) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let (y, m, d) = civil_from_days(days);
    format!(
        "{y:04}{m:02}{d:02}-{:02}{:02}{:02}",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

/// Days since 1970-01-01 → (year, month, day), proleptic Gregorian.
fn civil_from_days(z: i64) -> (i64, i64, i64) {
    let z = z + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    (y, m, d)
}

#[cfg(test)]
mod tests {
    use super::civil_from_days;

    #[test]
    fn civil_dates_match_known_days() {
        assert_eq!(civil_from_days(0), (1970, 1, 1));
        assert_eq!(civil_from_days(11_016), (2000, 2, 29));
        assert_eq!(civil_from_days(20_801), (2026, 12, 14));
    }
}
