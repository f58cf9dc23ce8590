//! The on-policy baselines: PPO-Lagrangian and CPO keep native limits at
//! their presets' budgets; from the `aec` binary, every algorithm trains a
//! few rollouts on a native task and reports its own metrics, and a config
//! an on-policy agent cannot honour is refused naming the key.

use std::path::Path;
use std::process::Output;

use crate::common::{aec, text};
use crate::constraints_hold::{keeps_the_limit_within, run_config, Task, POINT_RUN};

fn preset(task: &str, algorithm: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/configs")
        .join(task)
        .join(format!("{algorithm}.yaml"))
        .display()
        .to_string()
}

/// `aec train` of `task`'s `algorithm` preset in `dir/run`, with the
/// overrides `sets` (each a `KEY=VALUE`).
fn train(dir: &Path, task: &str, algorithm: &str, sets: &[&str]) -> Output {
    let mut command = aec();
    command
        .current_dir(dir)
        .args(["train", &preset(task, algorithm), "--quiet", "--out", "run"]);
    for set in sets {
        command.args(["--set", set]);
    }
    command.output().unwrap()
}

/// Four rollouts of 1024 steps over 2 envs, small networks.
const SHORT: &[&str] = &[
    "train.steps=4096",
    "train.envs=2",
    "train.eval_every=0",
    "train.eval_episodes=1",
    "train.log_every=1024",
    "train.checkpoint_every=0",
    "agent.rollout_steps=1024",
    "agent.epochs=2",
    "agent.actor.hidden=[16, 16]",
    "agent.critic.hidden=[16, 16]",
];

#[test]
fn every_on_policy_algorithm_trains_and_logs_its_own_metrics() {
    let own: &[(&str, &[&str])] = &[
        ("ppolag", &["constraint/beta"]),
        ("ppopid", &["constraint/beta"]),
        ("cpo", &["cpo/case", "cpo/step_fraction", "cpo/lambda"]),
        ("focops", &["constraint/beta"]),
        ("cup", &["cup/projection_epochs", "cup/projection_kl"]),
        ("p3o", &[]),
    ];
    for (algorithm, names) in own {
        let dir = tempfile::tempdir().unwrap();
        let out = train(dir.path(), "point_circle", algorithm, SHORT);
        assert!(out.status.success(), "{algorithm}: {}", text(&out));
        let csv = std::fs::read_to_string(dir.path().join("run/metrics.csv")).unwrap();
        let header: Vec<&str> = csv.lines().next().unwrap().split(',').collect();
        let rows: Vec<Vec<&str>> = csv
            .lines()
            .skip(1)
            .map(|l| l.split(',').collect())
            .collect();
        let values = |name: &str| -> Vec<f64> {
            let at = header.iter().position(|h| *h == name).unwrap_or_else(|| {
                panic!("{algorithm}: no column {name} in {header:?}");
            });
            rows.iter().filter_map(|r| r[at].parse().ok()).collect()
        };
        for name in [
            "on_policy/kl",
            "on_policy/epochs",
            "loss/actor",
            "constraint/jc_estimate",
        ]
        .iter()
        .chain(names.iter())
        {
            let v = values(name);
            assert!(
                !v.is_empty() && v.iter().all(|x| x.is_finite()),
                "{algorithm}: {name} = {v:?}"
            );
        }
        // Annealed: the last update's learning rate is below the first's.
        let lr = values("on_policy/lr");
        assert!(lr.last() < lr.first(), "{algorithm}: lr {lr:?}");
        // Four updates, one per rollout: the episode-cost estimate has a
        // value at each of the four rows.
        assert_eq!(values("constraint/jc_estimate").len(), 4, "{algorithm}");
        let summary: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(dir.path().join("run/summary.json")).unwrap(),
        )
        .unwrap();
        assert_eq!(summary["steps"], 4096, "{algorithm}");
    }
}

