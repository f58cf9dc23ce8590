//! Plugins in their slots: a plugin's build error names its full key path,
//! and the same plugin in two slots logs two columns.

use aec_core::config::{load, Source};
use aec_train::{train, TrainOptions};

fn config(text: &str) -> aec_core::config::RunConfig {
    aec_plugins::link_all();
    load(Source::Text { name: "test", text }, &[]).unwrap()
}

#[test]
fn a_plugin_whose_build_fails_reports_the_full_key_path() {
    // `tqc_truncation` can only be checked against the ensemble's atom
    // count, so the error comes from `build`, not from validation.
    let run = config(
        "
env: { type: point_run, max_episode_steps: 50 }
agent:
  type: sac
  reward_critic:
    ensemble: { type: mlp, hidden: [8] }
    reducer: { type: tqc_truncation, drop_per_net: 2 }
train: { steps: 100, warmup_steps: 50 }
",
    );
    let dir = tempfile::tempdir().unwrap();
    let err = train(&run, &TrainOptions::new(dir.path().join("run"))).unwrap_err();
    let text = err.to_string();
    assert!(
        text.contains("`agent.reward_critic.reducer.drop_per_net`"),
        "{text}"
    );
}

#[test]
fn two_aec_reducers_in_one_agent_log_two_distinct_columns() {
    tch::set_num_threads(1);
    let run = config(
        "
seed: 3
env: { type: point_run, max_episode_steps: 100 }
agent:
  type: sac
  batch_size: 32
  actor: { hidden: [16] }
  reward_critic:
    ensemble: { type: mlp, members: 3, hidden: [16] }
    reducer: { type: aec, k_init: -1 }
  cost_critic:
    ensemble: { type: mlp, members: 4, hidden: [16] }
    reducer: { type: aec, k_init: 2 }
    jc_every: 10
    probe_every: 100
    probe_horizon: 100
train: { steps: 300, warmup_steps: 100, eval_every: 0, eval_episodes: 1, log_every: 100 }
",
    );
    let dir = tempfile::tempdir().unwrap();
    let run_dir = dir.path().join("run");
    let options = TrainOptions {
        progress: false,
        ..TrainOptions::new(&run_dir)
    };
    train(&run, &options).unwrap().into_summary().unwrap();
    let text = std::fs::read_to_string(run_dir.join("metrics.csv")).unwrap();
    let header: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let last: Vec<&str> = text.lines().nth(2).unwrap().split(',').collect();
    let value = |name: &str| {
        let at = header.iter().position(|c| *c == name);
        at.map(|i| last[i].to_string())
            .unwrap_or_else(|| panic!("no column `{name}` in {header:?}"))
    };
    // Each K is its own: the reward critic's stays at its k_init (no probe
    // feeds it), the cost critic's starts from its own.
    assert_eq!(value("reward_critic/aec/k"), "-1");
    assert!(!value("cost_critic/aec/k").is_empty());
    assert!(!header.contains(&"aec/k"), "{header:?}");
}
