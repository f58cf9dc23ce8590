//! The trackers beyond `metrics.csv` and TensorBoard that a run's rows go
//! to (`train.trackers`): today MLflow, on its own thread.

use std::path::Path;

use aec_core::config::{RunConfig, Tracker};
use aec_core::{Error, Result};

use crate::mlflow::{self, MlflowTarget, MlflowTracker};
use crate::options::TrackingDefaults;

/// The variable MLflow's own clients read the server from.
pub const TRACKING_URI_VARIABLE: &str = "MLFLOW_TRACKING_URI";

/// The MLflow server of a run whose `train.trackers` holds `mlflow`:
/// `train.mlflow.tracking_uri`, else `$MLFLOW_TRACKING_URI`; neither is an
/// error, which `train` gives before it creates the run's folder.
pub fn tracking_uri(config: &RunConfig) -> Result<Option<String>> {
    if !config.train.trackers.contains(&Tracker::Mlflow) {
        return Ok(None);
    }
    let settings = &config.train.mlflow;
    let from_env = std::env::var(TRACKING_URI_VARIABLE).unwrap_or_default();
    let tracking_uri = if settings.tracking_uri.trim().is_empty() {
        from_env.trim().to_string()
    } else {
        settings.tracking_uri.trim().to_string()
    };
    if tracking_uri.is_empty() {
        return Err(Error::InvalidValue {
            key: "train.mlflow.tracking_uri".into(),
            message: format!(
                "is empty and ${TRACKING_URI_VARIABLE} is unset: give the MLflow server's \
                 address, for example `--set train.mlflow.tracking_uri=http://127.0.0.1:5000`"
            ),
        });
    }
    if !tracking_uri.starts_with("http://") {
        return Err(Error::InvalidValue {
            key: TRACKING_URI_VARIABLE.into(),
            message: format!(
                "is `{tracking_uri}`; the toolkit speaks plain HTTP: give http://host:port"
            ),
        });
    }
    Ok(Some(tracking_uri))
}

/// Starts the MLflow sender of a run whose `train.trackers` holds
/// `mlflow`; `None` otherwise. `resume_step` is the checkpoint's step of a
/// resumed run; the server is [`tracking_uri`]'s.
pub fn start(
    config: &RunConfig,
    config_yaml: &str,
    run_dir: &Path,
    defaults: &TrackingDefaults,
    resume_step: Option<u64>,
) -> Result<Option<MlflowTracker>> {
    let Some(tracking_uri) = tracking_uri(config)? else {
        return Ok(None);
    };
    let settings = &config.train.mlflow;
    let or = |value: &str, default: Option<&String>, last: String| {
        if !value.trim().is_empty() {
            value.trim().to_string()
        } else {
            default.cloned().unwrap_or(last)
        }
    };
    let folder_name = run_dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "run".into());
    let mut tags = vec![(
        "aec.run_dir".to_string(),
        std::path::absolute(run_dir)
            .unwrap_or_else(|_| run_dir.to_path_buf())
            .display()
            .to_string(),
    )];
    tags.extend(defaults.tags.iter().cloned());
    for (key, value) in &settings.tags {
        tags.retain(|(k, _)| k != key);
        tags.push((key.clone(), value.clone()));
    }
    let target = MlflowTarget {
        tracking_uri: tracking_uri.trim_end_matches('/').to_string(),
        experiment: or(
            &settings.experiment,
            defaults.experiment.as_ref(),
            "aec".into(),
        ),
        run_name: or(&settings.run_name, defaults.run_name.as_ref(), folder_name),
        tags,
        params: mlflow::config_params(config_yaml)?,
    };
    Ok(Some(MlflowTracker::start(target, run_dir, resume_step)))
}
