//! An agent restored from a saved state continues exactly as the original:
//! SAC, TQC, TD3 and CVPO.

use aec_core::rng::{stream, Stream};
use aec_core::{ActMode, AgentConfig, AgentSpec, BoxSpace, Metrics, ReplayBuffer, Transition};
use rand::Rng as _;

fn spec() -> AgentSpec {
    AgentSpec {
        observation_space: BoxSpace::uniform(3, -f32::INFINITY, f32::INFINITY),
        action_space: BoxSpace::new(vec![-2.0, 0.0], vec![2.0, 1.0]).unwrap(),
        // Unconstrained agents ignore it; CVPO's cost critic needs it.
        cost_limit: Some(aec_core::CostLimit::per_episode(5.0)),
        max_episode_steps: Some(50),
        seed: 4,
        precision: aec_core::Precision::Fp32,
        train_steps: 100_000,
        envs: 1,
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
            cost: f32::from(u8::from(obs[1] > 0.5)),
            next_obs: &next,
            terminated: k % 50 == 49,
            truncated: false,
            episode_start: k % 50 == 0,
        });
    }
    replay
}

/// Updates an agent built from `yaml`, saves it, restores the state into an
/// agent built from other initial weights, and checks both continue alike.
fn restored_agent_continues_bit_for_bit(yaml: &str) {
    tch::set_num_threads(1);
    aec_plugins::link_all();
    let config: Box<dyn AgentConfig> = serde_yaml_ng::from_str(yaml).unwrap();
    let mut replay_a = filled_replay();
    let mut replay_b = filled_replay();
    let mut metrics = Metrics::new();

    tch::manual_seed(1);
    let mut a = config
        .build(&aec_core::BuildContext::new("agent"), &spec())
        .unwrap();
    for _ in 0..5 {
        a.update(&mut replay_a, &mut metrics).unwrap();
    }
    let saved = a.state().unwrap().deep_copy();

    tch::manual_seed(2); // different initial weights, overwritten by the state
    let mut b = config
        .build(&aec_core::BuildContext::new("agent"), &spec())
        .unwrap();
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
    assert_eq!(sa.values(), sb.values());
    for (name, t) in sa.tensors() {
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

#[test]
fn a_restored_cvpo_agent_continues_bit_for_bit() {
    // Two M-step iterations and π_old refreshed every third update: the
    // old policy, both duals and the multipliers all carry state.
    restored_agent_continues_bit_for_bit(
        "{type: cvpo, batch_size: 32, actor: {hidden: [16]}, old_policy_every: 3,
          m_step: {iterations: 2},
          reward_critic: {ensemble: {type: mlp, hidden: [16]}},
          cost_critic: {ensemble: {type: mlp, hidden: [16]}}}",
    );
}

#[test]
fn a_restored_cvpo_agent_with_fsrl_s_dual_steps_continues_bit_for_bit() {
    // Adam's moments of η, λ and both KL multipliers carry over.
    restored_agent_continues_bit_for_bit(
        "{type: cvpo, batch_size: 32, actor: {hidden: [16]}, old_policy_every: 4,
          e_step: {solver: adam}, m_step: {dual_optimizer: adam},
          reward_critic: {ensemble: {type: mlp, hidden: [16]}},
          cost_critic: {ensemble: {type: mlp, hidden: [16]}}}",
    );
}

#[test]
fn a_restored_aec_cvpo_agent_continues_bit_for_bit() {
    restored_agent_continues_bit_for_bit(
        "{type: cvpo, batch_size: 32, actor: {hidden: [16]},
          reward_critic: {ensemble: {type: mlp, hidden: [16]}},
          cost_critic: {ensemble: {type: mlp, members: 5, hidden: [16]}, reducer: {type: aec}}}",
    );
}

