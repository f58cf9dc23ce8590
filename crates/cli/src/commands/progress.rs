//! The local pool's display: bars on a terminal (one for the grid, one per
//! running run), redrawn four times a second; lines in a log otherwise
//! ([`aec_lab::grid::local::LogProgress`]).

use std::collections::HashMap;
use std::io::IsTerminal as _;

use aec_lab::grid::local::{LogProgress, PoolCounts, PoolProgress};
use indicatif::{MultiProgress, ProgressBar, ProgressDrawTarget, ProgressStyle};

/// The display for this process's stderr.
pub fn for_stderr() -> Box<dyn PoolProgress> {
    if std::io::stderr().is_terminal() {
        Box::new(Bars::new())
    } else {
        Box::new(LogProgress::default())
    }
}

/// Bars on a terminal.
struct Bars {
    multi: MultiProgress,
    overall: Option<ProgressBar>,
    runs: HashMap<String, ProgressBar>,
    style: ProgressStyle,
}

impl Bars {
    fn new() -> Self {
        Bars {
            multi: MultiProgress::with_draw_target(ProgressDrawTarget::stderr_with_hz(4)),
            overall: None,
            runs: HashMap::new(),
            style: ProgressStyle::with_template("{prefix:<40} [{bar:24}] {pos}/{len}  {msg}")
                .expect("valid template")
                .progress_chars("=> "),
        }
    }
}

impl PoolProgress for Bars {
    fn say(&mut self, line: &str) {
        let _ = self.multi.println(line);
    }

    fn begin(&mut self, total: usize, done: usize) {
        let overall = self.multi.add(ProgressBar::new(total as u64));
        overall.set_style(
            ProgressStyle::with_template("{prefix} [{bar:24}] {pos}/{len} done  {msg}")
                .expect("valid template")
                .progress_chars("=> "),
        );
        overall.set_prefix("grid");
        overall.set_position(done as u64);
        self.overall = Some(overall);
    }

    fn run_started(&mut self, id: &str, steps: u64) {
        let bar = self.multi.add(ProgressBar::new(steps));
        bar.set_style(self.style.clone());
        bar.set_prefix(id.to_string());
        self.runs.insert(id.to_string(), bar);
    }

    fn run_progress(&mut self, id: &str, step: u64, message: &str) {
        if let Some(bar) = self.runs.get(id) {
            bar.set_position(step);
            bar.set_message(message.to_string());
        }
    }

    fn run_ended(&mut self, id: &str) {
        if let Some(bar) = self.runs.remove(id) {
            self.multi.remove(&bar);
        }
    }

    fn counts(&mut self, counts: &PoolCounts) {
        if let Some(overall) = &self.overall {
            overall.set_position(counts.done as u64);
            overall.set_message(format!(
                "running {}, waiting {}, failed {}",
                counts.running, counts.waiting, counts.failed
            ));
        }
    }

    fn end(&mut self, counts: &PoolCounts) {
        if let Some(overall) = self.overall.take() {
            overall.set_message(format!("failed {}", counts.failed));
            overall.finish_and_clear();
        }
    }
}
