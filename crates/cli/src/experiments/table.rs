//! `aec table`: the paper's Table 1 layout from the final evaluations of a
//! grid's runs: algorithms as rows, tasks as columns with their limit,
//! reward and cost mean ± std over seeds, a mark where the mean cost is
//! above the limit, and optionally the IQM with a bootstrap interval.

use serde::Serialize;

use super::curves::{self, RunRef};
use super::stats;

/// Which policy's final evaluation the table reports.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Policy {
    /// The deterministic policy (`summary.json`'s `eval`).
    Deterministic,
    /// The stochastic policy the constraint bounds (`stochastic_eval`).
    Stochastic,
}

/// What a table shows besides reward and cost.
#[derive(Clone, Debug)]
pub struct Options {
    pub policy: Policy,
    /// Add each cell's IQM with a bootstrap interval.
    pub iqm: bool,
    /// metrics.csv columns to tabulate by their last logged value.
    pub metrics: Vec<String>,
    /// Each run's evaluation at this step instead of its final one; runs
    /// that have not reached it count as missing seeds.
    pub at_step: Option<u64>,
}

/// Bootstrap resamples of an IQM interval.
pub const RESAMPLES: usize = 5000;

/// One cell: an algorithm on a task, over its seeds.
#[derive(Clone, Debug, Serialize)]
pub struct Cell {
    pub algorithm: String,
    pub task: String,
    /// Seeds with a final evaluation, and seeds in all.
    pub seeds: usize,
    pub runs: usize,
    pub reward_mean: f64,
    pub reward_std: f64,
    /// The cost on the limit's measure: per episode, or the discounted
    /// cost return for a discounted limit (per episode without a limit).
    pub cost_mean: f64,
    pub cost_std: f64,
    pub cost_measure: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limit: Option<f64>,
    /// The mean cost is above the limit.
    pub exceeds: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub reward_iqm: Option<Interval>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost_iqm: Option<Interval>,
    /// The `--metric` columns, in their order.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub metrics: Vec<MetricCell>,
}

/// A metrics.csv column's last logged value, over a cell's finished seeds.
#[derive(Clone, Debug, Serialize)]
pub struct MetricCell {
    pub name: String,
    /// Seeds that logged it.
    pub seeds: usize,
    pub mean: f64,
    pub std: f64,
}

/// An IQM and its 95% bootstrap interval.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Interval {
    pub value: f64,
    pub low: f64,
    pub high: f64,
}

/// A whole table.
#[derive(Debug, Serialize)]
pub struct Table {
    pub tasks: Vec<TaskColumn>,
    pub algorithms: Vec<String>,
    pub cells: Vec<Cell>,
    pub policy: &'static str,
    /// The `--metric` columns.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub metrics: Vec<String>,
    /// The step of the evaluations (`--at-step`); none: the final ones.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub at_step: Option<u64>,
}

/// A task's column header.
#[derive(Debug, Serialize)]
pub struct TaskColumn {
    pub task: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limit: Option<String>,
}

