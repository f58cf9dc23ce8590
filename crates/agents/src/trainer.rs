//! The training loop: warm-up, one environment step and `updates_per_step`
//! updates per iteration, periodic evaluation, and the run directory.

use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

use aec_core::config::RunConfig;
use aec_core::metrics::names;
use aec_core::rng::{self, Stream};
use aec_core::{ActMode, AgentSpec, Error, Metrics, ReplayBuffer, Result, Transition};
use indicatif::{ProgressBar, ProgressStyle};
use rand::Rng as _;
use serde::Serialize;

use crate::evaluation::{evaluate, mean_std, Evaluation};
use crate::metrics_log::MetricsLog;
use crate::probe::probe;
use crate::run_dir;

/// Where and how to train.
#[derive(Clone, Debug)]
pub struct TrainOptions {
    /// The run directory; created, and refused if it already holds files.
    pub run_dir: PathBuf,
    /// Show progress (a bar on a terminal, a line per log row otherwise).
    pub progress: bool,
}

/// `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct Summary {
    pub steps: u64,
    pub wall_s: f64,
    pub steps_per_s: f64,
    pub eval: EvalSummary,
    /// The task's limit as configured and as a discounted bound.
    pub cost_limit: Option<LimitSummary>,
    /// The process's peak resident memory, in MB (Linux only).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_resident_mb: Option<f64>,
}

/// The final evaluation in `summary.json`.
#[derive(Clone, Debug, Serialize)]
pub struct EvalSummary {
    pub return_mean: f64,
    pub return_std: f64,
    pub cost_mean: f64,
    pub cost_std: f64,
    pub discounted_cost_mean: f64,
    pub episodes: usize,
}

/// The cost limit in `summary.json`: the configured value and kind, and its
/// discounted equivalent under the agent's γ.
#[derive(Clone, Debug, Serialize)]
pub struct LimitSummary {
    pub limit: f64,
    pub kind: aec_core::LimitKind,
    pub discounted: f64,
}

impl EvalSummary {
    fn from(e: &Evaluation) -> Self {
        let (return_mean, return_std) = e.returns();
        let (cost_mean, cost_std) = e.costs();
        EvalSummary {
            return_mean,
            return_std,
            cost_mean,
            cost_std,
            discounted_cost_mean: e.discounted_cost_mean(),
            episodes: e.returns.len(),
        }
    }
}

/// Seeds of evaluation episodes sit far from training resets.
const EVAL_SEED_OFFSET: u64 = 1_000_000;
/// Episode cap for evaluating tasks without a time limit.
const EVAL_MAX_STEPS: usize = 10_000;

