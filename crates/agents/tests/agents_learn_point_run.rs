//! SAC, TQC and TD3 learn the native `point_run` task within a small, seeded
//! budget; SAC and TQC also with bf16 hidden layers (`train.precision`).

use aec_core::config::{load, Source};
use aec_core::rng::{stream, Stream};
use aec_core::EnvConfig;
use aec_train::{train, TrainOptions};

/// The mean return of uniformly random actions over a few episodes.
fn random_policy_return(env: &dyn EnvConfig) -> f64 {
    let mut env = env.build(&aec_core::BuildContext::new("env")).unwrap();
    let mut rng = stream(9, Stream::Exploration);
    let episodes = 5;
    let mut total = 0.0;
    for e in 0..episodes {
        env.reset(Some(e)).unwrap();
        loop {
            let action = env.action_space().sample(&mut rng);
            let step = env.step(&action).unwrap();
            total += step.reward;
            if step.terminated || step.truncated {
                break;
            }
        }
    }
    total / episodes as f64
}

/// A run of 5000 steps on 200-step episodes with the agent block `agent`,
/// its hidden layers in `precision`.
fn config_with(agent: &str, precision: &str) -> String {
    format!(
        "
seed: 1
env: {{ type: point_run, max_episode_steps: 200 }}
agent:
{agent}
train: {{ steps: 5000, warmup_steps: 500, eval_every: 0, eval_episodes: 3, log_every: 500, threads: 1, precision: {precision} }}
"
    )
}

/// Trains `agent` and asserts its evaluation return beats a random policy
/// by far.
fn learns_point_run(name: &str, agent: &str) {
    learns_point_run_in(name, agent, "fp32");
}

fn learns_point_run_in(name: &str, agent: &str, precision: &str) {
    aec_plugins::link_all();
    let text = config_with(agent, precision);
    let config = load(
        Source::Text {
            name: "learning test",
            text: &text,
        },
        &[],
    )
    .unwrap();
    let dir = tempfile::tempdir().unwrap();
    let summary = train(
        &config,
        &TrainOptions {
            progress: false,
            ..TrainOptions::new(dir.path().join("run"))
        },
    )
    .unwrap()
    .into_summary()
    .unwrap();
    // A uniformly random policy averages vx ≈ 0 and pays the control cost
    // of random forces; full speed along x earns about 1.5 per step.
    let random = random_policy_return(config.env.as_ref());
    let ret = summary.eval.return_mean;
    eprintln!(
        "{name} ({precision}) point_run: eval return {ret:.1} after 5000 steps \
         (random policy {random:.1})"
    );
    assert!(random < 20.0, "random policy return {random}");
    assert!(
        ret > random + 150.0,
        "{name}: evaluation return {ret} is not 150 above the random policy's {random}"
    );
}

const SAC: &str = "  type: sac
  batch_size: 64
  actor: { hidden: [64, 64], lr: 1.0e-3 }
  entropy: { lr: 1.0e-3 }
  reward_critic:
    ensemble: { type: mlp, members: 2, hidden: [64, 64], lr: 1.0e-3 }
    reducer: { type: min }";

const TQC: &str = "  type: tqc
  batch_size: 64
  actor: { hidden: [64, 64], lr: 1.0e-3 }
  entropy: { lr: 1.0e-3 }
  reward_critic:
    ensemble: { type: quantile, members: 5, quantiles: 25, hidden: [64, 64], lr: 1.0e-3 }
    reducer: { type: tqc_truncation, drop_per_net: 2 }";

#[test]
fn sac_in_bf16_on_point_run_beats_any_random_policy_by_far() {
    learns_point_run_in("SAC", SAC, "bf16");
}

#[test]
fn tqc_in_bf16_on_point_run_beats_any_random_policy_by_far() {
    learns_point_run_in("TQC", TQC, "bf16");
}

#[test]
fn sac_on_point_run_beats_any_random_policy_by_far() {
    learns_point_run("SAC", SAC);
}

#[test]
fn tqc_on_point_run_beats_any_random_policy_by_far() {
    learns_point_run("TQC", TQC);
}

#[test]
fn td3_on_point_run_beats_any_random_policy_by_far() {
    learns_point_run(
        "TD3",
        "  type: td3
  batch_size: 64
  actor: { hidden: [64, 64], lr: 1.0e-3 }
  reward_critic:
    ensemble: { type: mlp, members: 2, hidden: [64, 64], lr: 1.0e-3 }
    reducer: { type: min }",
    );
}
