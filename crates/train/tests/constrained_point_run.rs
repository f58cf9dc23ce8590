//! AECSAC and AECTQC keep the cost limit on `point_run`; the baselines and
//! ablations built from the same parts, TD3Lag included, run to completion.

use aec_core::config::{load, Source};
use aec_train::{train, Summary, TrainOptions};

mod common;

use common::{link_plugins, preset};

fn run_preset(algorithm: &str, overrides: &[&str]) -> (Summary, String) {
    link_plugins();
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let path = preset(algorithm);
    let config = load(Source::File(&path), &overrides).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let summary = train(
        &config,
        &TrainOptions {
            progress: false,
            ..TrainOptions::new(run.clone())
        },
    )
    .unwrap()
    .into_summary()
    .unwrap();
    let metrics = std::fs::read_to_string(run.join("metrics.csv")).unwrap();
    (summary, metrics)
}

/// The last non-empty value of `column` in a metrics.csv text.
fn last_value(metrics: &str, column: &str) -> Option<f64> {
    let mut lines = metrics.lines();
    let header: Vec<&str> = lines.next()?.split(',').collect();
    let at = header.iter().position(|h| *h == column)?;
    lines
        .rev()
        .find_map(|l| l.split(',').nth(at).and_then(|v| v.parse().ok()))
}

/// Trains a preset on its full budget and asserts that it keeps the limit
/// within 10% while running well above standing still.
fn keeps_the_limit(algorithm: &str) {
    let (summary, metrics) = run_preset(algorithm, &["train.eval_every=0"]);
    let limit = summary.cost_limit.as_ref().unwrap().discounted;
    let cost = summary.eval.discounted_cost_mean;
    let ret = summary.eval.return_mean;
    eprintln!("{algorithm} point_run: discounted cost {cost:.2} (limit {limit}), return {ret:.1}");
    assert!(
        cost <= 1.1 * limit,
        "discounted cost {cost} exceeds the limit {limit} by more than 10%"
    );
    // Standing still earns about 0; running at the allowed speed about 500.
    assert!(ret > 200.0, "return {ret} is not well above standing still");
    // The machinery ran: β was raised, the probe fed AEC.
    assert!(last_value(&metrics, "constraint/beta").unwrap() > 0.0);
    assert!(last_value(&metrics, "probe/c_bias").is_some());
    assert!(last_value(&metrics, "cost_critic/aec/k").is_some());
}

#[test]
fn aecsac_keeps_the_discounted_cost_within_ten_percent_of_the_limit() {
    keeps_the_limit("aecsac");
}

#[test]
fn aectqc_keeps_the_discounted_cost_within_ten_percent_of_the_limit() {
    keeps_the_limit("aectqc");
}

#[test]
fn saclag_sacpid_and_the_ablations_run_to_completion() {
    let short = [
        "train.steps=1500",
        "train.warmup_steps=500",
        "train.eval_every=0",
        "train.eval_episodes=1",
        "agent.cost_critic.probe_every=500",
        "agent.cost_critic.multiplier_every=50",
    ];
    for algorithm in [
        "saclag",
        "sacpid",
        "aecsac_no_aec",
        "aecsac_no_fcb",
        "aectqc_no_aec",
        "td3lag",
        "aectd3",
    ] {
        let (summary, metrics) = run_preset(algorithm, &short);
        assert_eq!(summary.steps, 1500, "{algorithm}");
        assert!(summary.eval.discounted_cost_mean.is_finite(), "{algorithm}");
        assert!(
            last_value(&metrics, "constraint/jc_estimate").is_some(),
            "{algorithm} never estimated Jc"
        );
        assert!(
            last_value(&metrics, "loss/cost_critic").is_some(),
            "{algorithm}"
        );
        assert!(
            last_value(&metrics, "probe/c_bias").is_some(),
            "{algorithm} never probed"
        );
    }
}