#[test]
fn a_state_missing_a_key_is_refused_with_the_keys_name() {
    aec_plugins::link_all();
    let spec = AgentSpec {
        cost_limit: Some(aec_core::CostLimit::discounted(1.0, 0.99)),
        ..spec()
    };
    let config: Box<dyn AgentConfig> = serde_yaml_ng::from_str(
        "{type: sac, actor: {hidden: [8]}, reward_critic: {ensemble: {type: mlp, hidden: [8]}},
          cost_critic: {ensemble: {type: mlp, members: 3, hidden: [8]}}}",
    )
    .unwrap();
    let ctx = aec_core::BuildContext::new("agent");
    let saved = config.build(&ctx, &spec).unwrap().state().unwrap();
    let tensors = || saved.deep_copy().into_parts().1;
    for (path, key) in [
        (vec![], "sampling_rng"),
        (vec!["critics", "constraint"], "updates"),
        (vec!["critics", "constraint", "multiplier"], "integral"),
    ] {
        let mut values = saved.values();
        let mut node = &mut values;
        for part in &path {
            node = node.get_mut(*part).unwrap();
        }
        assert!(node.as_object_mut().unwrap().remove(key).is_some(), "{key}");
        let damaged = aec_core::PluginState::from_saved(values, tensors()).unwrap();
        let mut agent = config.build(&ctx, &spec).unwrap();
        let err = agent.load_state(&damaged).unwrap_err();
        assert!(
            err.to_string().contains(&format!("`{key}`")),
            "{key}: {err}"
        );
        if path.len() < 3 {
            assert!(
                matches!(&err, aec_core::Error::MissingState { key: k } if k == key),
                "{key}: {err}"
            );
        }
    }
    let mut no_part = saved.values();
    no_part.as_object_mut().unwrap().remove("critics");
    let damaged = aec_core::PluginState::from_saved(no_part, tensors()).unwrap();
    let err = config
        .build(&ctx, &spec)
        .unwrap()
        .load_state(&damaged)
        .unwrap_err();
    assert!(err.to_string().contains("`critics`"), "{err}");
}

/// An agent's state is the same in both precisions: the same tensors, names,
/// shapes and fp32 kinds, and from one seed the same initial values, so a
/// checkpoint of one loads into the other. After updates the values part
/// (bf16 changes the arithmetic), but stay fp32.
#[test]
fn the_state_is_the_same_in_fp32_and_bf16() {
    tch::set_num_threads(1);
    aec_plugins::link_all();
    for yaml in [
        "{type: sac, batch_size: 32, actor: {hidden: [16, 16]},
          cost_critic: {ensemble: {type: mlp, members: 4, hidden: [16, 16]}}}",
        "{type: td3, batch_size: 32, actor: {hidden: [16, 16]},
          reward_critic: {ensemble: {type: mlp, hidden: [16, 16]}}}",
        "{type: cvpo, batch_size: 32, actor: {hidden: [16, 16]},
          reward_critic: {ensemble: {type: mlp, hidden: [16, 16]}},
          cost_critic: {ensemble: {type: mlp, hidden: [16, 16]}}}",
    ] {
        let config: Box<dyn AgentConfig> = serde_yaml_ng::from_str(yaml).unwrap();
        let build = |precision| {
            tch::manual_seed(7);
            let spec = AgentSpec {
                precision,
                ..spec()
            };
            config
                .build(&aec_core::BuildContext::new("agent"), &spec)
                .unwrap()
        };
        let fp32 = build(aec_core::Precision::Fp32);
        let mut bf16 = build(aec_core::Precision::Bf16);
        let (a, b) = (fp32.state().unwrap(), bf16.state().unwrap());
        let names = |s: &aec_core::PluginState| -> Vec<String> {
            s.tensors().iter().map(|(n, _)| n.clone()).collect()
        };
        assert_eq!(names(&a), names(&b), "{yaml}");
        for (name, t) in a.tensors() {
            assert!(t.equal(b.tensor(name).unwrap()), "{yaml}: {name} differs");
        }
        bf16.load_state(&a.deep_copy()).unwrap();

        let mut replay = filled_replay();
        let mut metrics = Metrics::new();
        for _ in 0..3 {
            bf16.update(&mut replay, &mut metrics).unwrap();
        }
        for (name, t) in bf16.state().unwrap().tensors() {
            let kind = t.kind();
            assert!(
                matches!(
                    kind,
                    tch::Kind::Float | tch::Kind::Double | tch::Kind::Int64
                ),
                "{yaml}: {name} is {kind:?} after bf16 updates"
            );
        }
        assert!(metrics.iter().all(|(_, v)| v.is_finite()), "{yaml}");
    }
}
