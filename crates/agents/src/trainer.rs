//! The training loop: warm-up, one environment step and `updates_per_step`
//! updates per iteration, periodic evaluation and checkpoints, and the run
//! directory. [`train`] starts a run, [`resume`] continues one from its
//! newest checkpoint, and both stop cleanly when asked to
//! ([`TrainOptions::stop`]).

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Instant;

use aec_core::config::{self, RunConfig, Source};
use aec_core::metrics::names;
use aec_core::rng::{self, Stream};
use aec_core::{ActMode, Agent, AgentSpec, Env, Error, Metrics, ReplayBuffer, Result, Transition};
use indicatif::{ProgressBar, ProgressStyle};
use rand::Rng as _;
use serde::Serialize;

use crate::checkpoint::{self, TrainerState};
use crate::evaluation::{evaluate, mean_std, Evaluation};
use crate::metrics_log::MetricsLog;
use crate::probe::probe;
use crate::run_dir;

/// Where and how to train.
#[derive(Clone, Debug)]
pub struct TrainOptions {
    /// The run directory. [`train`] creates it and refuses one that already
    /// holds files; [`resume`] continues the run in it.
    pub run_dir: PathBuf,
    /// Show progress (a bar on a terminal, a line per log row otherwise).
    pub progress: bool,
    /// When set (by a signal handler, say), the run writes a checkpoint at
    /// the end of the current step and returns [`Outcome::Stopped`].
    pub stop: Option<Arc<AtomicBool>>,
    /// Stop the same way once this many steps are done: a run can be split
    /// into sessions, and tests stop runs at an exact step.
    pub pause_at: Option<u64>,
}

impl TrainOptions {
    /// Options for `run_dir` with progress shown, no stop flag and no pause.
    pub fn new(run_dir: impl Into<PathBuf>) -> Self {
        TrainOptions {
            run_dir: run_dir.into(),
            progress: true,
            stop: None,
            pause_at: None,
        }
    }
}

/// How a call to [`train`] or [`resume`] ended.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// Every step ran; `summary.json` is written.
    Finished(Summary),
    /// Stopped early with a checkpoint; `aec resume` continues it.
    Stopped {
        /// Steps done.
        step: u64,
        /// The checkpoint written on stopping.
        checkpoint: PathBuf,
    },
}

impl Outcome {
    /// The summary of a finished run.
    pub fn summary(&self) -> Option<&Summary> {
        match self {
            Outcome::Finished(summary) => Some(summary),
            Outcome::Stopped { .. } => None,
        }
    }

