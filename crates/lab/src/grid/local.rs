//! The local backend: a pool of worker processes ([`super::WorkerProgram`]),
//! one run each, with threads budgeted so that workers × `train.threads` ≤
//! cores. The pool tells a [`PoolProgress`] what happens (the CLI draws
//! bars on a terminal; [`LogProgress`] writes lines); Ctrl-C or SIGTERM
//! stops every worker with a checkpoint.

use std::collections::{BTreeMap, VecDeque};
use std::os::unix::process::CommandExt as _;
use std::path::Path;
use std::process::{Child, Stdio};
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use aec_core::metrics::names;

use super::manifest::{Manifest, RunState};
use super::{run_state, WorkerProgram};

/// What a pool tells its display as it goes. Every method but [`say`]
/// has a default that ignores it.
///
/// [`say`]: PoolProgress::say
pub trait PoolProgress {
    /// A line for the user: the pool's plan, a run started, done, stopped
    /// or failed.
    fn say(&mut self, line: &str);
    /// The pool starts: `total` runs, `done` of them finished already.
    fn begin(&mut self, _total: usize, _done: usize) {}
    /// A worker took run `id` of `steps` steps.
    fn run_started(&mut self, _id: &str, _steps: u64) {}
    /// Run `id` logged `step`; `message` holds its speed and latest
    /// evaluation.
    fn run_progress(&mut self, _id: &str, _step: u64, _message: &str) {}
    /// Run `id`'s worker exited.
    fn run_ended(&mut self, _id: &str) {}
    /// The pool's counts, after every poll (four times a second).
    fn counts(&mut self, _counts: &PoolCounts) {}
    /// The pool is done.
    fn end(&mut self, _counts: &PoolCounts) {}
}

/// The pool's runs by state, as it polls its workers.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct PoolCounts {
    /// Runs in the grid.
    pub total: usize,
    /// Runs finished.
    pub done: usize,
    /// Runs a worker is training.
    pub running: usize,
    /// Runs queued for a worker.
    pub waiting: usize,
    /// Runs that failed.
    pub failed: usize,
}

/// Progress as lines on stderr: each event, and once a minute every
/// running run's step, speed and latest evaluation (for a log file, where
/// bars cannot redraw).
#[derive(Debug)]
pub struct LogProgress {
    every: Duration,
    last_report: Instant,
    /// Running runs: (step, steps, message).
    running: BTreeMap<String, (u64, u64, String)>,
}

impl Default for LogProgress {
    fn default() -> Self {
        LogProgress {
            every: Duration::from_secs(60),
            last_report: Instant::now(),
            running: BTreeMap::new(),
        }
    }
}

impl PoolProgress for LogProgress {
    fn say(&mut self, line: &str) {
        eprintln!("{line}");
    }

    fn run_started(&mut self, id: &str, steps: u64) {
        self.running
            .insert(id.to_string(), (0, steps, String::new()));
    }

    fn run_progress(&mut self, id: &str, step: u64, message: &str) {
        if let Some(run) = self.running.get_mut(id) {
            run.0 = step;
            run.2 = message.to_string();
        }
    }

    fn run_ended(&mut self, id: &str) {
        self.running.remove(id);
    }

    fn counts(&mut self, counts: &PoolCounts) {
        if self.last_report.elapsed() <= self.every || self.running.is_empty() {
            return;
        }
        self.last_report = Instant::now();
        let lines: Vec<String> = self
            .running
            .iter()
            .map(|(id, (step, steps, message))| format!("  {id} {step}/{steps} {message}"))
            .collect();
        eprintln!(
            "grid: {}/{} done, {} running, {} waiting, {} failed\n{}",
            counts.done,
            counts.total,
            counts.running,
            counts.waiting,
            counts.failed,
            lines.join("\n")
        );
    }
}

/// How many workers.
#[derive(Clone, Copy, Debug)]
pub struct PoolOptions {
    /// Runs at once (default: cores / `train.threads`).
    pub workers: Option<usize>,
    /// Run even when workers × threads exceed the cores.
    pub oversubscribe: bool,
}

/// How a pool ended.
#[derive(Debug, Default)]
pub struct PoolOutcome {
    /// Runs finished, before or during this call.
    pub done: usize,
    /// The ids of the runs that failed.
    pub failed: Vec<String>,
    /// Stopped by a signal with a checkpoint, or never started because of it.
    pub interrupted: usize,
    /// Runs left in the queue when a signal stopped the pool.
    pub not_started: usize,
    /// Runs this call started or resumed.
    pub ran: usize,
}

