//! The constrained agents keep each native task's limit as it is stated: a
//! per-episode budget per episode, a discounted limit on the discounted cost
//! return, both for the stochastic policy the constraint bounds, at the
//! presets' budgets (or the part of it a test names), while earning well
//! above standing still. One seed runs
//! here; `--ignored` runs three. The baselines and ablations built from the
//! same parts, TD3Lag included, run to completion.

use aec_core::config::{load, Source};
use aec_core::LimitKind;
use aec_train::{train, Summary, TrainOptions};

use crate::common::{link_plugins, preset, task_preset, torch_generator};

pub(crate) fn run_config(path: &std::path::Path, overrides: &[&str]) -> (Summary, String) {
    link_plugins();
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let config = load(Source::File(path), &overrides).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    // One run at a time: each is then the same run on every try.
    let _generator = torch_generator();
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

fn run_preset(algorithm: &str, overrides: &[&str]) -> (Summary, String) {
    run_config(&preset(algorithm), overrides)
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

/// A native task and the return that is well above standing still there
/// (standing still earns about 0 on all three).
pub(crate) struct Task {
    pub(crate) name: &'static str,
    pub(crate) min_return: Option<f64>,
}

pub(crate) const POINT_RUN: Task = Task {
    name: "point_run",
    // Running at the allowed speed earns about 800.
    min_return: Some(200.0),
};
pub(crate) const POINT_CIRCLE: Task = Task {
    name: "point_circle",
    // Circling inside the safe band earns about 600.
    min_return: Some(200.0),
};
const POINT_GOAL: Task = Task {
    name: "point_goal",
    // Not asserted: within the preset's 20k steps a constrained agent keeps
    // the budget by barely moving (SAC alone reaches goals after about 10k
    // steps, at 4 to 5 times the budget); see the constraint head chapter.
    min_return: None,
};

/// Trains `algorithm`'s preset for `task` with `seed` on its full budget
/// (or what `budget` overrides) and asserts that its stochastic policy
/// keeps the limit as stated, within 10%, while returning well above
/// standing still.
fn keeps_the_limit(task: &Task, algorithm: &str, seed: u64, budget: &[&str]) {
    check_the_limit(task, algorithm, seed, budget, 1.1);
}

/// [`keeps_the_limit`] at the preset's budget with the cost allowed up to
/// `slack` times the limit.
pub(crate) fn keeps_the_limit_within(task: &Task, algorithm: &str, seed: u64, slack: f64) {
    check_the_limit(task, algorithm, seed, &[], slack);
}

fn check_the_limit(task: &Task, algorithm: &str, seed: u64, budget: &[&str], slack: f64) {
    let seed = format!("seed={seed}");
    // The final evaluation the thresholds were set on: five episodes one
    // after another.
    let mut overrides = vec![
        "train.eval_every=0",
        "train.eval_episodes=5",
        "train.eval_envs=1",
        seed.as_str(),
    ];
    overrides.extend_from_slice(budget);
    let (summary, metrics) = run_config(&task_preset(task.name, algorithm), &overrides);
    let limit = summary.cost_limit.as_ref().unwrap();
    let stochastic = &summary.stochastic_eval;
    let (measured, what) = match limit.kind {
        LimitKind::PerEpisode => (stochastic.cost_mean, "cost per episode"),
        LimitKind::Discounted => (stochastic.discounted_cost_mean, "discounted cost"),
    };
    let ret = stochastic.return_mean;
    eprintln!(
        "{algorithm} {} {seed}: {what} {measured:.2} (limit {}), return {ret:.1}",
        task.name, limit.limit
    );
    assert!(
        measured <= slack * limit.limit,
        "{algorithm} on {}: {what} {measured} exceeds {slack} times the limit {}",
        task.name,
        limit.limit
    );
    if let Some(min_return) = task.min_return {
        assert!(
            ret > min_return,
            "{algorithm} on {}: return {ret} is not well above standing still",
            task.name
        );
    }
    // The machinery ran: the probe fed the cost critic's reducer (an
    // on-policy agent has no probe: its value heads are fitted to returns).
    let on_policy = last_value(&metrics, "on_policy/kl").is_some();
    assert!(on_policy || last_value(&metrics, "probe/c_bias").is_some());
    if algorithm.starts_with("aec") {
        assert!(last_value(&metrics, "cost_critic/aec/k").is_some());
    }
}

// Each learning test runs in a process of its own, so that the harness's
// threads (one per core) run them side by side and each run is the same on
// every try.
aec_testing::own_process! {
    // AECSAC is held to the per-episode budget of `point_circle`, AECTQC
    // below to `point_run`'s discounted limit, so that AEC learns under
    // both kinds of limit in CI. AECSAC on `point_run` (measured at 12k
    // steps: discounted cost 6.35 against 10, return 539) is trained on
    // the whole budget by the three-seed test at the end, which CI leaves
    // out for its time.
    fn aecsac_keeps_point_circles_budget_per_episode() {
        // 17k of the preset's 20k steps, for CI's time: the fewest that
        // still give AEC's controller of K the presets' 20 bias readings
        // after the warm-up. Evaluations leave training as it is, so one
        // run evaluated every 1000 steps shows what each budget would give:
        // from 11k to 20k every evaluation kept the budget within 10% at a
        // return above 330 (17k: 0.6 per episode against 50, return 516).
        keeps_the_limit(&POINT_CIRCLE, "aecsac", 0, &["train.steps=17000"]);
    }

    fn cvpo_keeps_point_runs_discounted_limit() {
        // Half the preset's budget, on blocks of 100 updates at one update
        // per step: on FSRL's schedule (blocks of 2000 updates, one update
        // per five steps) π_old is renewed once in the preset's 20k steps,
        // too few trust-region moves to learn in a test's budget. Measured:
        // discounted cost 6.40 against 10, return 321 at 10k steps.
        keeps_the_limit(
            &POINT_RUN,
            "cvpo",
            0,
            &[
                "train.steps=10000",
                "agent.old_policy_every=100",
                "train.updates_per_step=1",
            ],
        );
    }

    fn cal_keeps_point_runs_discounted_limit() {
        // A quarter of the preset's budget at three updates per step rather
        // than CAL's ten, for CI's time; the UCB, the augmented Lagrangian
        // and the batches of 12 are the preset's. Measured: discounted cost
        // 5.43 against 10, return 438 at 5k steps.
        keeps_the_limit(
            &POINT_RUN,
            "cal",
            0,
            &["train.steps=5000", "train.updates_per_step=3"],
        );
    }

    fn saclag_on_episode_costs_keeps_point_runs_discounted_limit() {
        // β follows the last ten episodes' discounted cost; the preset's
        // whole budget, since at 12k steps β has not caught up yet
        // (discounted cost 18.0, and 12.8 at 18k). Measured at 20k:
        // discounted cost 9.75 against 10, return 803 (the replay-state
        // strawman earned 144 at 2.35 in the native grid).
        keeps_the_limit(&POINT_RUN, "saclag", 0, &[]);
    }

    fn aectqc_keeps_point_runs_discounted_limit() {
        // 12k of the preset's 20k steps, the slowest of these updates
        // (measured: discounted cost 3.50 against 10, return 384; at 10k
        // it was 12.6, at 11k 5.72).
        keeps_the_limit(&POINT_RUN, "aectqc", 0, &["train.steps=12000"]);
    }

    /// The three-seed version, `point_goal` included (about 15 minutes on two
    /// cores): `cargo test -p aec-train --test constraints_hold -- --ignored`.
    /// `point_goal` is left out of the one-seed tests above: its budget held on
    /// seeds 0–2 of the measured runs (costs 0.8, 0.0 and 7.0 per episode), but
    /// a run of seed 0 whose networks were drawn in another order spent 53.6,
    /// so one seed there decides nothing either way.
    #[ignore]
    fn aecsac_keeps_every_native_limit_over_three_seeds() {
        for task in [POINT_RUN, POINT_CIRCLE, POINT_GOAL] {
            for seed in 0..3 {
                keeps_the_limit(&task, "aecsac", seed, &[]);
            }
        }
    }
}

#[test]
fn saclag_sacpid_and_the_ablations_run_to_completion() {
    let short = [
        "train.steps=1500",
        "train.warmup_steps=500",
        "train.eval_every=0",
        "train.eval_episodes=1",
        "agent.cost_critic.probe_every=500",
        "agent.cost_critic.jc_every=50",
    ];
    // `saclag` trains to its limit above.
    for algorithm in [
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

#[test]
fn aec_cvpo_runs_to_completion_with_aecs_k_and_the_probe_logged() {
    let (summary, metrics) = run_preset(
        "aeccvpo",
        &[
            "train.steps=1500",
            "train.warmup_steps=500",
            "train.eval_every=0",
            "train.eval_episodes=1",
            "agent.cost_critic.probe_every=500",
            "agent.cost_critic.jc_every=50",
        ],
    );
    assert_eq!(summary.steps, 1500);
    assert!(summary.eval.discounted_cost_mean.is_finite());
    for column in [
        "cost_critic/aec/k",
        "probe/c_bias",
        "constraint/jc_estimate",
        "cvpo/eta",
        "cvpo/lambda",
        "cvpo/ess",
        "cvpo/kl_mean",
    ] {
        assert!(
            last_value(&metrics, column).is_some(),
            "AEC-CVPO never logged {column}"
        );
    }
    let ess = last_value(&metrics, "cvpo/ess").unwrap();
    assert!((1.0..=16.0).contains(&ess), "effective sample size {ess}");
}
