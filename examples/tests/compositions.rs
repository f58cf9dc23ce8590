//! The book's "Composing agents" page claims that each algorithm is a small
//! change of another. Each claim here is checked: the base preset with the
//! listed `--set` overrides resolves to exactly the target preset.

use aec_core::config::{load, Source};

// ANCHOR: changes
/// `(base preset, the --set overrides, the preset they give)`, all on
/// `examples/configs/point_run/`.
const CHANGES: &[(&str, &[&str], &str)] = &[
    // The ablations of AECSAC: one line each.
    (
        "aecsac",
        &["agent.cost_critic.reducer={type: mean}"],
        "aecsac_no_aec",
    ),
    (
        "aecsac",
        &["agent.cost_critic.start_states={type: replay}"],
        "aecsac_no_fcb",
    ),
    // CAL is SACLag with 4 cost critics read through their upper confidence
    // bound, the augmented Lagrangian, Ĵc on replayed states every update,
    // and ten updates per step on batches of 12.
    (
        "saclag",
        &[
            "agent.batch_size=12",
            "agent.cost_critic.jc_source=start_states",
            "agent.cost_critic.ensemble.members=4",
            "agent.cost_critic.policy_reducer={type: ucb, k: 0.5}",
            "agent.cost_critic.multiplier={type: cal_lagrangian, lambda_init: 0.6931, beta_max: 1.0e6}",
            "agent.cost_critic.jc_every=1",
            "agent.cost_critic.jc_batch=12",
            "train.updates_per_step=10",
        ],
        "cal",
    ),
    // SACLag and SAC-PID differ only in the multiplier.
    (
        "saclag",
        &["agent.cost_critic.multiplier={type: pid}"],
        "sacpid",
    ),
    // SAC becomes SACLag by adding one block.
    (
        "sac",
        &[
            "agent.cost_critic={jc_source: recent_episodes, \
           ensemble: {type: mlp, members: 2, hidden: [64, 64], lr: 1.0e-3}, \
           reducer: {type: mean}, multiplier: {type: lagrangian}, start_states: {type: replay}, \
           probe_every: 750}",
        ],
        "saclag",
    ),
    // The paper's strawman: β on replayed states, not episode costs.
    (
        "saclag",
        &["agent.cost_critic.jc_source=start_states"],
        "saclag_replay",
    ),
    // AECSAC is SACLag with AEC, FCB, PID, 10 cost critics and Ĵc at start
    // states.
    (
        "saclag",
        &[
            "agent.cost_critic.jc_source=auto",
            "agent.cost_critic.ensemble.members=10",
            "agent.cost_critic.reducer={type: aec}",
            "agent.cost_critic.multiplier={type: pid}",
            "agent.cost_critic.start_states={type: first_c_buffer}",
        ],
        "aecsac",
    ),
    // TQC is SAC with quantile critics, truncation and the mean actor value.
    (
        "sac",
        &[
            "agent.type=tqc",
            "agent.reward_critic={ensemble: {type: quantile, hidden: [64, 64], lr: 1.0e-3}, \
             reducer: {type: tqc_truncation}}",
            "agent.actor_value=mean",
        ],
        "tqc",
    ),
    // AECTQC is AECSAC with TQC's critics for rewards and costs.
    (
        "aecsac",
        &[
            "agent.type=tqc",
            "agent.reward_critic={ensemble: {type: quantile, hidden: [64, 64], lr: 1.0e-3}, \
             reducer: {type: tqc_truncation}}",
            "agent.actor_value=mean",
            "agent.cost_critic.ensemble={type: quantile, hidden: [64, 64], lr: 1.0e-3}",
        ],
        "aectqc",
    ),
];
// ANCHOR_END: changes

/// A preset's resolved form, as a YAML tree.
fn resolved(name: &str, overrides: &[&str]) -> serde_yaml_ng::Value {
    let overrides: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    let path = aec_examples::preset("point_run", name);
    let config = load(Source::File(&path), &overrides)
        .unwrap_or_else(|e| panic!("{name} with {overrides:?}: {e}"));
    serde_yaml_ng::from_str(&config.to_yaml()).unwrap()
}

#[test]
fn each_documented_change_turns_one_preset_into_the_other() {
    aec_cli::link_builtin_plugins();
    for (base, overrides, target) in CHANGES {
        assert_eq!(
            resolved(base, overrides),
            resolved(target, &[]),
            "{base} with {overrides:?} is not {target}"
        );
    }
}
