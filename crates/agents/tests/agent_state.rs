//! An agent restored from a saved state continues exactly as the original:
//! SAC, TQC and TD3.

use aec_core::rng::{stream, Stream};
use aec_core::{
    ActMode, AgentConfig, AgentSpec, BoxSpace, Metrics, PluginState, ReplayBuffer, Transition,
};
use rand::Rng as _;

fn spec() -> AgentSpec {
    AgentSpec {
        observation_space: BoxSpace::uniform(3, -f32::INFINITY, f32::INFINITY),
        action_space: BoxSpace::new(vec![-2.0, 0.0], vec![2.0, 1.0]).unwrap(),
        cost_limit: None,
        max_episode_steps: Some(50),
        seed: 4,
    }
}

fn filled_replay() -> ReplayBuffer {
    let mut replay = ReplayBuffer::new(500, 3, 2);
    let mut rng = stream(3, Stream::Sampling);
    for k in 0..500 {
        let obs: Vec<f32> = (0..3).map(|_| rng.random_range(-1.0..1.0)).collect();
        let next: Vec<f32> = (0..3).map(|_| rng.random_range(-1.0..1.0)).collect();
        let action = [rng.random_range(-2.0..2.0), rng.random_range(0.0..1.0)];
        replay.push(&Transition {
            obs: &obs,
            action: &action,
            reward: obs[0] - action[1],
            cost: 0.0,
            next_obs: &next,
            terminated: k % 50 == 49,
            truncated: false,
            episode_start: k % 50 == 0,
        });
    }
    replay
}

fn deep_copy(state: &PluginState) -> PluginState {
    PluginState {
        values: state.values.clone(),
        tensors: state
            .tensors
            .iter()
            .map(|(n, t)| (n.clone(), t.copy()))
            .collect(),
    }
}

/// Updates an agent built from `yaml`, saves it, restores the state into an
/// agent built from other initial weights, and checks both continue alike.
fn restored_agent_continues_bit_for_bit(yaml: &str) {
    tch::set_num_threads(1);
    aec_plugin_basic::link();
    aec_plugin_tqc::link();
    aec_agents::link();
    let config: Box<dyn AgentConfig> = serde_yaml::from_str(yaml).unwrap();
    let mut replay_a = filled_replay();
    let mut replay_b = filled_replay();
    let mut metrics = Metrics::new();

    tch::manual_seed(1);
    let mut a = config.build(&spec()).unwrap();
    for _ in 0..5 {
        a.update(&mut replay_a, &mut metrics).unwrap();
    }
    let saved = deep_copy(&a.state().unwrap());

    tch::manual_seed(2); // different initial weights, overwritten by the state
    let mut b = config.build(&spec()).unwrap();
    b.load_state(&saved).unwrap();
    // Same data in both buffers; which rows a batch holds is drawn by the
    // agent's own sampling generator, which the state carries.
    for _ in 0..5 {
        a.update(&mut replay_a, &mut metrics).unwrap();
        b.update(&mut replay_b, &mut metrics).unwrap();
    }
    let obs = [0.3f32, -0.2, 0.9];
    assert_eq!(
        a.act(&obs, ActMode::Deterministic),
        b.act(&obs, ActMode::Deterministic)
    );
    assert_eq!(a.act(&obs, ActMode::Explore), b.act(&obs, ActMode::Explore));
    let (sa, sb) = (a.state().unwrap(), b.state().unwrap());
    assert_eq!(sa.values, sb.values);
    for (name, t) in &sa.tensors {
        let other = sb.tensor(name).unwrap();
        assert!(
            t.equal(other),
            "{yaml}: tensor {name} differs after restore"
        );
    }
}

#[test]
fn a_restored_sac_agent_continues_bit_for_bit() {
    restored_agent_continues_bit_for_bit("{type: sac, batch_size: 32, actor: {hidden: [16]}}");
}

#[test]
fn a_restored_tqc_agent_continues_bit_for_bit() {
    restored_agent_continues_bit_for_bit(
        "{type: tqc, batch_size: 32, actor: {hidden: [16]},
          reward_critic: {ensemble: {type: quantile, members: 3, quantiles: 5, hidden: [16]},
                          reducer: {type: tqc_truncation, drop_per_net: 1}}}",
    );
}

#[test]
fn a_restored_td3_agent_continues_bit_for_bit() {
    // Five updates with policy_delay 2 leave the actor and the targets
    // between two delayed steps, the state that must carry over.
    restored_agent_continues_bit_for_bit(
        "{type: td3, batch_size: 32, actor: {hidden: [16]},
          reward_critic: {ensemble: {type: mlp, hidden: [16]}}}",
    );
}
