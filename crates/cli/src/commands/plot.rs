//! `aec plot DIR… [--out FILE.png|svg] [--metrics …]`.

use std::path::PathBuf;

use aec_lab::results::plot;

use super::{PolicyArg, SelectionArgs};

/// `aec plot`.
#[derive(Debug, clap::Args)]
pub struct PlotArgs {
    /// Grid folders, run folders or folders holding runs.
    #[arg(required = true)]
    pub inputs: Vec<PathBuf>,
    /// The image (`.png` or `.svg`).
    #[arg(long, default_value = "curves.png")]
    pub out: PathBuf,
    /// More rows of panels, e.g. `--metrics cost_critic/aec/k,constraint/beta,probe/c_bias`.
    #[arg(long, value_delimiter = ',')]
    pub metrics: Vec<String>,
    /// Moving average over this many logged points of each run.
    #[arg(long, default_value_t = 1)]
    pub smooth: usize,
    /// `WIDTHxHEIGHT` (default: 460 per task by 300 per row).
    #[arg(long, value_parser = parse_size)]
    pub size: Option<(u32, u32)>,
    /// Whose evaluations: the stochastic policy's, on which the limit is
    /// judged, or the deterministic one's.
    #[arg(long, value_enum, default_value_t = PolicyArg::Stochastic)]
    pub policy: PolicyArg,
    /// A TrueType font file (default: DejaVu Sans from the system).
    #[arg(long)]
    pub font: Option<PathBuf>,
    #[command(flatten)]
    pub selection: SelectionArgs,
}

/// Draws the runs under the inputs.
pub fn run(args: PlotArgs) -> anyhow::Result<()> {
    let runs = args.selection.runs(&args.inputs)?;
    let request = plot::PlotRequest {
        out: args.out,
        metrics: args.metrics,
        smooth: args.smooth,
        size: args.size,
        policy: args.policy.into(),
        font: args.font,
    };
    let data = plot::draw(&runs, &request)?;
    eprintln!(
        "wrote {} ({} runs; data {data})",
        request.out.display(),
        runs.len()
    );
    Ok(())
}

/// `WIDTHxHEIGHT`, e.g. `1200x800`.
pub fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let (w, h) = text
        .split_once(['x', 'X'])
        .ok_or_else(|| format!("`{text}` is not WIDTHxHEIGHT, e.g. 1200x800"))?;
    let parse = |s: &str| {
        s.trim()
            .parse::<u32>()
            .ok()
            .filter(|&n| (64..=20_000).contains(&n))
            .ok_or_else(|| format!("`{s}` is not a size from 64 to 20000 pixels"))
    };
    Ok((parse(w)?, parse(h)?))
}