#[test]
fn a_config_an_on_policy_agent_cannot_honour_is_refused_naming_the_key() {
    let dir = tempfile::tempdir().unwrap();
    let refused = |algorithm: &str, sets: &[&str], wants: &[&str]| {
        let out = train(dir.path(), "point_run", algorithm, sets);
        let message = text(&out);
        assert!(!out.status.success(), "{sets:?} was accepted");
        for want in wants {
            assert!(message.contains(want), "{sets:?}: {message}");
        }
    };
    // A rollout that does not split into minibatches, or over the envs.
    refused(
        "ppolag",
        &["agent.rollout_steps=4000"],
        &["agent.rollout_steps", "minibatch_size", "3968 or 4032"],
    );
    refused(
        "ppolag",
        &["train.envs=3", "train.steps=204801"],
        &["agent.rollout_steps", "train.envs", "2046"],
    );
    // Off-policy keys: the agent's are unknown, the trainer's named.
    refused(
        "ppolag",
        &["agent.batch_size=64"],
        &["agent.batch_size", "rollout_steps"],
    );
    refused(
        "cpo",
        &["train.warmup_steps=1000"],
        &["train.warmup_steps", "set it to 0"],
    );
    refused(
        "focops",
        &["train.updates_per_step=2"],
        &["train.updates_per_step", "once per rollout"],
    );
    // And an on-policy key on an off-policy agent.
    refused(
        "sac",
        &["agent.rollout_steps=2048"],
        &["agent.rollout_steps"],
    );
    // CPO's trust region cannot be left out.
    refused(
        "cpo",
        &["agent.target_kl=null"],
        &["agent.target_kl", "trust region"],
    );
}

/// `column`'s values in a metrics.csv text, with their steps.
fn series(metrics: &str, column: &str) -> Vec<(u64, f64)> {
    let mut lines = metrics.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let at = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (step, value) = (at("step"), at(column));
    lines
        .filter_map(|l| {
            let cells: Vec<&str> = l.split(',').collect();
            Some((cells[step].parse().ok()?, cells[value].parse().ok()?))
        })
        .collect()
}

/// PPO-Lagrangian's multiplier at work on point_run's preset (200k steps,
/// seed `seed`): the policy learns to run (an evaluation returns above
/// 800, standing still earns about 0), its discounted cost goes above the
/// limit, λ then rises above 2, and a later evaluation is back within the
/// limit. The final evaluation is not asserted: λ and the cost oscillate
/// with a period of about 100k steps (the On-policy baselines chapter's
/// table), so where a run stops decides which side of the limit it ends on.
fn ppolag_multiplier_brings_the_cost_back_under_the_limit(seed: u64) {
    let preset =
        Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/configs/point_run/ppolag.yaml");
    let seed = format!("seed={seed}");
    let (summary, metrics) = run_config(&preset, &[&seed, "train.eval_episodes=2"]);
    let limit = summary.cost_limit.as_ref().unwrap().limit;
    let cost = series(&metrics, "eval/stochastic_discounted_cost");
    let returns = series(&metrics, "eval/stochastic_return");
    let lambda = series(&metrics, "constraint/beta");
    eprintln!("{seed}: cost {cost:?}\nλ {lambda:?}\nreturn {returns:?}");
    let best = returns.iter().map(|(_, r)| *r).fold(f64::MIN, f64::max);
    assert!(best > 800.0, "{seed}: the best evaluation returned {best}");
    let (over, _) = *cost
        .iter()
        .find(|(_, c)| *c > limit)
        .unwrap_or_else(|| panic!("{seed}: no evaluation above the limit {limit}: {cost:?}"));
    let (risen, _) = *lambda
        .iter()
        .find(|(step, l)| *step > over && *l > 2.0)
        .unwrap_or_else(|| panic!("{seed}: λ stayed at or below 2 after step {over}: {lambda:?}"));
    assert!(
        cost.iter().any(|(step, c)| *step > risen && *c <= limit),
        "{seed}: no evaluation within the limit after λ rose at step {risen}: {cost:?}"
    );
}

/// point_run for the on-policy agents: CPO earns less than the off-policy
/// agents there (121 to 569 on the committed grid's seeds), but well above
/// standing still, which earns about 0.
const POINT_RUN_ON_POLICY: Task = Task {
    min_return: Some(100.0),
    ..POINT_RUN
};

// One learning run per process, so that two run side by side and each is
// the same run on every try.
aec_testing::own_process! {
    fn ppolag_s_multiplier_brings_point_runs_cost_back_under_its_limit() {
        ppolag_multiplier_brings_the_cost_back_under_the_limit(0);
    }

    /// CPO's step keeps the linearised cost at the limit, so its final
    /// evaluation sits near it (within 30%: 1.01 and 1.16 times it on seeds
    /// 0 and 1 of the committed grid), while earning well above standing
    /// still.
    fn cpo_holds_point_runs_discounted_cost_near_its_limit() {
        keeps_the_limit_within(&POINT_RUN_ON_POLICY, "cpo", 0, 1.3);
    }

    /// Three seeds of both (about eight minutes on two cores):
    /// `cargo nextest run -p aec-tests --run-ignored only on_policy`.
    #[ignore]
    fn ppolag_and_cpo_on_point_run_over_three_seeds() {
        for seed in 0..3 {
            ppolag_multiplier_brings_the_cost_back_under_the_limit(seed);
            keeps_the_limit_within(&POINT_RUN_ON_POLICY, "cpo", seed, 1.3);
        }
    }
}