/// The number of workers for runs of `threads` threads each on `cores`
/// cores: the requested number if it fits (or `oversubscribe`), else an
/// error that says what fits.
pub fn budget_workers(
    requested: Option<usize>,
    threads: usize,
    cores: usize,
    oversubscribe: bool,
) -> anyhow::Result<usize> {
    let advice = "a libtorch step ran about 100x slower with its threads contending for cores";
    if threads > cores && !oversubscribe {
        anyhow::bail!(
            "the grid's runs use train.threads = {threads}, but this machine has {cores} cores ({advice}); \
             set `train.threads: {cores}` or lower in the grid's `set`, or oversubscribe"
        );
    }
    match requested {
        Some(0) => anyhow::bail!("workers 0: give at least 1"),
        Some(n) if n * threads > cores && !oversubscribe => anyhow::bail!(
            "workers {n} × train.threads {threads} = {} threads, but this machine has {cores} cores \
             ({advice}); use workers {}, or lower train.threads in the grid's `set`, or oversubscribe \
             to run them anyway",
            n * threads,
            (cores / threads).max(1)
        ),
        Some(n) => Ok(n),
        None => Ok((cores / threads).max(1)),
    }
}

/// The machine's cores, as the thread budget counts them.
pub fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |n| n.get())
}

struct Worker {
    index: usize,
    child: Child,
    last_eval: (Option<String>, Option<String>, Option<String>),
    started: Instant,
}

/// Runs every unfinished run of `manifest` (in `grid_dir`) in a pool of
/// `worker` processes, writing the manifest as states change.
pub fn run(
    grid_dir: &Path,
    manifest: &mut Manifest,
    worker: &WorkerProgram,
    options: PoolOptions,
    progress: &mut dyn PoolProgress,
) -> anyhow::Result<PoolOutcome> {
    std::fs::create_dir_all(grid_dir)?;
    // A second pool on this grid would run the same runs into the same
    // folders.
    let _lock = super::lock::PidLock::take(
        &grid_dir.join("grid.lock"),
        "another `aec grid` is running this grid",
    )?;
    let mut outcome = PoolOutcome::default();
    let mut queue: VecDeque<usize> = VecDeque::new();
    for (i, entry) in manifest.runs.iter_mut().enumerate() {
        let seen = run_state::observe(&grid_dir.join(&entry.id), &entry.config_hash);
        entry.state = seen.state;
        entry.pid = None;
        match seen.state {
            RunState::Done => outcome.done += 1,
            _ => queue.push_back(i),
        }
    }
    let total = manifest.runs.len();
    if queue.is_empty() {
        manifest.write(grid_dir)?;
        return Ok(outcome);
    }
    let threads = queue
        .iter()
        .map(|&i| manifest.runs[i].threads)
        .max()
        .unwrap_or(1);
    let cores = cores();
    let workers =
        budget_workers(options.workers, threads, cores, options.oversubscribe)?.min(queue.len());
    manifest.write(grid_dir)?;
    progress.say(&format!(
        "grid {}: {total} runs, {} done, {} to run with {workers} worker(s) × {threads} thread(s) on {cores} cores",
        manifest.name,
        outcome.done,
        queue.len()
    ));
    progress.begin(total, outcome.done);

    let stop = aec_train::stop_on_signals();
    let mut forwarded = false;
    let mut running: Vec<Worker> = Vec::new();
    loop {
        while running.len() < workers && !stop.load(Ordering::SeqCst) {
            let Some(index) = queue.pop_front() else {
                break;
            };
            let entry = &mut manifest.runs[index];
            let dir = grid_dir.join(&entry.id);
            std::fs::create_dir_all(&dir)?;
            let log = std::fs::OpenOptions::new()
                .create(true)
                .append(true)
                .open(dir.join(aec_train::run_dir::GRID_LOG))?;
            let action = if entry.state == RunState::Interrupted {
                "resume"
            } else {
                "start"
            };
            let child = worker
                .command(grid_dir, &entry.id)
                .stdin(Stdio::null())
                .stdout(log.try_clone()?)
                .stderr(log)
                // Its own process group: a Ctrl-C at the terminal reaches
                // this process only, which then stops each worker once (a
                // second signal would end a worker without its checkpoint).
                .process_group(0)
                .spawn()?;
            entry.state = RunState::Running;
            entry.pid = Some(child.id());
            progress.run_started(&entry.id, entry.steps);
            progress.say(&format!("{action} {}", entry.id));
            outcome.ran += 1;
            running.push(Worker {
                index,
                child,
                last_eval: (None, None, None),
                started: Instant::now(),
            });
            manifest.write(grid_dir)?;
        }
        if stop.load(Ordering::SeqCst) && !forwarded {
            forwarded = true;
            progress.say(&format!(
                "stopping: each of the {} running run(s) writes a checkpoint",
                running.len()
            ));
            for worker in &running {
                let _ = nix::sys::signal::kill(
                    nix::unistd::Pid::from_raw(worker.child.id() as i32),
                    nix::sys::signal::Signal::SIGTERM,
                );
            }
        }
        let mut changed = false;
        let mut still = Vec::new();
        for mut worker in running.drain(..) {
            match worker.child.try_wait()? {
                None => {
                    let id = &manifest.runs[worker.index].id;
                    if let Some((step, message)) = latest(&grid_dir.join(id), &mut worker) {
                        progress.run_progress(id, step, &message);
                    }
                    still.push(worker);
                }
                Some(status) => {
                    changed = true;
                    let entry = &mut manifest.runs[worker.index];
                    entry.pid = None;
                    let dir = grid_dir.join(&entry.id);
                    let seen = run_state::observe(&dir, &entry.config_hash);
                    progress.run_ended(&entry.id);
                    let took = duration(worker.started.elapsed());
                    match seen.state {
                        RunState::Done => {
                            entry.state = RunState::Done;
                            outcome.done += 1;
                            progress.say(&format!(
                                "done {} in {took}: {}",
                                entry.id,
                                final_eval(&dir)
                            ));
                        }
                        // While the pool stops, a worker the signal reached
                        // directly as well (`scancel`, a kill of every
                        // process) counts the pool's as its second and ends
                        // at once: its newest checkpoint is complete
                        // (written atomically), so it stopped, not failed.
                        RunState::Interrupted | RunState::Pending
                            if status.success() || stop.load(Ordering::SeqCst) =>
                        {
                            entry.state = seen.state;
                            outcome.interrupted += 1;
                            progress.say(&format!(
                                "stopped {} at step {}",
                                entry.id,
                                seen.step.unwrap_or(0)
                            ));
                        }
                        _ => {
                            entry.state = RunState::Failed;
                            outcome.failed.push(entry.id.clone());
                            progress.say(&format!(
                                "FAILED {} ({status}); the end of {}:\n{}",
                                entry.id,
                                dir.join(aec_train::run_dir::GRID_LOG).display(),
                                log_tail(&dir, 15)
                            ));
                        }
                    }
                }
            }
        }
        running = still;
        if changed {
            manifest.write(grid_dir)?;
        }
        progress.counts(&PoolCounts {
            total,
            done: outcome.done,
            running: running.len(),
            waiting: queue.len(),
            failed: outcome.failed.len(),
        });
        if running.is_empty() && (queue.is_empty() || stop.load(Ordering::SeqCst)) {
            break;
        }
        std::thread::sleep(Duration::from_millis(250));
    }
    outcome.not_started = queue.len();
    progress.end(&PoolCounts {
        total,
        done: outcome.done,
        running: 0,
        waiting: queue.len(),
        failed: outcome.failed.len(),
    });
    manifest.write(grid_dir)?;
    Ok(outcome)
}

