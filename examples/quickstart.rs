//! Train SAC on `point_run` from its preset YAML, from Rust.
//!
//! `cargo run --release -p aec-examples --example quickstart`

use std::path::Path;

use aec_core::config::{load, Source};
use aec_train::{train, Summary, TrainOptions};

// ANCHOR: quickstart
/// Loads the preset, applies `overrides`, and trains into `run_dir`.
fn quickstart(overrides: &[String], run_dir: &Path) -> anyhow::Result<Summary> {
    // Keep the built-in plugins' registrations in this binary.
    aec_plugins::link_all();
    let preset = aec_examples::preset("point_run", "sac");
    let config = load(Source::File(&preset), overrides)?;
    let summary = train(
        &config,
        &TrainOptions {
            progress: true,
            ..TrainOptions::new(run_dir.to_path_buf())
        },
    )?
    .into_summary()?;
    println!(
        "return {:.1} ± {:.1}, cost {:.1}, discounted cost {:.1}",
        summary.eval.return_mean,
        summary.eval.return_std,
        summary.eval.cost_mean,
        summary.eval.discounted_cost_mean
    );
    Ok(summary)
}
// ANCHOR_END: quickstart

fn main() -> anyhow::Result<()> {
    quickstart(&[], Path::new("runs/quickstart"))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_quickstart_runs_and_writes_a_summary() {
        let dir = tempfile::tempdir().unwrap();
        let overrides: Vec<String> = [
            "train.steps=300",
            "train.warmup_steps=200",
            "train.eval_episodes=1",
            "agent.batch_size=16",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        let summary = quickstart(&overrides, &dir.path().join("run")).unwrap();
        assert_eq!(summary.steps, 300);
        assert!(dir.path().join("run/summary.json").is_file());
    }
}
