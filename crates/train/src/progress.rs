//! What a run shows while it trains: a bar on a terminal, a line per log
//! row elsewhere.
//!
//! The line puts the cost on the limit's own measure, for the policy the
//! limit is judged on: the stochastic (training) policy's evaluation, its
//! discounted cost return for a discounted limit and its cost per episode
//! for a per-episode budget, beside the limit (`disc. cost 8.68 / 10`).
//! Training episodes' costs are undiscounted and labelled so.

use std::collections::HashMap;
use std::io::IsTerminal;

use aec_core::metrics::names;
use aec_core::{CostLimit, LimitKind};
use indicatif::{ProgressBar, ProgressStyle};

/// The latest values shown by the progress display.
#[derive(Debug, Default)]
pub(crate) struct RowSummary {
    steps_per_s: Option<f64>,
    episode_return: Option<f64>,
    episode_cost: Option<f64>,
    /// The deterministic policy's evaluation return.
    eval_return: Option<f64>,
    stochastic_return: Option<f64>,
    stochastic_cost: Option<f64>,
    stochastic_discounted_cost: Option<f64>,
    beta: Option<f64>,
    /// The task's limit, if it has one.
    limit: Option<CostLimit>,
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
        keep(&mut self.stochastic_return, names::EVAL_STOCHASTIC_RETURN);
        keep(&mut self.stochastic_cost, names::EVAL_STOCHASTIC_COST);
        keep(
            &mut self.stochastic_discounted_cost,
            names::EVAL_STOCHASTIC_DISCOUNTED_COST,
        );
        keep(&mut self.beta, names::CONSTRAINT_BETA);
    }

    /// Sets the limit the line compares the evaluation's cost with.
    pub fn set_limit(&mut self, limit: CostLimit) {
        self.limit = Some(limit);
    }

    fn describe(&self) -> String {
        let show = |v: Option<f64>| v.map_or("-".to_string(), |v| format!("{v:.1}"));
        let mut line = format!(
            "{} steps/s | train return {} cost/episode {} | eval (stochastic) return {} ",
            self.steps_per_s
                .map_or("-".to_string(), |v| format!("{v:.0}")),
            show(self.episode_return),
            show(self.episode_cost),
            show(self.stochastic_return),
        );
        match &self.limit {
            Some(limit) if limit.kind == LimitKind::Discounted => {
                let cost = self
                    .stochastic_discounted_cost
                    .map_or("-".to_string(), |v| format!("{v:.2}"));
                line.push_str(&format!(
                    "disc. cost {cost} / {} (γ {})",
                    limit.limit,
                    limit.discount().unwrap_or_default()
                ));
            }
            Some(limit) => line.push_str(&format!(
                "cost/episode {} / {}",
                show(self.stochastic_cost),
                limit.limit
            )),
            None => line.push_str(&format!("cost/episode {}", show(self.stochastic_cost))),
        }
        line.push_str(&format!(
            " | eval (deterministic) return {}",
            show(self.eval_return)
        ));
        if let Some(beta) = self.beta {
            line.push_str(&format!(" | beta {beta:.2}"));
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

#[cfg(test)]
mod tests {
    use super::*;

    fn row(pairs: &[(&str, f64)]) -> HashMap<String, f64> {
        pairs.iter().map(|(k, v)| (k.to_string(), *v)).collect()
    }

    #[test]
    fn a_discounted_limit_is_compared_with_the_stochastic_policys_discounted_cost() {
        let mut summary = RowSummary::default();
        summary.set_limit(CostLimit::discounted(10.0, 0.95));
        summary.update(&row(&[
            (names::TRAIN_EPISODE_COST, 1060.9),
            (names::EVAL_RETURN, -771.7),
            (names::EVAL_COST, 895.0),
            (names::EVAL_DISCOUNTED_COST, 7.5),
            (names::EVAL_STOCHASTIC_RETURN, -500.0),
            (names::EVAL_STOCHASTIC_COST, 623.7),
            (names::EVAL_STOCHASTIC_DISCOUNTED_COST, 8.684),
        ]));
        let line = summary.describe();
        assert!(line.contains("disc. cost 8.68 / 10 (γ 0.95)"), "{line}");
        assert!(line.contains("eval (stochastic) return -500.0"), "{line}");
        assert!(
            line.contains("eval (deterministic) return -771.7"),
            "{line}"
        );
        assert!(
            line.contains("train return - cost/episode 1060.9"),
            "{line}"
        );
        // Neither undiscounted evaluation cost appears beside the limit.
        assert!(!line.contains("895.0") && !line.contains("623.7"), "{line}");
    }

    #[test]
    fn a_per_episode_budget_is_compared_with_the_stochastic_policys_cost_per_episode() {
        let mut summary = RowSummary::default();
        summary.set_limit(CostLimit::per_episode(25.0));
        summary.update(&row(&[
            (names::EVAL_COST, 40.0),
            (names::EVAL_STOCHASTIC_COST, 12.0),
            (names::EVAL_STOCHASTIC_DISCOUNTED_COST, 3.0),
        ]));
        let line = summary.describe();
        assert!(line.contains("cost/episode 12.0 / 25"), "{line}");
        assert!(!line.contains("disc."), "{line}");
    }
}
