//! `aec table GRID_DIR… [--format md|csv|json] [--iqm] [--metric NAME]…
//! [--out FILE]`.

use std::path::{Path, PathBuf};

use crate::experiments::curves;
use crate::experiments::table;

/// Output formats.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    #[value(name = "md")]
    Markdown,
    Csv,
    Json,
}

/// Tabulates the runs under `inputs`.
pub fn run(
    inputs: &[PathBuf],
    selection: &curves::Selection,
    format: Option<Format>,
    options: &table::Options,
    out: Option<&Path>,
) -> anyhow::Result<()> {
    let format = match (
        format,
        out.and_then(|p| p.extension()).and_then(|e| e.to_str()),
    ) {
        (Some(format), _) => format,
        (None, Some("csv")) => Format::Csv,
        (None, Some("json")) => Format::Json,
        (None, _) => Format::Markdown,
    };
    let runs = selection.apply(curves::discover(inputs)?)?;
    let table = table::build(&runs, options)?;
    let missing = table.cells.iter().map(|c| c.runs - c.seeds).sum::<usize>();
    if missing > 0 {
        match options.at_step {
            None => eprintln!("note: {missing} run(s) have no summary.json yet and are left out"),
            Some(step) => eprintln!(
                "note: {missing} run(s) have no evaluation at step {step} and are left out"
            ),
        }
    }
    let text = match format {
        Format::Markdown => table.markdown(),
        Format::Csv => table.csv(),
        Format::Json => format!("{}\n", serde_json::to_string_pretty(&table)?),
    };
    match out {
        Some(path) => {
            if let Some(parent) = path.parent().filter(|p| !p.as_os_str().is_empty()) {
                std::fs::create_dir_all(parent)?;
            }
            std::fs::write(path, text)?;
            eprintln!("wrote {}", path.display());
        }
        None => out!("{}", text.trim_end()),
    }
    Ok(())
}
