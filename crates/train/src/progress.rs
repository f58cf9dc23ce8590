//! What a run shows while it trains: a bar on a terminal, a line per log
//! row elsewhere.

use std::collections::HashMap;
use std::io::IsTerminal;

use aec_core::metrics::names;
use indicatif::{ProgressBar, ProgressStyle};

/// The latest values shown by the progress display.
#[derive(Debug, Default)]
pub(crate) struct RowSummary {
    steps_per_s: Option<f64>,
    episode_return: Option<f64>,
    episode_cost: Option<f64>,
    eval_return: Option<f64>,
    eval_cost: Option<f64>,
    stochastic_cost: Option<f64>,
    beta: Option<f64>,
    /// The limit and what it bounds, e.g. "50 per episode".
    limit: Option<String>,
}

impl RowSummary {
    pub fn update(&mut self, row: &HashMap<String, f64>) {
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
        keep(&mut self.stochastic_cost, names::EVAL_STOCHASTIC_COST);
        keep(&mut self.beta, names::CONSTRAINT_BETA);
    }

    /// Sets the limit shown at the end of the line.
    pub fn set_limit(&mut self, limit: String) {
        self.limit = Some(limit);
    }

    fn describe(&self) -> String {
        let show = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.1}"));
        let mut line = format!(
            "{} steps/s | return {} | cost {} | eval return {} cost {} (stochastic {})",
            self.steps_per_s
                .map_or("-".to_string(), |v| format!("{v:.0}")),
            show(self.episode_return),
            show(self.episode_cost),
            show(self.eval_return),
            show(self.eval_cost),
            show(self.stochastic_cost),
        );
        if let Some(beta) = self.beta {
            line.push_str(&format!(" | beta {beta:.2}"));
        }
        if let Some(limit) = &self.limit {
            line.push_str(&format!(" | limit {limit}"));
        }
        line
    }
}

/// A progress bar on a terminal; one line per log row elsewhere (CI logs).
#[derive(Debug)]
pub(crate) enum Progress {
    Hidden,
    Bar(ProgressBar),
    Lines { total: u64 },
}

impl Progress {
    pub fn new(enabled: bool, total: u64, done: u64) -> Self {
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

    pub fn report(&self, done: u64, row: &RowSummary) {
        match self {
            Progress::Hidden => {}
            Progress::Bar(bar) => {
                bar.set_position(done);
                bar.set_message(row.describe());
            }
            Progress::Lines { total } => eprintln!("step {done}/{total} | {}", row.describe()),
        }
    }

    pub fn finish(&self) {
        if let Progress::Bar(bar) = self {
            bar.finish();
        }
    }
}
