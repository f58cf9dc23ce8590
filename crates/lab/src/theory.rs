//! Theorem 1's Monte-Carlo check ([`aec_plugin_aec::theory`]) with its
//! set-up checked first, as `aec theory` and `aec.theory()` run it.

use aec_plugin_aec::theory::{self, TheoryReport, TheorySetup};
use anyhow::ensure;

/// Refuses a set-up outside the theorem's range, naming the field (`n`,
/// `m`, `tau`, `gamma`, `samples`; the CLI's flags carry the same names).
pub fn check(setup: &TheorySetup) -> anyhow::Result<()> {
    ensure!(setup.n >= 1, "n must be at least 1, got {}", setup.n);
    ensure!(setup.m >= 1, "m must be at least 1, got {}", setup.m);
    ensure!(setup.tau > 0.0, "tau must be positive, got {}", setup.tau);
    ensure!(
        (0.0..1.0).contains(&setup.gamma),
        "gamma must be in [0, 1), got {}",
        setup.gamma
    );
    ensure!(
        setup.samples >= 2,
        "samples must be at least 2, got {}",
        setup.samples
    );
    Ok(())
}

/// Checks `setup`, then runs it.
pub fn run(setup: &TheorySetup) -> anyhow::Result<TheoryReport> {
    check(setup)?;
    Ok(theory::run(setup))
}
