//! CVPO's M-step trust region binds across a block: with π_old held for
//! `old_policy_every` updates, as FSRL holds it for a collection round, the
//! policy's KL from π_old stays within a small factor of its bounds ε_μ and
//! ε_σ for the whole block. (Refreshed before every update with the
//! likelihood summed over the K samples, the KL of the mean read 1 to 22,
//! hundreds of times ε_μ.) The KLs are measured on each update's batch,
//! so they scatter about the bound.

use aec_core::config::{load, Source};
use aec_core::rng::{stream, Stream};
use aec_core::{AgentSpec, BuildContext, Metrics, ReplayBuffer, Transition};

/// `point_run` with 200-step episodes, and a replay of `steps` uniformly
/// random transitions from it.
fn point_run_replay(steps: usize) -> (AgentSpec, ReplayBuffer) {
    aec_plugins::link_all();
    let config = load(
        Source::Text {
            name: "trust region",
            text: "seed: 3\nenv: {type: point_run, max_episode_steps: 200}\nagent: {type: cvpo}\n",
        },
        &[],
    )
    .unwrap();
    let mut env = config.env.build(&BuildContext::new("env")).unwrap();
    let spec = AgentSpec {
        observation_space: env.observation_space().clone(),
        action_space: env.action_space().clone(),
        cost_limit: env.cost_limit(),
        max_episode_steps: Some(200),
        seed: 3,
        precision: aec_core::Precision::Fp32,
        train_steps: 100_000,
        envs: 1,
    };
    let (obs_dim, act_dim) = (spec.observation_space.dim(), spec.action_space.dim());
    let mut replay = ReplayBuffer::new(steps, obs_dim, act_dim);
    let mut rng = stream(3, Stream::Exploration);
    let (mut obs, mut start) = (env.reset(Some(0)).unwrap(), true);
    for episode in 1.. {
        let action = env.action_space().sample(&mut rng);
        let step = env.step(&action).unwrap();
        replay.push(&Transition {
            obs: &obs,
            action: &action,
            reward: step.reward as f32,
            cost: step.cost as f32,
            next_obs: &step.obs,
            terminated: step.terminated,
            truncated: step.truncated,
            episode_start: start,
        });
        if replay.len() == steps {
            break;
        }
        (obs, start) = if step.terminated || step.truncated {
            (env.reset(Some(episode)).unwrap(), true)
        } else {
            (step.obs, false)
        };
    }
    (spec, replay)
}

#[test]
fn the_m_step_kl_stays_near_its_bounds_across_a_block() {
    tch::set_num_threads(1);
    tch::manual_seed(0);
    let (spec, mut replay) = point_run_replay(2000);
    let block = 300;
    let config: Box<dyn aec_core::AgentConfig> = serde_yaml_ng::from_str(&format!(
        "{{type: cvpo, gamma: 0.95, batch_size: 128, actor: {{hidden: [64, 64]}},
           old_policy_every: {block},
           reward_critic: {{ensemble: {{type: mlp, hidden: [64, 64]}}}},
           cost_critic: {{ensemble: {{type: mlp, hidden: [64, 64]}}, probe_every: 0}}}}"
    ))
    .unwrap();
    let mut agent = config.build(&BuildContext::new("agent"), &spec).unwrap();
    let (mut worst_mean, mut worst_std) = (0.0f64, 0.0f64);
    let (mut sum_mean, mut sum_std) = (0.0, 0.0);
    let mut metrics = Metrics::new();
    for update in 1..=2 * block {
        metrics.clear();
        agent.update(&mut replay, &mut metrics).unwrap();
        let kl_mean = metrics.get("cvpo/kl_mean").unwrap();
        let kl_std = metrics.get("cvpo/kl_std").unwrap();
        if update % 50 == 0 || update % block == block - 1 {
            eprintln!("update {update}: KL mean {kl_mean:.5} std {kl_std:.6}");
        }
        sum_mean += kl_mean;
        sum_std += kl_std;
        worst_mean = worst_mean.max(kl_mean);
        worst_std = worst_std.max(kl_std);
    }
    let (mean_mean, mean_std) = (sum_mean / (2 * block) as f64, sum_std / (2 * block) as f64);
    eprintln!(
        "over two blocks: KL of the mean {mean_mean:.5} on average, {worst_mean:.5} at worst \
         (ε_μ 0.005); of the std {mean_std:.6}, {worst_std:.6} (ε_σ 0.0005)"
    );
    // Measured (seed 0): on average 0.0050 and 0.00053, at worst 0.0129 and
    // 0.0060: the duals hold the averages at the bounds.
    assert!(mean_mean < 2.0 * 0.005, "mean KL of the mean {mean_mean}");
    assert!(
        worst_mean < 5.0 * 0.005,
        "worst KL of the mean {worst_mean}"
    );
    assert!(mean_std < 5.0 * 0.0005, "mean KL of the std {mean_std}");
    assert!(worst_std < 20.0 * 0.0005, "worst KL of the std {worst_std}");
}