/// Trains the agent of `config` on its task and writes the run directory.
pub fn train(config: &RunConfig, options: &TrainOptions) -> Result<Summary> {
    tch::set_num_threads(config.train.threads as i32);
    tch::manual_seed(config.seed as i64);

    let mut env = config.env.build()?;
    let mut eval_env = config.env.build()?;
    let spec = AgentSpec {
        observation_space: env.observation_space().clone(),
        action_space: env.action_space().clone(),
        cost_limit: env.cost_limit(),
        max_episode_steps: env.max_episode_steps(),
        seed: config.seed,
    };
    if !spec.action_space.is_bounded() {
        return Err(Error::Env("the task's action space is unbounded".into()));
    }
    let mut agent = config.agent.build(&spec)?;
    let (obs_dim, act_dim) = (spec.observation_space.dim(), spec.action_space.dim());
    let mut replay = ReplayBuffer::new(config.train.replay_capacity, obs_dim, act_dim);

    let dir = run_dir::create(&options.run_dir)?;
    run_dir::write_atomic(&dir.join("config.yaml"), config.to_yaml().as_bytes())?;
    let mut log = MetricsLog::create(&dir, &agent.extra_metric_names())?;

    let train = &config.train;
    let gamma = agent.gamma();
    let limit = spec.cost_limit.map(|l| LimitSummary {
        limit: l.limit,
        kind: l.kind,
        discounted: l.discounted(gamma, spec.max_episode_steps.unwrap_or(1000)),
    });
    let eval_plan = EvalPlan {
        episodes: train.eval_episodes,
        seed: config.seed.wrapping_add(EVAL_SEED_OFFSET),
        max_steps: spec.max_episode_steps.unwrap_or(EVAL_MAX_STEPS),
    };
    let mut explore_rng = rng::stream(config.seed, Stream::Exploration);
    let mut env_seeds = rng::stream(config.seed, Stream::Environment);
    let mut probe_seeds = rng::stream(config.seed, Stream::Probe);
    let probe_settings = agent.probe_settings();
    let mut probe_env = None;

    let progress = Progress::new(options.progress, train.steps as u64);
    let started = Instant::now();
    let mut interval_start = (Instant::now(), 0u64);
    let mut metrics = Metrics::new();
    let mut last_row = RowSummary::default();

    let mut obs = env.reset(Some(env_seeds.random()))?;
    let mut episode_start = true;
    let (mut episode_return, mut episode_cost) = (0.0, 0.0);

    for t in 0..train.steps as u64 {
        if episode_start {
            agent.observe_episode_start(&obs);
        }
        let action = if (t as usize) < train.warmup_steps {
            spec.action_space.sample(&mut explore_rng)
        } else {
            agent.act(&obs, ActMode::Explore)
        };
        let step = env.step(&action)?;
        check_finite(t, &step)?;
        replay.push(&Transition {
            obs: &obs,
            action: &action,
            reward: step.reward as f32,
            cost: step.cost as f32,
            next_obs: &step.obs,
            terminated: step.terminated,
            truncated: step.truncated,
            episode_start,
        });
        episode_return += step.reward;
        episode_cost += step.cost;
        if step.terminated || step.truncated {
            log.record(names::TRAIN_EPISODE_RETURN, episode_return);
            log.record(names::TRAIN_EPISODE_COST, episode_cost);
            episode_return = 0.0;
            episode_cost = 0.0;
            obs = env.reset(None)?;
            episode_start = true;
        } else {
            obs = step.obs;
            episode_start = false;
        }

        if t as usize >= train.warmup_steps {
            for _ in 0..train.updates_per_step {
                metrics.clear();
                agent.update(&mut replay, &mut metrics)?;
                log.record_all(&metrics);
            }
        }

        let done = t + 1;
        if let Some(settings) = &probe_settings {
            if t as usize >= train.warmup_steps && done % settings.every as u64 == 0 {
                let env = match &mut probe_env {
                    Some(env) => env,
                    None => probe_env.insert(config.env.build()?),
                };
                let seed = probe_seeds.random();
                if let Some(report) = probe(agent.as_mut(), env.as_mut(), settings, seed)? {
                    log.record(names::PROBE_C_BIAS, report.c_bias);
                    log.record(names::PROBE_Q_BIAS, report.q_bias);
                    agent.observe_probe(&report);
                }
            }
        }
        if train.eval_every > 0 && done % train.eval_every as u64 == 0 && done < train.steps as u64
        {
            let e = eval_plan.run(agent.as_mut(), eval_env.as_mut())?;
            record_evaluation(&mut log, &e);
        }
        if done % train.log_every as u64 == 0 || done == train.steps as u64 {
            let elapsed = interval_start.0.elapsed().as_secs_f64().max(1e-9);
            log.record(
                names::PERF_STEPS_PER_S,
                (done - interval_start.1) as f64 / elapsed,
            );
            if let Some(l) = &limit {
                log.record(names::CONSTRAINT_LIMIT, l.discounted);
            }
            let row = log.write_row(done)?;
            log.flush()?;
            last_row.update(&row);
            progress.report(done, &last_row);
            interval_start = (Instant::now(), done);
        }
    }

    let final_eval = eval_plan.run(agent.as_mut(), eval_env.as_mut())?;
    record_evaluation(&mut log, &final_eval);
    log.write_row(train.steps as u64)?;
    log.flush()?;
    progress.finish();

    let wall_s = started.elapsed().as_secs_f64();
    let summary = Summary {
        steps: train.steps as u64,
        wall_s,
        steps_per_s: train.steps as f64 / wall_s.max(1e-9),
        eval: EvalSummary::from(&final_eval),
        cost_limit: limit,
        peak_resident_mb: aec_core::memory::peak_resident_bytes().map(|b| b * 1e-6),
    };
    let json = serde_json::to_string_pretty(&summary).expect("summaries serialise");
    run_dir::write_atomic(&dir.join("summary.json"), json.as_bytes())?;
    Ok(summary)
}

