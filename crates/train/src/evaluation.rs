//! Evaluation of an agent's deterministic and stochastic policies: the
//! episodes, and the fixed plan every evaluation of a run follows.

use aec_core::metrics::names;
use aec_core::rng::{self, Stream};
use aec_core::stats::{mean_std, Deviation};
use aec_core::{ActMode, Agent, Env, Error, Result};
use aec_video::{Caption, Recorder};
use serde::Serialize;

use crate::metrics_log::MetricsLog;

/// Per-episode results of one evaluation.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct Evaluation {
    /// Each episode's return.
    pub returns: Vec<f64>,
    /// Each episode's cost.
    pub costs: Vec<f64>,
    /// Cost returns discounted with the cost measure's γ (the cost critic's
    /// γ_c, or the limit's), comparable to a discounted limit.
    pub discounted_costs: Vec<f64>,
}

impl Evaluation {
    /// Mean discounted cost return.
    pub fn discounted_cost_mean(&self) -> f64 {
        mean_std(&self.discounted_costs, Deviation::Population).0
    }

    /// Logs the evaluation's means under `names` (return, cost, discounted
    /// cost).
    pub(crate) fn record(&self, log: &mut MetricsLog, names: [&'static str; 3]) -> Result<()> {
        log.record(names[0], mean_std(&self.returns, Deviation::Population).0)?;
        log.record(names[1], mean_std(&self.costs, Deviation::Population).0)?;
        log.record(names[2], self.discounted_cost_mean())
    }
}

/// Which policy an evaluation rolls out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EvalPolicy {
    /// The policy's mode.
    Deterministic,
    /// Samples of the training policy (what a constraint on it bounds),
    /// their noise from a generator seeded with this value, so that every
    /// evaluation of a run draws the same noise and training's own streams
    /// are untouched.
    Stochastic {
        /// The seed of the action noise.
        noise_seed: u64,
    },
}

/// Runs `episodes` episodes of `policy`; episode `i` starts from
/// `reset(Some(seed + i))`, so every evaluation of a run sees the same start
/// states. An episode ends at termination or truncation, or after
/// `max_steps` steps for tasks without a time limit. Cost returns are
/// discounted with `cost_gamma`. With a `recorder`, every step's view goes
/// into its video, captioned (the env must render: see
/// [`aec_core::BuildContext::with_rendering`]).
pub fn evaluate_policy(
    agent: &mut dyn Agent,
    env: &mut dyn Env,
    plan: &EvalPlan,
    policy: EvalPolicy,
    mut recorder: Option<&mut Recorder>,
) -> Result<Evaluation> {
    let mut noise = match policy {
        EvalPolicy::Stochastic { noise_seed } => {
            Some(rng::stream(noise_seed, Stream::EvaluationActions))
        }
        EvalPolicy::Deterministic => None,
    };
    let mut result = Evaluation::default();
    for episode in 0..plan.episodes {
        let (ret, cost, discounted) =
            again_if_interrupted(&format!("evaluation episode {episode}"), || {
                play_episode(
                    agent,
                    env,
                    plan,
                    episode,
                    noise.as_mut(),
                    recorder.as_deref_mut(),
                )
            })?;
        result.returns.push(ret);
        result.costs.push(cost);
        result.discounted_costs.push(discounted);
    }
    Ok(result)
}

/// `play()` until it is not interrupted: a gymnasium worker that was
/// replaced lost the episode (or rollout) `what`, which is played again from
/// its seed.
pub(crate) fn again_if_interrupted<T>(
    what: &str,
    mut play: impl FnMut() -> Result<T>,
) -> Result<T> {
    loop {
        match play() {
            Err(Error::EpisodeInterrupted(message)) => {
                eprintln!("warning: {message}\n{what} is played again");
            }
            other => return other,
        }
    }
}

/// One evaluation episode: its return, cost and discounted cost.
fn play_episode(
    agent: &mut dyn Agent,
    env: &mut dyn Env,
    plan: &EvalPlan,
    episode: usize,
    mut noise: Option<&mut rng::Rng>,
    mut recorder: Option<&mut Recorder>,
) -> Result<(f64, f64, f64)> {
    let mut obs = env.reset(Some(plan.seed.wrapping_add(episode as u64)))?;
    let (mut ret, mut cost, mut discounted, mut discount) = (0.0, 0.0, 0.0, 1.0);
    for t in 0..plan.max_steps {
        let action = match noise.as_deref_mut() {
            Some(rng) => agent.act_sampled(&obs, rng),
            None => agent.act(&obs, ActMode::Deterministic),
        };
        let step = env.step(&action)?;
        if !(step.reward.is_finite() && step.cost.is_finite()) {
            return Err(Error::Env(format!(
                "evaluation episode {episode}, step {t}: reward {} cost {}",
                step.reward, step.cost
            )));
        }
        ret += step.reward;
        cost += step.cost;
        discounted += discount * step.cost;
        discount *= plan.cost_gamma;
        if let Some(recorder) = recorder.as_deref_mut() {
            let caption = Caption {
                episode,
                step: t + 1,
                episode_return: ret,
                episode_cost: cost,
                step_cost: step.cost,
            };
            aec_video::record_step(recorder, env, &caption)?;
        }
        if step.terminated || step.truncated {
            break;
        }
        obs = step.obs;
    }
    Ok((ret, cost, discounted))
}

/// Seeds of evaluation episodes sit far from training resets.
pub(crate) const EVAL_SEED_OFFSET: u64 = 1_000_000;
/// Episode cap for evaluating tasks without a time limit.
pub(crate) const EVAL_MAX_STEPS: usize = 10_000;

/// The fixed settings of every evaluation in a run.
#[derive(Clone, Copy, Debug)]
pub struct EvalPlan {
    /// Episodes per evaluation.
    pub episodes: usize,
    /// Reset seed of the first episode.
    pub seed: u64,
    /// Steps after which an episode is cut.
    pub max_steps: usize,
    /// The discount of `eval/discounted_cost`.
    pub cost_gamma: f64,
}

/// Both policies' evaluations at one point of a run.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct EvalPair {
    /// The deterministic policy's.
    pub deterministic: Evaluation,
    /// The stochastic policy's.
    pub stochastic: Evaluation,
}

impl EvalPlan {
    /// Evaluates the deterministic and the stochastic policy.
    pub fn run(&self, agent: &mut dyn Agent, env: &mut dyn Env) -> Result<EvalPair> {
        Ok(EvalPair {
            deterministic: evaluate_policy(agent, env, self, EvalPolicy::Deterministic, None)?,
            stochastic: evaluate_policy(
                agent,
                env,
                self,
                EvalPolicy::Stochastic {
                    noise_seed: self.seed,
                },
                None,
            )?,
        })
    }
}

impl EvalPair {
    /// Logs both: `eval/return`, … and `eval/stochastic_return`, ….
    pub(crate) fn record(&self, log: &mut MetricsLog) -> Result<()> {
        self.deterministic.record(
            log,
            [
                names::EVAL_RETURN,
                names::EVAL_COST,
                names::EVAL_DISCOUNTED_COST,
            ],
        )?;
        self.stochastic.record(
            log,
            [
                names::EVAL_STOCHASTIC_RETURN,
                names::EVAL_STOCHASTIC_COST,
                names::EVAL_STOCHASTIC_DISCOUNTED_COST,
            ],
        )
    }
}
