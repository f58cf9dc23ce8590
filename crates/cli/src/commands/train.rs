//! `aec train [CONFIG] [--set k=v]… [--out DIR]`, `aec resume RUN_DIR` and
//! `aec eval RUN_DIR`.

use std::path::{Path, PathBuf};

use aec_lab::run::{self, ConfigSource, Session};
use aec_train::Outcome;

use super::Overrides;

/// `aec train`.
#[derive(Debug, clap::Args)]
pub struct TrainArgs {
    /// A run config (YAML).
    pub config: Option<PathBuf>,
    #[command(flatten)]
    pub overrides: Overrides,
    /// The run directory (default: runs/<preset>-<env>-<UTC time>, with a -2, -3, … suffix if taken).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the resolved config and exit without training.
    #[arg(long)]
    pub dry_run: bool,
    /// No progress output.
    #[arg(long)]
    pub quiet: bool,
    /// Write a checkpoint after this many steps and stop, as Ctrl-C
    /// does; `aec resume` continues.
    #[arg(long, value_name = "STEP")]
    pub pause_at: Option<u64>,
}

/// `aec resume`.
#[derive(Debug, clap::Args)]
pub struct ResumeArgs {
    /// The run directory.
    pub run_dir: PathBuf,
    #[command(flatten)]
    pub overrides: Overrides,
    /// No progress output.
    #[arg(long)]
    pub quiet: bool,
    /// Stop again, with a checkpoint, after this many steps in total.
    #[arg(long, value_name = "STEP")]
    pub pause_at: Option<u64>,
}

/// `aec eval`.
#[derive(Debug, clap::Args)]
pub struct EvalArgs {
    /// The run directory.
    pub run_dir: PathBuf,
    /// Episodes (default: the run's train.eval_episodes, or 1 with
    /// --video); at least 1.
    #[arg(long)]
    pub episodes: Option<usize>,
    /// Record the episodes into this video: FILE.gif (written in Rust) or
    /// FILE.mp4 (through ffmpeg, which must be on PATH). Each frame carries
    /// the episode, step, return and cost so far.
    #[arg(long, value_name = "FILE")]
    pub video: Option<PathBuf>,
    /// Width and height of a native task's drawn frames, in pixels
    /// (gymnasium's frames keep their own size).
    #[arg(long, value_name = "PIXELS", default_value_t = 320, requires = "video")]
    pub video_size: u32,
    /// Keep every K-th step's frame (default: every step up to 50 steps a
    /// second of simulated time, so every third of MuJoCo's 125).
    #[arg(long, value_name = "K", requires = "video")]
    pub frame_every: Option<usize>,
    /// Playback speed against simulated time (1: real time).
    #[arg(long, value_name = "X", default_value_t = 1.0, requires = "video")]
    pub speed: f64,
    /// The checkpoint of this step instead of the newest.
    #[arg(long, value_name = "STEP")]
    pub checkpoint: Option<u64>,
    /// Whose actions: sampled from the stochastic policy, on which the
    /// limit is judged, or the deterministic policy's mode.
    #[arg(long, value_enum, default_value_t = super::PolicyArg::Stochastic)]
    pub policy: super::PolicyArg,
}

/// Loads the config (or the embedded default), trains, prints the summary.
pub fn train(args: TrainArgs) -> anyhow::Result<()> {
    let source = args
        .config
        .as_deref()
        .map_or(ConfigSource::Default, ConfigSource::File);
    let overrides = &args.overrides.set;
    if args.dry_run {
        out!("{}", source.load(overrides)?.to_yaml().trim_end());
        return Ok(());
    }
    let session = Session {
        quiet: args.quiet,
        pause_at: args.pause_at,
    };
    let (run_dir, outcome) = run::train(source, overrides, args.out, |dir| {
        run::options(dir, session)
    })?;
    report(&run_dir, &outcome)
}

/// Continues the run and prints how it ended.
pub fn resume(args: ResumeArgs) -> anyhow::Result<()> {
    let session = Session {
        quiet: args.quiet,
        pause_at: args.pause_at,
    };
    let outcome = run::resume(run::options(&args.run_dir, session), &args.overrides.set)?;
    report(&args.run_dir, &outcome)
}

/// Evaluates a checkpoint and prints the result as JSON.
pub fn eval(args: EvalArgs) -> anyhow::Result<()> {
    let result = run::evaluate(
        &args.run_dir,
        aec_train::EvalRequest {
            episodes: args.episodes,
            checkpoint: args.checkpoint,
            stochastic: aec_train::Policy::from(args.policy).is_stochastic(),
            video: args.video.map(|path| {
                let settings = aec_video::VideoSettings {
                    scene_size: args.video_size,
                    frame_every: args.frame_every,
                    speed: args.speed,
                };
                (path, settings)
            }),
        },
    )?;
    out!("{}", serde_json::to_string_pretty(&result)?);
    Ok(())
}

/// Prints the summary of a finished run, or how to continue a stopped one.
pub fn report(run_dir: &Path, outcome: &Outcome) -> anyhow::Result<()> {
    if let Some(message) = outcome.how_to_continue(run_dir) {
        eprintln!("{message}");
    }
    out!(
        "{}",
        serde_json::to_string_pretty(&run::outcome_json(outcome))?
    );
    Ok(())
}
