//! `aec theory`: the Monte-Carlo check of Theorem 1, printed as JSON.

use aec_plugin_aec::theory::{run as run_theory, TheorySetup};
use anyhow::ensure;

/// Validates the setup, runs it, and prints the report.
pub fn run(setup: &TheorySetup) -> anyhow::Result<()> {
    check(setup)?;
    let report = run_theory(setup);
    out!("{}", serde_json::to_string_pretty(&report)?);
    Ok(())
}

/// Refuses a setup outside the theorem's range, naming the flag.
pub fn check(setup: &TheorySetup) -> anyhow::Result<()> {
    ensure!(setup.n >= 1, "--n must be at least 1, got {}", setup.n);
    ensure!(setup.m >= 1, "--m must be at least 1, got {}", setup.m);
    ensure!(setup.tau > 0.0, "--tau must be positive, got {}", setup.tau);
    ensure!(
        (0.0..1.0).contains(&setup.gamma),
        "--gamma must be in [0, 1), got {}",
        setup.gamma
    );
    ensure!(
        setup.samples >= 2,
        "--samples must be at least 2, got {}",
        setup.samples
    );
    Ok(())
}
