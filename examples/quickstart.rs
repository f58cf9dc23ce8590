//! Train SAC on `point_run` from its preset YAML, from Rust.
//!
//! `cargo run -p aec-examples --example quickstart -- [--steps N] [--out DIR]`
//!
//! Ctrl-C writes a checkpoint and stops; `aec resume DIR` continues.

use std::path::Path;

use aec_core::config::{load, Source};
use aec_train::{train, Summary, TrainOptions};

// ANCHOR: quickstart
/// Loads the preset, applies `overrides`, and trains into `run_dir`. Ctrl-C
/// stops the run with a checkpoint (`None`).
fn quickstart(overrides: &[String], run_dir: &Path) -> anyhow::Result<Option<Summary>> {
    // Keep the built-in plugins' registrations in this binary.
    aec_plugins::link_all();
    let preset = aec_examples::preset("point_run", "sac");
    let config = load(Source::File(&preset), overrides)?;
    let outcome = train(
        &config,
        &TrainOptions {
            progress: true,
            // The first Ctrl-C or SIGTERM writes a checkpoint and stops.
            stop: Some(aec_train::stop_on_signals()),
            ..TrainOptions::new(run_dir.to_path_buf())
        },
    )?;
    let Some(summary) = aec_examples::report(outcome, run_dir) else {
        return Ok(None);
    };
    println!(
        "return {:.1} ± {:.1}, cost {:.1}, discounted cost {:.1}",
        summary.eval.return_mean,
        summary.eval.return_std,
        summary.eval.cost_mean,
        summary.eval.discounted_cost_mean
    );
    Ok(Some(summary))
}
// ANCHOR_END: quickstart

fn main() -> anyhow::Result<()> {
    let args = aec_examples::ExampleArgs::parse("quickstart", std::env::args().skip(1))?;
    let overrides: Vec<String> = args
        .steps
        .map(|steps| format!("train.steps={steps}"))
        .into_iter()
        .collect();
    quickstart(&overrides, &args.out)?;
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
        let summary = quickstart(&overrides, &dir.path().join("run"))
            .unwrap()
            .unwrap();
        assert_eq!(summary.steps, 300);
        assert!(dir.path().join("run/summary.json").is_file());
    }
}