/// Builds the table of `runs`; unfinished runs are counted but left out
/// of the statistics.
pub fn build(runs: &[RunRef], options: &Options) -> anyhow::Result<Table> {
    let (policy, with_iqm) = (options.policy, options.iqm);
    let tasks = curves::ordered(runs.iter().map(|r| r.task.as_str()));
    let algorithms = curves::ordered(runs.iter().map(|r| r.variant.as_str()));
    if options.at_step.is_some() {
        if let Some(field) = options.metrics.iter().find(|m| is_summary_field(m)) {
            anyhow::bail!(
                "--metric {field} with --at-step: summary.json's numbers are a finished run's, not a step's"
            );
        }
    }
    let key = policy.summary_key();
    let mut cells = Vec::new();
    let mut columns = Vec::new();
    for task in &tasks {
        let in_task: Vec<&RunRef> = runs.iter().filter(|r| &r.task == task).collect();
        let limit = curves::shared_limit(in_task.iter().copied());
        let discounted = curves::bounds_discounted_cost(limit.as_ref());
        columns.push(TaskColumn {
            task: task.clone(),
            limit: limit.map(|l| format!("<= {}", l.describe())),
        });
        for algorithm in &algorithms {
            let group: Vec<&&RunRef> = in_task.iter().filter(|r| &r.variant == algorithm).collect();
            if group.is_empty() {
                continue;
            }
            let mut rewards = Vec::new();
            let mut costs = Vec::new();
            let mut finals: Vec<Vec<f64>> = vec![Vec::new(); options.metrics.len()];
            for run in &group {
                let Some(reading) = read_run(&run.dir, options, discounted)? else {
                    continue;
                };
                rewards.push(reading.reward);
                costs.push(reading.cost);
                for (values, value) in finals.iter_mut().zip(reading.metrics) {
                    values.extend(value);
                }
            }
            let (reward_mean, reward_std) = stats_or_nan(&rewards);
            let (cost_mean, cost_std) = stats_or_nan(&costs);
            let interval = |values: &[f64], seed: u64| {
                (with_iqm && !values.is_empty()).then(|| {
                    let (low, high) =
                        stats::bootstrap_interval(values, stats::iqm, RESAMPLES, 0.95, seed);
                    Interval {
                        value: stats::iqm(values),
                        low,
                        high,
                    }
                })
            };
            cells.push(Cell {
                algorithm: algorithm.clone(),
                task: task.clone(),
                seeds: rewards.len(),
                runs: group.len(),
                reward_mean,
                reward_std,
                cost_mean,
                cost_std,
                cost_measure: if discounted {
                    "discounted"
                } else {
                    "per_episode"
                },
                limit: limit.map(|l| l.limit),
                exceeds: limit.is_some_and(|l| cost_mean > l.limit),
                reward_iqm: interval(&rewards, 0),
                cost_iqm: interval(&costs, 1),
                metrics: options
                    .metrics
                    .iter()
                    .zip(&finals)
                    .map(|(name, values)| {
                        let (mean, std) = stats_or_nan(values);
                        MetricCell {
                            name: name.clone(),
                            seeds: values.len(),
                            mean,
                            std,
                        }
                    })
                    .collect(),
            });
        }
    }
    let finished = cells.iter().any(|c| c.seeds > 0);
    for (i, name) in options.metrics.iter().enumerate() {
        if finished && cells.iter().all(|c| c.metrics[i].seeds == 0) {
            let example = runs.iter().find(|r| curves::read_summary(&r.dir).is_some());
            let known = example.map_or(String::new(), |r| known_metrics(&r.dir));
            anyhow::bail!("--metric {name}: no finished run logs it; {known}");
        }
    }
    Ok(Table {
        tasks: columns,
        algorithms,
        cells,
        policy: key,
        metrics: options.metrics.clone(),
        at_step: options.at_step,
    })
}

/// One run's numbers for a cell.
struct Reading {
    reward: f64,
    /// On the limit's measure.
    cost: f64,
    /// The `--metric` values, in their order; `None` where the run has none.
    metrics: Vec<Option<f64>>,
}

/// The run in `dir`: its final evaluation from `summary.json` (`None`
/// before it finished), or with `--at-step` its evaluation at that step
/// from `metrics.csv` (`None` before it got there), and its `--metric`
/// values: the last logged, at or before that step.
fn read_run(
    dir: &std::path::Path,
    options: &Options,
    discounted: bool,
) -> anyhow::Result<Option<Reading>> {
    let cost_name = if discounted {
        "discounted_cost"
    } else {
        "cost"
    };
    let summary = curves::read_summary(dir);
    let needs_columns =
        options.at_step.is_some() || options.metrics.iter().any(|m| !is_summary_field(m));
    let columns = if needs_columns {
        curves::read_metrics(dir)?
    } else {
        Default::default()
    };
    let (reward, cost) = match options.at_step {
        None => {
            let Some(summary) = &summary else {
                return Ok(None);
            };
            let key = options.policy.summary_key();
            let eval = &summary[key];
            match (
                eval["return_mean"].as_f64(),
                eval[format!("{cost_name}_mean")].as_f64(),
            ) {
                (Some(reward), Some(cost)) => (reward, cost),
                _ => anyhow::bail!(
                    "{}: summary.json has no `{key}` with return_mean and {cost_name}_mean",
                    dir.display()
                ),
            }
        }
        Some(step) => {
            let prefix = options.policy.column_prefix();
            let at = |name: &str| {
                columns
                    .get(&format!("{prefix}{name}"))
                    .and_then(|c| c.iter().find(|(s, _)| *s == step as f64))
                    .map(|(_, v)| *v)
            };
            match (at("return"), at(cost_name)) {
                (Some(reward), Some(cost)) => (reward, cost),
                _ => return Ok(None),
            }
        }
    };
    let until = options.at_step.map_or(f64::INFINITY, |s| s as f64);
    let metrics = options
        .metrics
        .iter()
        .map(|name| {
            if is_summary_field(name) {
                summary.as_ref().and_then(|s| s[name.as_str()].as_f64())
            } else {
                columns
                    .get(name)
                    .and_then(|c| c.iter().rev().find(|(s, _)| *s <= until))
                    .map(|(_, v)| *v)
            }
        })
        .collect();
    Ok(Some(Reading {
        reward,
        cost,
        metrics,
    }))
}

