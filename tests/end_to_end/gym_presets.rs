//! Every SACLag, AECTQC and PPO-Lagrangian preset of the paper's nine
//! tasks, CVPO's on the circle tasks, the other on-policy baselines on
//! Hopper (and the Pendulum smoke test), trains for 2 000 steps through the
//! bridge without error: the config as shipped, with a warm-up that leaves
//! 10 updates (an on-policy agent: two rollouts of 1 024 steps) and one
//! evaluation episode, so that CI stays short (an AECTQC update at these
//! sizes takes about a third of a second). The AECSAC presets train
//! from the Python package.

use std::path::PathBuf;

use aec_core::config::{load, Source};
use aec_train::{train, TrainOptions};

fn trains_for_2000_steps(task: &str, algorithms: &[&str]) {
    aec_lab::link_builtin_plugins();
    for algorithm in algorithms {
        let path = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../examples/configs")
            .join(task)
            .join(format!("{algorithm}.yaml"));
        let on_policy = ["ppolag", "ppopid", "cpo", "focops", "cup", "p3o"].contains(algorithm);
        let (steps, learning) = if on_policy {
            (2048, &["agent.rollout_steps=1024", "agent.epochs=2"][..])
        } else {
            (2000, &["train.warmup_steps=1990"][..])
        };
        let overrides: Vec<String> = [
            &format!("train.steps={steps}")[..],
            "train.eval_every=0",
            "train.eval_episodes=1",
            "train.log_every=500",
        ]
        .iter()
        .copied()
        .chain(learning.iter().copied())
        .map(|s| s.to_string())
        .collect();
        let config = load(Source::File(&path), &overrides).unwrap();
        let dir = tempfile::tempdir().unwrap();
        let started = std::time::Instant::now();
        let summary = train(
            &config,
            &TrainOptions {
                progress: false,
                ..TrainOptions::new(dir.path().join("run"))
            },
        )
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .into_summary()
        .unwrap();
        assert_eq!(summary.steps, steps);
        assert!(summary.eval.return_mean.is_finite());
        let csv = std::fs::read_to_string(dir.path().join("run/metrics.csv")).unwrap();
        assert!(csv.lines().count() >= 5, "{task}/{algorithm}: {csv}");
        eprintln!(
            "{task}/{algorithm}: {:.0} s, eval return {:.1}, cost {:.1}",
            started.elapsed().as_secs_f64(),
            summary.eval.return_mean,
            summary.eval.cost_mean
        );
    }
}

/// Every task's AECSAC preset trains from the Python package instead, in
/// env workers started from its venv (`python/tests/test_gym.py`, through
/// the same library): between the two, every preset trains once.
const PAPER: &[&str] = &["saclag", "aectqc", "ppolag"];
/// The circle tasks also have the CVPO baseline of the paper's Figure 3.
const CIRCLE: &[&str] = &["saclag", "aectqc", "cvpo", "ppolag"];
/// Hopper also trains CAL and the on-policy baselines beyond PPO-Lagrangian.
const HOPPER: &[&str] = &[
    "saclag", "aectqc", "cal", "ppolag", "cpo", "focops", "cup", "p3o",
];

// Each task runs in a process of its own, with its own interpreter, so that
// the harness's threads run two tasks at once instead of taking turns at one
// interpreter's lock.
aec_testing::own_process! {
    fn ant_velocity() {
        trains_for_2000_steps("ant_velocity", PAPER);
    }

    fn halfcheetah_velocity() {
        trains_for_2000_steps("halfcheetah_velocity", PAPER);
    }

    fn hopper_velocity() {
        trains_for_2000_steps("hopper_velocity", HOPPER);
    }

    fn humanoid_velocity() {
        trains_for_2000_steps("humanoid_velocity", PAPER);
    }

    fn swimmer_velocity() {
        trains_for_2000_steps("swimmer_velocity", PAPER);
    }

    fn walker2d_velocity() {
        trains_for_2000_steps("walker2d_velocity", PAPER);
    }

    fn ant_circle() {
        trains_for_2000_steps("ant_circle", CIRCLE);
    }

    fn humanoid_circle() {
        trains_for_2000_steps("humanoid_circle", CIRCLE);
    }

    fn point_goal1() {
        trains_for_2000_steps("point_goal1", PAPER);
    }

    fn car_goal1() {
        trains_for_2000_steps("car_goal1", PAPER);
    }

    fn pendulum() {
        trains_for_2000_steps("pendulum", &["sac"]);
    }
}
