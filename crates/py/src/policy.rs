//! A run's policy from Python: exported to ONNX and TorchScript, and its
//! own deterministic actions for checking an export against.

use std::path::PathBuf;

use aec_lab::policy_export::{self, ExportRequest, Format, Policy};
use pyo3::prelude::*;

use crate::errors::{raise, ErrorClass};

/// Exports a checkpoint's policy; `files` are `(format, path)` with format
/// `onnx`, `torchscript` or `auto` (from the extension). Returns
/// `aec export`'s JSON.
#[pyfunction]
#[pyo3(signature = (run_dir, files, checkpoint, gaussian))]
pub(crate) fn export_policy(
    py: Python<'_>,
    run_dir: PathBuf,
    files: Vec<(String, PathBuf)>,
    checkpoint: Option<u64>,
    gaussian: bool,
) -> PyResult<String> {
    let mut formatted = Vec::new();
    for (format, path) in files {
        let format = match format.as_str() {
            "onnx" => Format::Onnx,
            "torchscript" => Format::TorchScript,
            _ => Format::of_path(&path).map_err(|e| raise(py, &e, Some(ErrorClass::Config)))?,
        };
        formatted.push((format, path));
    }
    let request = ExportRequest {
        checkpoint,
        files: formatted,
        gaussian,
    };
    match py.detach(|| policy_export::export_policy(&run_dir, &request)) {
        Ok(report) => Ok(serde_json::to_string(&report).expect("reports serialise")),
        Err(e) => Err(raise(py, &e, None)),
    }
}

/// The deterministic actions of a checkpoint's agent for `observations`
/// (rows), and the observations its policy visits when `observations` is
/// `None` and `rows` is given.
#[pyfunction]
#[pyo3(signature = (run_dir, checkpoint, observations, rows))]
pub(crate) fn policy_numbers(
    py: Python<'_>,
    run_dir: PathBuf,
    checkpoint: Option<u64>,
    observations: Option<Vec<Vec<f32>>>,
    rows: Option<usize>,
) -> PyResult<Vec<Vec<f32>>> {
    let result = py.detach(|| -> anyhow::Result<Vec<Vec<f32>>> {
        let mut policy = Policy::load(&run_dir, checkpoint)?;
        let width = policy.obs_dim();
        match (observations, rows) {
            (Some(obs), _) => {
                if let Some(row) = obs.iter().find(|r| r.len() != width) {
                    anyhow::bail!(
                        "an observation has {} numbers; this run's have {width}",
                        row.len()
                    );
                }
                let flat: Vec<f32> = obs.concat();
                let actions = policy.actions(&flat)?;
                let act_dim = actions.len() / obs.len().max(1);
                Ok(actions
                    .chunks(act_dim.max(1))
                    .map(<[f32]>::to_vec)
                    .collect())
            }
            (None, Some(rows)) => Ok(policy
                .observations(rows)?
                .chunks(width)
                .map(<[f32]>::to_vec)
                .collect()),
            (None, None) => anyhow::bail!("give observations or a number of rows"),
        }
    });
    result.map_err(|e| raise(py, &e, None))
}