    /// The summary; an error for a run that stopped early, saying where it
    /// can be continued from.
    pub fn into_summary(self) -> Result<Summary> {
        match self {
            Outcome::Finished(summary) => Ok(summary),
            Outcome::Stopped { step, checkpoint } => Err(Error::State(format!(
                "the run stopped at step {step}; its checkpoint {} continues it",
                checkpoint.display()
            ))),
        }
    }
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
    /// Means and standard deviations of `e`.
    pub fn from(e: &Evaluation) -> Self {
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

/// The keys a resumed run may change: they decide how long and how the
/// loop runs, not what any saved state means.
pub const RESUMABLE_KEYS: &[&str] = &[
    "train.steps",
    "train.eval_every",
    "train.eval_episodes",
    "train.log_every",
    "train.threads",
    "train.checkpoint_every",
    "train.checkpoint_keep",
];

/// Trains the agent of `config` on its task in a new run directory.
pub fn train(config: &RunConfig, options: &TrainOptions) -> Result<Outcome> {
    check_pause(options, 0)?;
    let mut run = Run::build(config::clone_via_yaml(config), &options.run_dir)?;
    let dir = run_dir::create(&options.run_dir)?;
    run_dir::write_atomic(&dir.join("config.yaml"), run.config_yaml.as_bytes())?;
    let log = MetricsLog::create(&dir, &run.agent.extra_metric_names())?;
    let mut env_seeds = rng::stream(config.seed, Stream::Environment);
    let obs = run.env.reset(Some(env_seeds.random()))?;
    let cursor = Cursor {
        step: 0,
        obs,
        episode_start: true,
        episode_return: 0.0,
        episode_cost: 0.0,
        explore_rng: rng::stream(config.seed, Stream::Exploration),
        env_seeds,
        probe_seeds: rng::stream(config.seed, Stream::Probe),
        wall_before: 0.0,
    };
    run.run(log, cursor, options)
}

/// Continues the run in `options.run_dir` from its newest checkpoint that
/// verifies, after applying `overrides` (only [`RESUMABLE_KEYS`]) to its
/// `config.yaml`. `metrics.csv` and the event file are cut back to the
/// checkpoint, so no row is duplicated or lost.
pub fn resume(options: &TrainOptions, overrides: &[String]) -> Result<Outcome> {
    let dir = &options.run_dir;
    let config_path = dir.join("config.yaml");
    if !config_path.is_file() {
        return Err(Error::Resume(format!(
            "{} is not a run directory: it has no config.yaml",
            dir.display()
        )));
    }
    let config = config::load(Source::File(&config_path), overrides)?;
    let (saved, skipped) = checkpoint::load_newest(dir)?;
    for line in &skipped {
        eprintln!("warning: {line}; trying the one before");
    }
    check_resumable(&saved.config, &config)?;
    let step = saved.trainer.step;
    if step >= config.train.steps as u64 {
        return Err(Error::Resume(format!(
            "the checkpoint is at step {step} and train.steps is {}: nothing is left to run; \
             extend the run with `--set train.steps=N`",
            config.train.steps
        )));
    }
    check_pause(options, step)?;
    let mut run = Run::build(config, dir)?;
    run.agent.load_state(&saved.agent)?;
    saved.load_replay(&mut run.replay)?;
    let trainer = saved.trainer.clone();
    let mut cursor = Cursor {
        step,
        obs: trainer.obs,
        episode_start: trainer.episode_start,
        episode_return: trainer.episode_return,
        episode_cost: trainer.episode_cost,
        explore_rng: trainer.explore_rng,
        env_seeds: trainer.env_seeds,
        probe_seeds: trainer.probe_seeds,
        wall_before: trainer.wall_s,
    };
    match &trainer.env {
        Some(state) => run.env.load_state(state)?,
        None => {
            // Environments that cannot save an episode (Python ones) start a
            // new one; the cut episode is not logged.
            eprintln!("note: the environment cannot restore its episode; a new one starts");
            cursor.obs = run.env.reset(Some(cursor.env_seeds.random()))?;
            cursor.episode_start = true;
            cursor.episode_return = 0.0;
            cursor.episode_cost = 0.0;
        }
    }
    let log = MetricsLog::reopen(dir, &run.agent.extra_metric_names(), &trainer.log)?;
    run_dir::write_atomic(&config_path, run.config_yaml.as_bytes())?;
    if options.progress {
        eprintln!(
            "resuming {} from {} (step {step})",
            dir.display(),
            saved.path.display()
        );
    }
    run.run(log, cursor, options)
}

/// Refuses a pause that could never happen, before anything is written.
fn check_pause(options: &TrainOptions, step: u64) -> Result<()> {
    match options.pause_at {
        Some(pause) if pause <= step => Err(Error::InvalidValue {
            key: "--pause-at".into(),
            message: format!("{pause} is not after the run's step {step}"),
        }),
        _ => Ok(()),
    }
}

/// Refuses a config that differs from the checkpoint's outside
/// [`RESUMABLE_KEYS`], naming every such key.
fn check_resumable(saved_yaml: &str, config: &RunConfig) -> Result<()> {
    let saved: serde_yaml::Value = serde_yaml::from_str(saved_yaml)
        .map_err(|e| Error::Resume(format!("the checkpoint's config is unreadable: {e}")))?;
    let now: serde_yaml::Value =
        serde_yaml::to_value(config).expect("run configs serialise to YAML");
    let changed: Vec<String> = config::differences(&saved, &now)
        .into_iter()
        .filter(|(key, _, _)| !RESUMABLE_KEYS.contains(&key.as_str()))
        .map(|(key, was, is)| format!("`{key}` ({was} → {is})"))
        .collect();
    if changed.is_empty() {
        return Ok(());
    }
    Err(Error::Resume(format!(
        "the config differs from the checkpoint's at {}. The saved state depends on these keys; \
         a resumed run may change only {}. Start a new run with `aec train` instead",
        changed.join(", "),
        RESUMABLE_KEYS.join(", ")
    )))
}

/// The final evaluation of a run's newest checkpoint, for `aec eval`.
#[derive(Clone, Debug, Serialize)]
pub struct CheckpointEvaluation {
    pub checkpoint: PathBuf,
    pub step: u64,
    pub eval: EvalSummary,
}

/// Evaluates the policy of the newest valid checkpoint in `run_dir` on the
/// run's own evaluation seeds, with `episodes` (default: the run's
/// `train.eval_episodes`).
pub fn evaluate_checkpoint(
    run_dir: &Path,
    episodes: Option<usize>,
) -> Result<CheckpointEvaluation> {
    let config_path = run_dir.join("config.yaml");
    let config = config::load(Source::File(&config_path), &[])?;
    let (saved, skipped) = checkpoint::load_newest(run_dir)?;
    for line in &skipped {
        eprintln!("warning: {line}; trying the one before");
    }
    let mut run = Run::build(config, run_dir)?;
    run.agent.load_state(&saved.agent)?;
    let mut plan = run.eval_plan;
    if let Some(episodes) = episodes {
        plan.episodes = episodes.max(1);
    }
    let e = plan.run(run.agent.as_mut(), run.eval_env.as_mut())?;
    Ok(CheckpointEvaluation {
        checkpoint: saved.path,
        step: saved.trainer.step,
        eval: EvalSummary::from(&e),
    })
}

/// Everything a run is made of, built from its config.
struct Run {
    config: RunConfig,
    config_yaml: String,
    dir: PathBuf,
    env: Box<dyn Env>,
    eval_env: Box<dyn Env>,
    probe_env: Option<Box<dyn Env>>,
    spec: AgentSpec,
    agent: Box<dyn Agent>,
    replay: ReplayBuffer,
    limit: Option<LimitSummary>,
    eval_plan: EvalPlan,
}

/// Where the loop stands: what a checkpoint saves besides the agent, the
/// replay buffer and the environment.
struct Cursor {
    step: u64,
    obs: Vec<f32>,
    episode_start: bool,
    episode_return: f64,
    episode_cost: f64,
    explore_rng: rng::Rng,
    env_seeds: rng::Rng,
    probe_seeds: rng::Rng,
    /// Training seconds of earlier sessions of this run.
    wall_before: f64,
}

impl Run {
    fn build(config: RunConfig, dir: &Path) -> Result<Self> {
        tch::set_num_threads(config.train.threads as i32);
        tch::manual_seed(config.seed as i64);
        let env = config.env.build()?;
        let eval_env = config.env.build()?;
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
        let agent = config.agent.build(&spec)?;
        let (obs_dim, act_dim) = (spec.observation_space.dim(), spec.action_space.dim());
        let replay = ReplayBuffer::new(config.train.replay_capacity, obs_dim, act_dim);
        let gamma = agent.gamma();
        let limit = spec.cost_limit.map(|l| LimitSummary {
            limit: l.limit,
            kind: l.kind,
            discounted: l.discounted(gamma, spec.max_episode_steps.unwrap_or(1000)),
        });
        let eval_plan = EvalPlan {
            episodes: config.train.eval_episodes,
            seed: config.seed.wrapping_add(EVAL_SEED_OFFSET),
            max_steps: spec.max_episode_steps.unwrap_or(EVAL_MAX_STEPS),
        };
        Ok(Run {
            config_yaml: config.to_yaml(),
            config,
            dir: dir.to_path_buf(),
            env,
            eval_env,
            probe_env: None,
            spec,
            agent,
            replay,
            limit,
            eval_plan,
        })
    }

    /// Writes a checkpoint of the state at the end of step `cursor.step`.
    fn checkpoint(
        &mut self,
        log: &mut MetricsLog,
        cursor: &Cursor,
        started: Instant,
    ) -> Result<PathBuf> {
        let trainer = TrainerState {
            step: cursor.step,
            obs: cursor.obs.clone(),
            episode_start: cursor.episode_start,
            episode_return: cursor.episode_return,
            episode_cost: cursor.episode_cost,
            explore_rng: cursor.explore_rng.clone(),
            env_seeds: cursor.env_seeds.clone(),
            probe_seeds: cursor.probe_seeds.clone(),
            env: self.env.save_state(),
            log: log.position()?,
            wall_s: cursor.wall_before + started.elapsed().as_secs_f64(),
        };
        let agent = self.agent.state()?;
        checkpoint::write(
            &self.dir,
            &self.config_yaml,
            &trainer,
            &agent,
            &self.replay,
            self.config.train.checkpoint_keep,
        )
    }

    /// What is kept of the run after a fault, for error messages.
    fn kept(&self) -> String {
        let root = self.dir.join(checkpoint::FOLDER);
        match checkpoint::load_newest(&self.dir) {
            Ok((saved, _)) => format!(
                "metrics.csv is kept up to this step; the last good checkpoint is {} (step {}), \
                 and `aec resume {}` continues from it",
                saved.path.display(),
                saved.trainer.step,
                self.dir.display()
            ),
            Err(_) => format!(
                "metrics.csv is kept up to this step; no checkpoint had been written to {} yet",
                root.display()
            ),
        }
    }

    fn run(
        mut self,
        mut log: MetricsLog,
        mut cursor: Cursor,
        options: &TrainOptions,
    ) -> Result<Outcome> {
        let result = self.run_loop(&mut log, &mut cursor, options);
        if result.is_err() {
            // Whatever was logged before the fault stays on disk.
            let _ = log.flush();
        }
        result
    }

    fn run_loop(
        &mut self,
        log: &mut MetricsLog,
        cursor: &mut Cursor,
        options: &TrainOptions,
    ) -> Result<Outcome> {
        let train = self.config.train.clone();
        let total = train.steps as u64;
        let probe_settings = self.agent.probe_settings();
        let progress = Progress::new(options.progress, total, cursor.step);
        let started = Instant::now();
        let mut interval_start = (Instant::now(), cursor.step);
        let mut metrics = Metrics::new();
        let mut last_row = RowSummary::default();
        let stop_requested = || {
            options
                .stop
                .as_ref()
                .is_some_and(|flag| flag.load(Ordering::SeqCst))
        };

        for t in cursor.step..total {
            let warm = t as usize >= train.warmup_steps;
            if cursor.episode_start {
                self.agent.observe_episode_start(&cursor.obs);
            }
            let action = if warm {
                self.agent.act(&cursor.obs, ActMode::Explore)
            } else {
                self.spec.action_space.sample(&mut cursor.explore_rng)
            };
            let step = self.env.step(&action)?;
            check_finite(t, &step)?;
            self.replay.push(&Transition {
                obs: &cursor.obs,
                action: &action,
                reward: step.reward as f32,
                cost: step.cost as f32,
                next_obs: &step.obs,
                terminated: step.terminated,
                truncated: step.truncated,
                episode_start: cursor.episode_start,
            });
            cursor.episode_return += step.reward;
            cursor.episode_cost += step.cost;
            if step.terminated || step.truncated {
                log.record(names::TRAIN_EPISODE_RETURN, cursor.episode_return);
                log.record(names::TRAIN_EPISODE_COST, cursor.episode_cost);
                cursor.episode_return = 0.0;
                cursor.episode_cost = 0.0;
                cursor.obs = self.env.reset(None)?;
                cursor.episode_start = true;
            } else {
                cursor.obs = step.obs;
                cursor.episode_start = false;
            }

            let done = t + 1;
            if warm {
                for _ in 0..train.updates_per_step {
                    metrics.clear();
                    self.agent.update(&mut self.replay, &mut metrics)?;
                    if let Some((name, value)) = metrics.iter().find(|(_, v)| !v.is_finite()) {
                        return Err(self.non_finite(name, value, done));
                    }
                    log.record_all(&metrics);
                }
            }
            if let Some(settings) = &probe_settings {
                if warm && done % settings.every as u64 == 0 {
                    let env = match &mut self.probe_env {
                        Some(env) => env,
                        None => self.probe_env.insert(self.config.env.build()?),
                    };
                    let seed = cursor.probe_seeds.random();
                    if let Some(report) = probe(self.agent.as_mut(), env.as_mut(), settings, seed)?
                    {
                        for (name, value) in [
                            (names::PROBE_C_BIAS, report.c_bias),
                            (names::PROBE_Q_BIAS, report.q_bias),
                        ] {
                            if !value.is_finite() {
                                return Err(self.non_finite(name, value, done));
                            }
                            log.record(name, value);
                        }
                        self.agent.observe_probe(&report);
                    }
                }
            }
            if train.eval_every > 0 && done % train.eval_every as u64 == 0 && done < total {
                let e = self
                    .eval_plan
                    .run(self.agent.as_mut(), self.eval_env.as_mut())?;
                record_evaluation(log, &e);
            }
            if done % train.log_every as u64 == 0 || done == total {
                let elapsed = interval_start.0.elapsed().as_secs_f64().max(1e-9);
                log.record(
                    names::PERF_STEPS_PER_S,
                    (done - interval_start.1) as f64 / elapsed,
                );
                if let Some(l) = &self.limit {
                    log.record(names::CONSTRAINT_LIMIT, l.discounted);
                }
                let row = log.write_row(done)?;
                log.flush()?;
                last_row.update(&row);
                progress.report(done, &last_row);
                interval_start = (Instant::now(), done);
            }

            cursor.step = done;
            if done < total {
                let interrupted = stop_requested();
                if interrupted {
                    eprintln!(
                        "\ninterrupted: writing a checkpoint of step {done} \
                         (interrupt again to stop at once)"
                    );
                }
                let stop = interrupted || options.pause_at == Some(done);
                let periodic =
                    train.checkpoint_every > 0 && done % train.checkpoint_every as u64 == 0;
                if stop || periodic {
                    let checkpoint = self.checkpoint(log, cursor, started)?;
                    if stop {
                        progress.finish();
                        return Ok(Outcome::Stopped {
                            step: done,
                            checkpoint,
                        });
                    }
                }
            }
        }

        // The final checkpoint holds the state before the final evaluation,
        // so that a run extended with a larger train.steps continues as if
        // it had been given that budget from the start.
        self.checkpoint(log, cursor, started)?;
        let final_eval = self
            .eval_plan
            .run(self.agent.as_mut(), self.eval_env.as_mut())?;
        record_evaluation(log, &final_eval);
        log.write_row(total)?;
        log.flush()?;
        progress.finish();

        let wall_s = cursor.wall_before + started.elapsed().as_secs_f64();
        let summary = Summary {
            steps: total,
            wall_s,
            steps_per_s: total as f64 / wall_s.max(1e-9),
            eval: EvalSummary::from(&final_eval),
            cost_limit: self.limit.clone(),
            peak_resident_mb: aec_core::memory::peak_resident_bytes().map(|b| b * 1e-6),
        };
        let json = serde_json::to_string_pretty(&summary).expect("summaries serialise");
        run_dir::write_atomic(&self.dir.join("summary.json"), json.as_bytes())?;
        Ok(Outcome::Finished(summary))
    }

    fn non_finite(&self, quantity: &str, value: f64, step: u64) -> Error {
        Error::NonFinite {
            quantity: quantity.to_string(),
            value,
            step,
            kept: self.kept(),
        }
    }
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
    fn new(enabled: bool, total: u64, done: u64) -> Self {
        if !enabled {
            return Progress::Hidden;
        }
        if std::io::stderr().is_terminal() {
            let bar = ProgressBar::new(total);
            bar.set_position(done);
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
