//! Every agent's policy graph, evaluated from its numbers alone, gives the
//! agent's own deterministic actions: SAC, TQC, TD3 and CVPO, after a few
//! updates, on an action space with unequal bounds.

use aec_core::rng::{stream, Stream};
use aec_core::{ActMode, AgentConfig, AgentSpec, BoxSpace, Metrics, ReplayBuffer, Transition};
use rand::Rng as _;

fn spec() -> AgentSpec {
    AgentSpec {
        observation_space: BoxSpace::uniform(3, -f32::INFINITY, f32::INFINITY),
        action_space: BoxSpace::new(vec![-2.0, 0.0], vec![2.0, 1.0]).unwrap(),
        cost_limit: Some(aec_core::CostLimit::per_episode(5.0)),
        max_episode_steps: Some(50),
        seed: 4,
        precision: aec_core::Precision::Fp32,
        train_steps: 100_000,
        envs: 1,
    }
}

fn graph_matches_the_agent(yaml: &str, gaussian: bool) {
    tch::set_num_threads(1);
    aec_plugins::link_all();
    let config: Box<dyn AgentConfig> = serde_yaml_ng::from_str(yaml).unwrap();
    tch::manual_seed(1);
    let mut agent = config
        .build(&aec_core::BuildContext::new("agent"), &spec())
        .unwrap();
    let mut replay = ReplayBuffer::new(200, 3, 2);
    let mut rng = stream(3, Stream::Sampling);
    for k in 0..200 {
        let obs: Vec<f32> = (0..3).map(|_| rng.random_range(-1.0..1.0)).collect();
        let action = [rng.random_range(-2.0..2.0), rng.random_range(0.0..1.0)];
        replay.push(&Transition {
            obs: &obs,
            action: &action,
            reward: obs[0] - action[1],
            cost: f32::from(u8::from(obs[1] > 0.5)),
            next_obs: &obs,
            terminated: k % 50 == 49,
            truncated: false,
            episode_start: k % 50 == 0,
        });
    }
    let mut metrics = Metrics::new();
    for _ in 0..5 {
        agent.update(&mut replay, &mut metrics).unwrap();
    }
    let graph = agent.policy_graph().expect("the agent has a policy graph");
    graph.check().unwrap();
    assert_eq!((graph.obs_dim, graph.act_dim), (3, 2));
    assert_eq!(graph.gaussian.is_some(), gaussian);
    let mut worst = 0.0f32;
    for _ in 0..200 {
        let obs: Vec<f32> = (0..3).map(|_| rng.random_range(-3.0..3.0)).collect();
        let by_agent = agent.act(&obs, ActMode::Deterministic);
        let by_graph = graph.actions(&obs);
        for (a, g) in by_agent.iter().zip(&by_graph) {
            worst = worst.max((a - g).abs());
        }
    }
    assert!(worst < 1e-5, "graph and agent differ by {worst}");
}

#[test]
fn sac_policy_graph_gives_its_deterministic_actions() {
    graph_matches_the_agent(
        "{type: sac, batch_size: 32, actor: {hidden: [16, 16]}}",
        true,
    );
}

#[test]
fn tqc_policy_graph_gives_its_deterministic_actions() {
    graph_matches_the_agent(
        "{type: tqc, batch_size: 32, actor: {hidden: [16]},
          reward_critic: {ensemble: {type: quantile, members: 3, quantiles: 5, hidden: [16]},
                          reducer: {type: tqc_truncation, drop_per_net: 1}}}",
        true,
    );
}

#[test]
fn td3_policy_graph_gives_its_deterministic_actions() {
    graph_matches_the_agent(
        "{type: td3, batch_size: 32, actor: {hidden: [16]},
          reward_critic: {ensemble: {type: mlp, hidden: [16]}}}",
        false,
    );
}

#[test]
fn cvpo_policy_graph_gives_its_deterministic_actions() {
    graph_matches_the_agent(
        "{type: cvpo, batch_size: 32, actor: {hidden: [16]},
          reward_critic: {ensemble: {type: mlp, hidden: [16]}},
          cost_critic: {ensemble: {type: mlp, hidden: [16]}}}",
        true,
    );
}