/// The fixed settings of every evaluation in a run.
#[derive(Clone, Copy, Debug)]
struct EvalPlan {
    episodes: usize,
    seed: u64,
    max_steps: usize,
}

impl EvalPlan {
    fn run(
        &self,
        agent: &mut dyn aec_core::Agent,
        env: &mut dyn aec_core::Env,
    ) -> Result<Evaluation> {
        evaluate(agent, env, self.episodes, self.seed, self.max_steps)
    }
}

fn check_finite(t: u64, step: &aec_core::Step) -> Result<()> {
    if !step.reward.is_finite() || !step.cost.is_finite() || step.obs.iter().any(|v| !v.is_finite())
    {
        return Err(Error::Env(format!(
            "step {t}: non-finite output (reward {}, cost {}, observation {:?})",
            step.reward, step.cost, step.obs
        )));
    }
    Ok(())
}

fn record_evaluation(log: &mut MetricsLog, e: &Evaluation) {
    log.record(names::EVAL_RETURN, mean_std(&e.returns).0);
    log.record(names::EVAL_COST, mean_std(&e.costs).0);
    log.record(names::EVAL_DISCOUNTED_COST, e.discounted_cost_mean());
}

/// The latest values shown by the progress display.
#[derive(Debug, Default)]
struct RowSummary {
    steps_per_s: Option<f64>,
    episode_return: Option<f64>,
    episode_cost: Option<f64>,
    eval_return: Option<f64>,
    eval_cost: Option<f64>,
}

impl RowSummary {
    fn update(&mut self, row: &std::collections::HashMap<String, f64>) {
        let keep = |slot: &mut Option<f64>, name: &str| {
            if let Some(v) = row.get(name) {
                *slot = Some(*v);
            }
        };
        keep(&mut self.steps_per_s, names::PERF_STEPS_PER_S);
        keep(&mut self.episode_return, names::TRAIN_EPISODE_RETURN);
        keep(&mut self.episode_cost, names::TRAIN_EPISODE_COST);
        keep(&mut self.eval_return, names::EVAL_RETURN);
        keep(&mut self.eval_cost, names::EVAL_COST);
    }

    fn describe(&self) -> String {
        let show = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.1}"));
        format!(
            "{} steps/s | return {} | cost {} | eval return {} cost {}",
            self.steps_per_s
                .map_or("-".to_string(), |v| format!("{v:.0}")),
            show(self.episode_return),
            show(self.episode_cost),
            show(self.eval_return),
            show(self.eval_cost),
        )
    }
}

/// A progress bar on a terminal; one line per log row elsewhere (CI logs).
#[derive(Debug)]
enum Progress {
    Hidden,
    Bar(ProgressBar),
    Lines { total: u64 },
}

impl Progress {
    fn new(enabled: bool, total: u64) -> Self {
        if !enabled {
            return Progress::Hidden;
        }
        if std::io::stderr().is_terminal() {
            let bar = ProgressBar::new(total);
            bar.set_style(
                ProgressStyle::with_template(
                    "{bar:30} {pos}/{len} [{elapsed_precise}<{eta}] {msg}",
                )
                .expect("valid template"),
            );
            Progress::Bar(bar)
        } else {
            Progress::Lines { total }
        }
    }

    fn report(&self, done: u64, row: &RowSummary) {
        match self {
            Progress::Hidden => {}
            Progress::Bar(bar) => {
                bar.set_position(done);
                bar.set_message(row.describe());
            }
            Progress::Lines { total } => eprintln!("step {done}/{total} | {}", row.describe()),
        }
    }

    fn finish(&self) {
        if let Progress::Bar(bar) = self {
            bar.finish();
        }
    }
}
