//! `aec export`: a run's policy as an ONNX model or a TorchScript module.

use std::path::PathBuf;

use aec_lab::policy_export::{self, ExportRequest, Format};

/// `aec export`.
#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// The run directory.
    pub run_dir: PathBuf,
    /// The checkpoint of this step instead of the newest.
    #[arg(long, value_name = "STEP")]
    pub checkpoint: Option<u64>,
    /// Write an ONNX model (opset 13) here.
    #[arg(long, value_name = "FILE")]
    pub onnx: Option<PathBuf>,
    /// Write a TorchScript module here (for torch.jit.load).
    #[arg(long, value_name = "FILE")]
    pub torchscript: Option<PathBuf>,
    /// Write here, in the format its extension names: .onnx, .pt or .ts.
    #[arg(long, value_name = "FILE")]
    pub to: Vec<PathBuf>,
    /// Also output the stochastic head: the Gaussian's `mean` and `log_std`.
    #[arg(long)]
    pub gaussian: bool,
}

/// Exports and prints what was written, its inputs and outputs, as JSON.
pub fn export(args: ExportArgs) -> anyhow::Result<()> {
    let mut files = Vec::new();
    files.extend(args.onnx.map(|p| (Format::Onnx, p)));
    files.extend(args.torchscript.map(|p| (Format::TorchScript, p)));
    for path in args.to {
        files.push((Format::of_path(&path)?, path));
    }
    let report = policy_export::export_policy(
        &args.run_dir,
        &ExportRequest {
            checkpoint: args.checkpoint,
            files,
            gaussian: args.gaussian,
        },
    )?;
    for warning in &report.warnings {
        eprintln!("warning: {warning}");
    }
    out!("{}", serde_json::to_string_pretty(&report)?);
    Ok(())
}