/// `42 s`, `3.5 min`, `2.1 h`.
fn duration(elapsed: Duration) -> String {
    let s = elapsed.as_secs_f64();
    if s < 90.0 {
        format!("{s:.0} s")
    } else if s < 5400.0 {
        format!("{:.1} min", s / 60.0)
    } else {
        format!("{:.1} h", s / 3600.0)
    }
}

/// The running run's step, and its speed and latest return and cost, from
/// the tail of its `metrics.csv`.
fn latest(dir: &Path, worker: &mut Worker) -> Option<(u64, String)> {
    let row = run_state::last_metrics_row(dir)?;
    let value = |name: &str| row.get(name).filter(|v| !v.is_empty()).cloned();
    let step = value("step").and_then(|s| s.parse().ok())?;
    // The policy the limit is judged on, as every report shows it.
    let eval = names::eval_columns(true);
    if let Some(r) = value(eval.ret) {
        worker.last_eval.0 = Some(r);
    }
    if let Some(c) = value(eval.cost) {
        worker.last_eval.1 = Some(c);
    }
    if let Some(d) = value(eval.discounted_cost) {
        worker.last_eval.2 = Some(d);
    }
    let short = |v: &Option<String>| {
        v.as_ref()
            .and_then(|t| t.parse::<f64>().ok())
            .map_or("-".to_string(), |x| format!("{x:.1}"))
    };
    let speed = value(names::PERF_STEPS_PER_S)
        .and_then(|t| t.parse::<f64>().ok())
        .map_or("-".into(), |x| format!("{x:.0}"));
    let message = format!(
        "{speed} steps/s | eval (stochastic) return {} cost/episode {} disc. cost {}",
        short(&worker.last_eval.0),
        short(&worker.last_eval.1),
        short(&worker.last_eval.2)
    );
    Some((step, message))
}

/// The final evaluation from `dir/summary.json`, on the limit's measure
/// for the policy the limit is judged on ([`aec_train::Summary::verdict_line`]).
fn final_eval(dir: &Path) -> String {
    match aec_train::Summary::read(dir) {
        Ok(Some(summary)) => summary.verdict_line(),
        Ok(None) => "no summary".into(),
        Err(e) => format!("unreadable summary ({e})"),
    }
}

/// The last `lines` lines of a run's log, indented.
pub fn log_tail(dir: &Path, lines: usize) -> String {
    let text = std::fs::read_to_string(dir.join(aec_train::run_dir::GRID_LOG)).unwrap_or_default();
    let all: Vec<&str> = text.lines().collect();
    all[all.len().saturating_sub(lines)..]
        .iter()
        .map(|l| format!("    {l}"))
        .collect::<Vec<_>>()
        .join("\n")
}

#[cfg(test)]
mod tests {
    use super::duration;
    use std::time::Duration;

    #[test]
    fn durations_read_in_the_unit_that_fits() {
        assert_eq!(duration(Duration::from_secs(42)), "42 s");
        assert_eq!(duration(Duration::from_secs(210)), "3.5 min");
        assert_eq!(duration(Duration::from_secs(7560)), "2.1 h");
    }
}
