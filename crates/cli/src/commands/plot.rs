//! `aec plot DIR… [--out FILE.png|svg] [--metrics …]`.

use std::path::PathBuf;

use crate::experiments::{curves, plot};

/// Draws the runs under `inputs`.
pub fn run(
    inputs: &[PathBuf],
    selection: &curves::Selection,
    request: &plot::PlotRequest,
) -> anyhow::Result<()> {
    let runs = selection.apply(curves::discover(inputs)?)?;
    let data = plot::draw(&runs, request)?;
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