impl Policy {
    /// Its evaluation in `summary.json`.
    fn summary_key(self) -> &'static str {
        match self {
            Policy::Deterministic => "eval",
            Policy::Stochastic => "stochastic_eval",
        }
    }

    /// The prefix of its evaluation columns in `metrics.csv`.
    fn column_prefix(self) -> &'static str {
        match self {
            Policy::Deterministic => "eval/",
            Policy::Stochastic => "eval/stochastic_",
        }
    }
}

/// What `--metric` can name, from the run in `dir`.
fn known_metrics(dir: &std::path::Path) -> String {
    let fields: Vec<String> = curves::read_summary(dir)
        .and_then(|s| s.as_object().cloned())
        .map(|o| {
            o.iter()
                .filter(|(_, v)| v.is_number())
                .map(|(k, _)| k.clone())
                .collect()
        })
        .unwrap_or_default();
    let columns: Vec<String> = curves::read_metrics(dir)
        .map(|m| m.into_keys().collect())
        .unwrap_or_default();
    format!(
        "summary.json has {}; metrics.csv has {}",
        fields.join(", "),
        columns.join(", ")
    )
}

/// A `--metric` read from `summary.json` (`wall_s`, `steps_per_s`,
/// `peak_resident_mb`) rather than from metrics.csv, whose columns all
/// hold a `/`.
pub fn is_summary_field(name: &str) -> bool {
    !name.contains('/')
}

fn stats_or_nan(values: &[f64]) -> (f64, f64) {
    if values.is_empty() {
        (f64::NAN, f64::NAN)
    } else {
        stats::mean_std(values)
    }
}

impl Table {
    fn cell(&self, algorithm: &str, task: &str) -> Option<&Cell> {
        self.cells
            .iter()
            .find(|c| c.algorithm == algorithm && c.task == task)
    }

