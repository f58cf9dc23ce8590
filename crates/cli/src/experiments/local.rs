//! The local backend: a pool of `aec grid exec` worker processes, one run
//! each, with threads budgeted so that workers × `train.threads` ≤ cores.
//! One display shows the grid and every running run; Ctrl-C or SIGTERM
//! stops every worker with a checkpoint.

use std::collections::VecDeque;
use std::io::IsTerminal as _;
use std::os::unix::process::CommandExt as _;
use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::sync::atomic::Ordering;
use std::time::{Duration, Instant};

use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};

use super::manifest::{Manifest, RunState};
use super::run_state;

/// How many workers, from the command line.
#[derive(Clone, Copy, Debug)]
pub struct PoolOptions {
    pub workers: Option<usize>,
    /// Run even when workers × threads exceed the cores.
    pub oversubscribe: bool,
}

/// How a pool ended.
#[derive(Debug, Default)]
pub struct PoolOutcome {
    pub done: usize,
    pub failed: Vec<String>,
    /// Stopped by a signal with a checkpoint, or never started because of it.
    pub interrupted: usize,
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
             set `train.threads: {cores}` or lower in the grid's `set`, or pass --oversubscribe"
        );
    }
    match requested {
        Some(0) => anyhow::bail!("--workers 0: give at least 1"),
        Some(n) if n * threads > cores && !oversubscribe => anyhow::bail!(
            "--workers {n} × train.threads {threads} = {} threads, but this machine has {cores} cores \
             ({advice}); use --workers {}, or lower train.threads in the grid's `set`, or pass \
             --oversubscribe to run them anyway",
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
    bar: ProgressBar,
    last_eval: (Option<String>, Option<String>),
    started: Instant,
}

/// Runs every unfinished run of `manifest` (in `grid_dir`) in a pool of
/// worker processes of the current executable, writing the manifest as
/// states change.
pub fn run(
    grid_dir: &Path,
    manifest: &mut Manifest,
    options: PoolOptions,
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
    let exe = std::env::current_exe()?;
    let terminal = std::io::stderr().is_terminal();
    let multi = MultiProgress::with_draw_target(if terminal {
        ProgressDrawTarget::stderr_with_hz(4)
    } else {
        ProgressDrawTarget::hidden()
    });
    let say = |line: String| {
        if terminal {
            let _ = multi.println(line);
        } else {
            eprintln!("{line}");
        }
    };
    say(format!(
        "grid {}: {total} runs, {} done, {} to run with {workers} worker(s) × {threads} thread(s) on {cores} cores",
        manifest.name,
        outcome.done,
        queue.len()
    ));
    let overall = multi.add(ProgressBar::new(total as u64));
    overall.set_style(
        ProgressStyle::with_template("{prefix} [{bar:24}] {pos}/{len} done  {msg}")
            .expect("valid template")
            .progress_chars("=> "),
    );
    overall.set_prefix("grid");
    overall.set_position(outcome.done as u64);
    let run_style = ProgressStyle::with_template("{prefix:<40} [{bar:24}] {pos}/{len}  {msg}")
        .expect("valid template")
        .progress_chars("=> ");

    let stop = aec_train::stop_on_signals();
    let mut forwarded = false;
    let mut running: Vec<Worker> = Vec::new();
    let mut last_report = Instant::now();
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
            let child = Command::new(&exe)
                .args(["grid", "exec"])
                .arg(grid_dir)
                .arg(&entry.id)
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
            let bar = multi.add(ProgressBar::new(entry.steps));
            bar.set_style(run_style.clone());
            bar.set_prefix(entry.id.clone());
            say(format!("{action} {}", entry.id));
            outcome.ran += 1;
            running.push(Worker {
                index,
                child,
                bar,
                last_eval: (None, None),
                started: Instant::now(),
            });
            manifest.write(grid_dir)?;
        }
        if stop.load(Ordering::SeqCst) && !forwarded {
            forwarded = true;
            say(format!(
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
                    update_bar(&grid_dir.join(&manifest.runs[worker.index].id), &mut worker);
                    still.push(worker);
                }
                Some(status) => {
                    changed = true;
                    let entry = &mut manifest.runs[worker.index];
                    entry.pid = None;
                    let dir = grid_dir.join(&entry.id);
                    let seen = run_state::observe(&dir, &entry.config_hash);
                    multi.remove(&worker.bar);
                    let took = duration(worker.started.elapsed());
                    match seen.state {
                        RunState::Done => {
                            entry.state = RunState::Done;
                            outcome.done += 1;
                            say(format!("done {} in {took}: {}", entry.id, final_eval(&dir)));
                        }
                        RunState::Interrupted | RunState::Pending if status.success() => {
                            entry.state = seen.state;
                            outcome.interrupted += 1;
                            say(format!(
                                "stopped {} at step {}",
                                entry.id,
                                seen.step.unwrap_or(0)
                            ));
                        }
                        _ => {
                            entry.state = RunState::Failed;
                            outcome.failed.push(entry.id.clone());
                            say(format!(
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
        overall.set_position(outcome.done as u64);
        overall.set_message(format!(
            "running {}, waiting {}, failed {}",
            running.len(),
            queue.len(),
            outcome.failed.len()
        ));
        if !terminal && last_report.elapsed() > Duration::from_secs(60) && !running.is_empty() {
            last_report = Instant::now();
            let lines: Vec<String> = running
                .iter()
                .map(|w| {
                    format!(
                        "  {} {}/{} {}",
                        manifest.runs[w.index].id,
                        w.bar.position(),
                        w.bar.length().unwrap_or(0),
                        w.bar.message()
                    )
                })
                .collect();
            eprintln!(
                "grid: {}/{total} done, {} running, {} waiting, {} failed\n{}",
                outcome.done,
                running.len(),
                queue.len(),
                outcome.failed.len(),
                lines.join("\n")
            );
        }
        if running.is_empty() && (queue.is_empty() || stop.load(Ordering::SeqCst)) {
            break;
        }
        std::thread::sleep(Duration::from_millis(250));
    }
    overall.set_message(format!("failed {}", outcome.failed.len()));
    overall.finish_and_clear();
    outcome.not_started = queue.len();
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

/// The running run's step, speed and latest return and cost, from the
/// tail of its `metrics.csv`.
fn update_bar(dir: &Path, worker: &mut Worker) {
    let Some(row) = run_state::last_metrics_row(dir) else {
        return;
    };
    let value = |name: &str| row.get(name).filter(|v| !v.is_empty()).cloned();
    if let Some(step) = value("step").and_then(|s| s.parse().ok()) {
        worker.bar.set_position(step);
    }
    if let Some(r) = value("eval/return") {
        worker.last_eval.0 = Some(r);
    }
    if let Some(c) = value("eval/cost") {
        worker.last_eval.1 = Some(c);
    }
    let short = |v: &Option<String>| {
        v.as_ref()
            .and_then(|t| t.parse::<f64>().ok())
            .map_or("-".to_string(), |x| format!("{x:.1}"))
    };
    let speed = value("perf/steps_per_s")
        .and_then(|t| t.parse::<f64>().ok())
        .map_or("-".into(), |x| format!("{x:.0}"));
    worker.bar.set_message(format!(
        "{speed} steps/s | eval return {} | eval cost {}",
        short(&worker.last_eval.0),
        short(&worker.last_eval.1)
    ));
}

/// `return 512.3 ± 4.1, cost 3.0 ± 1.2` from `dir/summary.json`.
fn final_eval(dir: &Path) -> String {
    let Some(summary) = super::curves::read_summary(dir) else {
        return "no summary".into();
    };
    let get = |k: &str| summary["eval"][k].as_f64().unwrap_or(f64::NAN);
    format!(
        "eval return {:.1} ± {:.1}, cost {:.1} ± {:.1}",
        get("return_mean"),
        get("return_std"),
        get("cost_mean"),
        get("cost_std")
    )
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
