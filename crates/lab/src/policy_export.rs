//! `aec export`: a checkpoint's deterministic actor (and, on request, its
//! Gaussian head) written as an ONNX model and a TorchScript module, and
//! the agent's own actions for checking them.

use std::path::{Path, PathBuf};

use aec_export::Heads;
use aec_train::RestoredPolicy;
use anyhow::{bail, Context, Result};
use serde::Serialize;

/// The formats `aec export` writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// An ONNX model (`.onnx`).
    Onnx,
    /// A TorchScript module (`.pt`, `.ts`).
    TorchScript,
}

impl Format {
    /// The format a file's extension names: `.onnx`, `.pt` or `.ts`.
    pub fn of_path(path: &Path) -> Result<Format> {
        match path.extension().and_then(|e| e.to_str()) {
            Some("onnx") => Ok(Format::Onnx),
            Some("pt" | "ts") => Ok(Format::TorchScript),
            other => bail!(
                "{}: unknown export format {}; expected a file ending in .onnx (ONNX) or .pt or .ts (TorchScript)",
                path.display(),
                other.map_or("(no extension)".to_string(), |e| format!("`.{e}`"))
            ),
        }
    }
}

/// What to export.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ExportRequest {
    /// The checkpoint of this step (default: the newest that verifies).
    pub checkpoint: Option<u64>,
    /// The files to write, each with its format.
    pub files: Vec<(Format, PathBuf)>,
    /// Also output the stochastic head's `mean` and `log_std`.
    pub gaussian: bool,
}

/// One tensor of an exported policy's interface.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Port {
    /// Its name in the graph.
    pub name: &'static str,
    /// Its shape, `("batch", width)`: the batch is symbolic.
    pub shape: (&'static str, usize),
}

/// A file written, and its format.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Written {
    /// The format.
    pub format: Format,
    /// The file.
    pub path: PathBuf,
}

/// What `aec export` wrote.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ExportReport {
    /// The checkpoint exported.
    pub checkpoint: PathBuf,
    /// Its step.
    pub step: u64,
    /// The files written, with their formats.
    pub files: Vec<Written>,
    /// The input, `obs`.
    pub inputs: Vec<Port>,
    /// The outputs: `action`, and with the Gaussian head `mean` and `log_std`.
    pub outputs: Vec<Port>,
    /// The action space's bounds, which `action` respects.
    pub action_low: Vec<f32>,
    /// The upper bounds.
    pub action_high: Vec<f32>,
    /// What the user should know: a bf16 run's actor is exported with its
    /// fp32 weights, so its actions differ from the toolkit's by bf16's
    /// rounding.
    pub warnings: Vec<String>,
}

/// Exports the policy of a checkpoint of `run_dir`.
pub fn export_policy(run_dir: &Path, request: &ExportRequest) -> Result<ExportReport> {
    if request.files.is_empty() {
        bail!("nothing to export: name an ONNX file, a TorchScript file, or both");
    }
    let restored = RestoredPolicy::load(run_dir, request.checkpoint)
        .with_context(|| format!("loading run {}", run_dir.display()))?;
    let graph = restored.graph()?;
    if request.gaussian && graph.gaussian.is_none() {
        bail!(
            "this run's policy is deterministic (a TD3 actor has no Gaussian head): export it without the Gaussian head"
        );
    }
    let heads = Heads {
        gaussian: request.gaussian,
    };
    let doc = format!(
        "policy of {} at step {} ({}), exported by aec {}",
        run_dir.display(),
        restored.step,
        restored.checkpoint.display(),
        env!("CARGO_PKG_VERSION")
    );
    for (format, path) in &request.files {
        match format {
            Format::Onnx => aec_export::onnx::write(&graph, heads, &doc, path),
            Format::TorchScript => aec_export::torchscript::write(&graph, heads, path),
        }
        .with_context(|| format!("writing {}", path.display()))?;
    }
    let port = |name, width: usize| Port {
        name,
        shape: ("batch", width),
    };
    Ok(ExportReport {
        checkpoint: restored.checkpoint.clone(),
        step: restored.step,
        files: request
            .files
            .iter()
            .map(|(format, path)| Written {
                format: *format,
                path: path.clone(),
            })
            .collect(),
        inputs: vec![port("obs", graph.obs_dim)],
        outputs: aec_export::output_names(heads)
            .into_iter()
            .map(|name| port(name, graph.act_dim))
            .collect(),
        action_low: graph.action_low,
        action_high: graph.action_high,
        warnings: restored.warnings(),
    })
}

/// A checkpoint's policy, restored to answer for its actions.
#[derive(Debug)]
pub struct Policy {
    restored: RestoredPolicy,
}

impl Policy {
    /// The policy of a checkpoint of `run_dir` (default: the newest).
    pub fn load(run_dir: &Path, checkpoint: Option<u64>) -> Result<Policy> {
        Ok(Policy {
            restored: RestoredPolicy::load(run_dir, checkpoint)
                .with_context(|| format!("loading run {}", run_dir.display()))?,
        })
    }

    /// The observation width.
    pub fn obs_dim(&self) -> usize {
        self.restored.obs_dim()
    }

    /// The step of the checkpoint.
    pub fn step(&self) -> u64 {
        self.restored.step
    }

    /// The agent's deterministic actions for `obs`, rows of `obs_dim`.
    pub fn actions(&mut self, obs: &[f32]) -> Result<Vec<f32>> {
        Ok(self.restored.actions(obs)?)
    }

    /// `rows` observations the deterministic policy visits on the run's
    /// evaluation env.
    pub fn observations(&mut self, rows: usize) -> Result<Vec<f32>> {
        Ok(self.restored.observations(rows)?)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn formats_follow_the_extension_and_an_unknown_one_is_named() {
        assert_eq!(Format::of_path(Path::new("p.onnx")).unwrap(), Format::Onnx);
        assert_eq!(
            Format::of_path(Path::new("p.pt")).unwrap(),
            Format::TorchScript
        );
        let err = Format::of_path(Path::new("p.tflite"))
            .unwrap_err()
            .to_string();
        assert!(err.contains("`.tflite`") && err.contains(".onnx"), "{err}");
    }
}