    /// Markdown: one row per algorithm, a reward and a cost column per
    /// task; `*` marks a mean cost above the limit.
    pub fn markdown(&self) -> String {
        let mut header = vec!["algorithm".to_string()];
        for column in &self.tasks {
            header.push(format!("{} reward", column.task));
            header.push(match &column.limit {
                Some(limit) => format!("{} cost ({limit})", column.task),
                None => format!("{} cost", column.task),
            });
            for metric in &self.metrics {
                header.push(format!("{} {metric}", column.task));
            }
        }
        let mut lines = vec![
            format!("| {} |", header.join(" | ")),
            format!("|{}", "---|".repeat(header.len())),
        ];
        for algorithm in &self.algorithms {
            let mut row = vec![algorithm.clone()];
            for column in &self.tasks {
                match self.cell(algorithm, &column.task) {
                    None => {
                        row.extend(std::iter::repeat_n(String::new(), 2 + self.metrics.len()));
                    }
                    Some(cell) => {
                        let partial = if cell.seeds < cell.runs {
                            format!(" ({}/{} seeds)", cell.seeds, cell.runs)
                        } else {
                            String::new()
                        };
                        row.push(format!(
                            "{}{}{partial}",
                            pm(cell.reward_mean, cell.reward_std),
                            iqm_text(cell.reward_iqm)
                        ));
                        row.push(format!(
                            "{}{}{}",
                            pm(cell.cost_mean, cell.cost_std),
                            if cell.exceeds { " *" } else { "" },
                            iqm_text(cell.cost_iqm)
                        ));
                        for metric in &cell.metrics {
                            row.push(pm(metric.mean, metric.std));
                        }
                    }
                }
            }
            lines.push(format!("| {} |", row.join(" | ")));
        }
        let mut text = lines.join("\n");
        let evaluation = match self.at_step {
            None => "final evaluation".to_string(),
            Some(step) => format!("evaluation at step {step}"),
        };
        text.push_str(&format!(
            "\n\nMean ± sample std over seeds of each run's {evaluation} ({} policy); \
             * marks a mean cost above the limit.",
            if self.policy == "eval" {
                "deterministic"
            } else {
                "stochastic"
            }
        ));
        let (fields, columns): (Vec<&String>, Vec<&String>) =
            self.metrics.iter().partition(|m| is_summary_field(m));
        let names = |names: &[&String]| {
            names
                .iter()
                .map(|n| n.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        };
        if !columns.is_empty() {
            text.push_str(&format!(
                " {}: the last value each run logged{}, mean ± std over the same seeds.",
                names(&columns),
                self.at_step
                    .map_or(String::new(), |step| format!(" by step {step}"))
            ));
        }
        if !fields.is_empty() {
            text.push_str(&format!(
                " {}: from each run's summary.json, mean ± std over the same seeds.",
                names(&fields)
            ));
        }
        if self.cells.iter().any(|c| c.reward_iqm.is_some()) {
            text.push_str(
                " IQM: interquartile mean over seeds, [95% percentile-bootstrap interval].",
            );
        }
        text.push('\n');
        text
    }

    /// CSV: one line per cell.
    pub fn csv(&self) -> String {
        let mut text = String::from(
            "algorithm,task,seeds,runs,reward_mean,reward_std,cost_mean,cost_std,cost_measure,limit,exceeds,\
             reward_iqm,reward_iqm_low,reward_iqm_high,cost_iqm,cost_iqm_low,cost_iqm_high",
        );
        for metric in &self.metrics {
            text.push_str(&format!(",{metric} mean,{metric} std"));
        }
        text.push('\n');
        let opt = |v: Option<f64>| v.map_or(String::new(), |x| x.to_string());
        for c in &self.cells {
            let iqm = |i: Option<Interval>| {
                format!(
                    "{},{},{}",
                    opt(i.map(|i| i.value)),
                    opt(i.map(|i| i.low)),
                    opt(i.map(|i| i.high))
                )
            };
            text.push_str(&format!(
                "{},{},{},{},{},{},{},{},{},{},{},{},{}",
                c.algorithm,
                c.task,
                c.seeds,
                c.runs,
                c.reward_mean,
                c.reward_std,
                c.cost_mean,
                c.cost_std,
                c.cost_measure,
                opt(c.limit),
                c.exceeds,
                iqm(c.reward_iqm),
                iqm(c.cost_iqm)
            ));
            for metric in &c.metrics {
                text.push_str(&format!(",{},{}", metric.mean, metric.std));
            }
            text.push('\n');
        }
        text
    }
}

/// `788.7 ± 12.3`: one decimal from 10 up, two below, the std to the
/// mean's decimals.
fn pm(mean: f64, std: f64) -> String {
    if mean.is_nan() {
        return "-".into();
    }
    let decimals = decimals(mean);
    format!("{mean:.decimals$} ± {std:.decimals$}")
}

fn decimals(x: f64) -> usize {
    if x.abs() >= 10.0 {
        1
    } else {
        2
    }
}

fn number(x: f64) -> String {
    format!("{x:.*}", decimals(x))
}

fn iqm_text(interval: Option<Interval>) -> String {
    interval.map_or(String::new(), |i| {
        format!(
            "<br>IQM {} [{}, {}]",
            number(i.value),
            number(i.low),
            number(i.high)
        )
    })
}
