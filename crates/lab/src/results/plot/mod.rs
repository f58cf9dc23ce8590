//! `aec plot`: learning curves of runs, mean ± std bands over seeds, one
//! line per algorithm, one column of panels per task, one row per metric,
//! and a dashed line at the limit on the cost panel.
//!
//! | file | job |
//! |---|---|
//! | [`panels`] | the data: series per task, metric and variant, smoothed |
//! | [`figure`] | the file format: PNG or SVG carrying the data's hash |
//! | `render` | drawing with plotters (the `plot` feature) |

pub mod figure;
pub mod panels;
#[cfg(feature = "plot")]
mod render;

use std::path::PathBuf;

pub use figure::{read_figure, DATA_KEY};
#[cfg(feature = "plot")]
pub use render::FONT_CANDIDATES;

#[cfg(feature = "plot")]
use crate::results::runs::RunRef;

/// What `aec plot` draws.
#[derive(Clone, Debug)]
pub struct PlotRequest {
    /// The image: `.png` or `.svg`.
    pub out: PathBuf,
    /// Columns beyond the return and cost panels (`constraint/beta`, …).
    pub metrics: Vec<String>,
    /// Moving average over this many points of each run (1: none).
    pub smooth: usize,
    /// Pixels (PNG) or SVG units.
    pub size: Option<(u32, u32)>,
    /// Whose evaluation columns: the stochastic policy's by default.
    pub policy: aec_train::Policy,
    /// A TrueType font instead of the system's DejaVu Sans.
    pub font: Option<PathBuf>,
}

/// Draws `runs` into `request.out` (`.png` or `.svg`); returns the hash of
/// the data drawn, which the image carries too ([`read_figure`]).
#[cfg(feature = "plot")]
pub fn draw(runs: &[RunRef], request: &PlotRequest) -> anyhow::Result<String> {
    render::register_font(request.font.as_deref())?;
    let (panels, variants) = panels::build(runs, request)?;
    let tasks = panels.len();
    let rows = panels.first().map_or(0, Vec::len);
    let size = request
        .size
        .unwrap_or((460 * tasks as u32 + 40, 300 * rows as u32 + 80));
    let svg = match request.out.extension().and_then(|e| e.to_str()) {
        Some("svg") => true,
        Some("png") => false,
        other => anyhow::bail!(
            "out {}: the extension {} is not png or svg",
            request.out.display(),
            other.map_or("(none)".to_string(), |e| format!("`{e}`"))
        ),
    };
    if let Some(parent) = request.out.parent().filter(|p| !p.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)?;
    }
    let data = figure::data_hash(&panels);
    render::write(&request.out, svg, size, &panels, &variants, &data)?;
    Ok(data)
}
