//! `aec table`: the paper's Table 1 layout from the final evaluations of a
//! grid's runs: algorithms as rows, tasks as columns with their limit,
//! reward and cost mean ± std over seeds, a mark where the mean cost is
//! above the limit, and optionally the IQM with a bootstrap interval.

use serde::Serialize;

use super::runs::{self, RunRef};
use super::stats;

pub(crate) mod render;

/// Which policy's evaluation the table reports (stochastic by default).
pub use aec_train::Policy;

/// What a table shows besides reward and cost.
#[derive(Clone, Debug)]
pub struct Options {
    /// Which policy's evaluation.
    pub policy: Policy,
    /// Add each cell's IQM with a bootstrap interval.
    pub iqm: bool,
    /// metrics.csv columns to tabulate by their last logged value.
    pub metrics: Vec<String>,
    /// Each run's evaluation at this step instead of its final one; runs
    /// that have not reached it count as missing seeds.
    pub at_step: Option<u64>,
    /// Add a column per task: how many seeds ended within the limit.
    pub seeds_within: bool,
    /// Each run's value is the mean over its last this many evaluations
    /// (up to `at_step`, where set) rather than its last one: 1 is the
    /// final evaluation alone. A run with fewer evaluations counts as a
    /// missing seed.
    pub last_evals: usize,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            policy: Policy::Stochastic,
            iqm: false,
            metrics: Vec::new(),
            at_step: None,
            seeds_within: false,
            last_evals: 1,
        }
    }
}

/// Bootstrap resamples of an IQM interval.
pub const RESAMPLES: usize = 5000;

/// One cell: an algorithm on a task, over its seeds.
#[derive(Clone, Debug, Serialize)]
pub struct Cell {
    /// The row: an algorithm or variant.
    pub algorithm: String,
    /// The column: a task.
    pub task: String,
    /// Seeds with a final evaluation (or one at `at_step`).
    pub seeds: usize,
    /// Seeds in all, finished or not.
    pub runs: usize,
    /// The mean return over the finished seeds.
    pub reward_mean: f64,
    /// Its sample standard deviation.
    pub reward_std: f64,
    /// The cost on the limit's measure: per episode, or the discounted
    /// cost return for a discounted limit (per episode without a limit).
    pub cost_mean: f64,
    /// Its sample standard deviation.
    pub cost_std: f64,
    /// `discounted` or `per_episode`.
    pub cost_measure: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    /// The limit on that measure.
    pub limit: Option<f64>,
    /// The mean cost is above the limit.
    pub exceeds: bool,
    #[serde(skip_serializing_if = "Option::is_none")]
    /// How many of the `seeds` ended with a cost at or below the limit.
    pub seeds_within: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    /// The return's IQM and its interval (with `iqm`).
    pub reward_iqm: Option<Interval>,
    #[serde(skip_serializing_if = "Option::is_none")]
    /// The cost's IQM and its interval (with `iqm`).
    pub cost_iqm: Option<Interval>,
    /// The `--metric` columns, in their order.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub metrics: Vec<MetricCell>,
    /// Each finished seed's return, in the order of its runs (what the
    /// statistics above are over; `aec claims` tests differences on them).
    #[serde(skip)]
    pub seed_rewards: Vec<f64>,
    /// Each finished seed's cost on the limit's measure, in the same order.
    #[serde(skip)]
    pub seed_costs: Vec<f64>,
}

/// A metrics.csv column's last logged value, over a cell's finished seeds.
#[derive(Clone, Debug, Serialize)]
pub struct MetricCell {
    /// The column's name in `metrics.csv` (or `summary.json`).
    pub name: String,
    /// Seeds that logged it.
    pub seeds: usize,
    /// The mean of the seeds' last values.
    pub mean: f64,
    /// Their sample standard deviation.
    pub std: f64,
    /// Each seed's last value, in the order of the cell's seeds.
    pub seed_values: Vec<f64>,
}

/// An IQM and its 95% bootstrap interval.
#[derive(Clone, Copy, Debug, Serialize)]
pub struct Interval {
    /// The IQM.
    pub value: f64,
    /// The interval's lower end.
    pub low: f64,
    /// Its upper end.
    pub high: f64,
}

/// A whole table.
#[derive(Debug, Serialize)]
pub struct Table {
    /// The columns, in the order found or selected.
    pub tasks: Vec<TaskColumn>,
    /// The rows, in the order found or selected.
    pub algorithms: Vec<String>,
    /// Every algorithm × task that has runs.
    pub cells: Vec<Cell>,
    /// `eval` or `stochastic_eval`: whose evaluation.
    pub policy: &'static str,
    /// The `--metric` columns.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub metrics: Vec<String>,
    /// The step of the evaluations (`--at-step`); none: the final ones.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub at_step: Option<u64>,
    /// How many evaluations each run's value averages (`--last-evals`;
    /// 1: the last alone).
    #[serde(skip_serializing_if = "is_one")]
    pub last_evals: usize,
    /// Whether the Markdown and CSV show [`Cell::seeds_within`] (the JSON
    /// always has it).
    #[serde(skip)]
    pub seeds_within: bool,
    /// The runs left out because their `summary.json` does not read: the
    /// file and why.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub unreadable: Vec<String>,
}

/// A task's column header.
#[derive(Debug, Serialize)]
pub struct TaskColumn {
    /// The task.
    pub task: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    /// Its limit in words (`<= 10 discounted at 0.95`), where its runs share one.
    pub limit: Option<String>,
}

/// Builds the table of `runs`; unfinished runs are counted but left out
/// of the statistics.
pub fn build(runs: &[RunRef], options: &Options) -> anyhow::Result<Table> {
    let (policy, with_iqm) = (options.policy, options.iqm);
    let tasks = runs::ordered(runs.iter().map(|r| r.task.as_str()));
    let algorithms = runs::ordered(runs.iter().map(|r| r.variant.as_str()));
    if options.at_step.is_some() {
        if let Some(field) = options.metrics.iter().find(|m| is_summary_field(m)) {
            anyhow::bail!(
                "metric {field} with at_step: summary.json's numbers are a finished run's, not a step's"
            );
        }
    }
    if options.last_evals == 0 {
        anyhow::bail!("last_evals: 0 evaluations to average; give 1 (the last alone) or more");
    }
    runs::check_cells(runs)?;
    let key = summary_key(policy);
    let mut unreadable = Vec::new();
    let mut cells = Vec::new();
    let mut columns = Vec::new();
    for task in &tasks {
        let in_task: Vec<&RunRef> = runs.iter().filter(|r| &r.task == task).collect();
        let limit = runs::shared_limit(in_task.iter().copied());
        let discounted = runs::bounds_discounted_cost(limit.as_ref());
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
                let summary = match aec_train::Summary::read(&run.dir) {
                    Ok(summary) => summary,
                    Err(e) => {
                        unreadable.push(e.to_string());
                        continue;
                    }
                };
                let Some(reading) = read_run(&run.dir, summary.as_ref(), options, discounted)?
                else {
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
                seeds_within: limit.map(|l| costs.iter().filter(|c| **c <= l.limit).count()),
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
                            seed_values: values.clone(),
                        }
                    })
                    .collect(),
                seed_rewards: rewards,
                seed_costs: costs,
            });
        }
    }
    let finished = cells.iter().any(|c| c.seeds > 0);
    for (i, name) in options.metrics.iter().enumerate() {
        if finished && cells.iter().all(|c| c.metrics[i].seeds == 0) {
            let example = runs.iter().find(|r| runs::read_summary(&r.dir).is_some());
            let known = example.map_or(String::new(), |r| known_metrics(&r.dir));
            anyhow::bail!("metric {name}: no finished run logs it; {known}");
        }
    }
    Ok(Table {
        tasks: columns,
        algorithms,
        cells,
        policy: key,
        metrics: options.metrics.clone(),
        at_step: options.at_step,
        last_evals: options.last_evals,
        seeds_within: options.seeds_within,
        unreadable,
    })
}

fn is_one(n: &usize) -> bool {
    *n == 1
}

/// The table of one task's `variants` among the runs under `inputs`, as
/// `aec claims` and `aec quote` read single cells of it.
pub fn of_task(
    inputs: &[std::path::PathBuf],
    task: &str,
    variants: Vec<String>,
    options: &Options,
) -> anyhow::Result<Table> {
    let selection = runs::Selection {
        tasks: vec![task.to_string()],
        variants,
    };
    build(&selection.apply(runs::discover(inputs)?)?, options)
}

impl Table {
    /// The cell of `algorithm` on `task`, which must have a finished seed.
    pub fn finished_cell(&self, algorithm: &str, task: &str) -> anyhow::Result<&Cell> {
        self.cells
            .iter()
            .find(|c| c.algorithm == algorithm && c.task == task)
            .filter(|c| c.seeds > 0)
            .ok_or_else(|| anyhow::anyhow!("{algorithm} has no finished run on {task}"))
    }
}

/// One run's numbers for a cell.
struct Reading {
    reward: f64,
    /// On the limit's measure.
    cost: f64,
    /// The `--metric` values, in their order; `None` where the run has none.
    metrics: Vec<Option<f64>>,
}

/// The run in `dir`, whose `summary.json` is `summary` (`None` before it
/// finished): its final evaluation from it, or with `--at-step` its
/// evaluation at that step from `metrics.csv` (`None` before it got there),
/// and its `--metric` values: the last logged, at or before that step.
fn read_run(
    dir: &std::path::Path,
    summary: Option<&aec_train::Summary>,
    options: &Options,
    discounted: bool,
) -> anyhow::Result<Option<Reading>> {
    let cost_name = if discounted {
        "discounted_cost"
    } else {
        "cost"
    };
    let needs_columns = options.at_step.is_some()
        || options.last_evals > 1
        || options.metrics.iter().any(|m| !is_summary_field(m));
    let columns = if needs_columns {
        runs::read_metrics(dir)?
    } else {
        Default::default()
    };
    // With --at-step or --last-evals above 1 the evaluations come from
    // metrics.csv, where each is logged at its step; else the final one
    // from summary.json (a finished run's).
    let from_log = options.at_step.is_some() || options.last_evals > 1;
    let until = options.at_step.map_or(f64::INFINITY, |s| s as f64);
    let (reward, cost) = if from_log {
        if options.at_step.is_none() && summary.is_none() {
            return Ok(None);
        }
        let eval = aec_core::metrics::names::eval_columns(options.policy == Policy::Stochastic);
        let deterministic = aec_core::metrics::names::eval_columns(false);
        if options.policy.is_stochastic()
            && !columns.contains_key(eval.ret)
            && columns.contains_key(deterministic.ret)
        {
            anyhow::bail!(
                "{}: metrics.csv has no `{}` (a run older than the stochastic evaluation: \
                     tabulate the deterministic policy with --policy deterministic)",
                dir.display(),
                eval.ret
            );
        }
        let rewards = evaluations(&columns, eval.ret, until);
        let costs = evaluations(&columns, eval.cost_on(discounted), until);
        let n = options.last_evals;
        // The evaluations at the steps both columns hold, the last n;
        // with --at-step the last of them must be at that step. Each cost
        // pairs once, in row order: a step can hold two evaluations (the
        // last logged row's and the final one after it).
        let mut unpaired: Vec<Option<(f64, f64)>> = costs.iter().copied().map(Some).collect();
        let paired: Vec<(f64, f64, f64)> = rewards
            .iter()
            .filter_map(|&(step, r)| {
                let slot = unpaired
                    .iter_mut()
                    .find(|c| c.is_some_and(|(s, _)| s == step))?;
                slot.take().map(|(_, c)| (step, r, c))
            })
            .collect();
        let reached = match options.at_step {
            Some(step) => paired.last().is_some_and(|(s, _, _)| *s == step as f64),
            None => !paired.is_empty(),
        };
        if !reached || paired.len() < n {
            return Ok(None);
        }
        let last = &paired[paired.len() - n..];
        let mean =
            |pick: fn(&(f64, f64, f64)) -> f64| last.iter().map(pick).sum::<f64>() / n as f64;
        (mean(|e| e.1), mean(|e| e.2))
    } else {
        let Some(summary) = summary else {
            return Ok(None);
        };
        let key = summary_key(options.policy);
        let eval = summary.evaluation(options.policy == Policy::Stochastic);
        let cost = eval.cost_on(discounted);
        if !eval.is_recorded() || cost.is_nan() {
            let hint = if options.policy.is_stochastic() {
                " (a run older than the stochastic evaluation: tabulate the deterministic \
                     policy with --policy deterministic)"
            } else {
                ""
            };
            anyhow::bail!(
                "{}: summary.json has no `{key}` with return_mean and {cost_name}_mean{hint}",
                dir.display()
            );
        }
        (eval.return_mean, cost)
    };
    let metrics = options
        .metrics
        .iter()
        .map(|name| {
            if is_summary_field(name) {
                summary.and_then(|s| s.number(name))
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

/// The `(step, value)` pairs of column `name` up to step `until`.
fn evaluations(
    columns: &std::collections::BTreeMap<String, Vec<(f64, f64)>>,
    name: &str,
    until: f64,
) -> Vec<(f64, f64)> {
    columns.get(name).map_or_else(Vec::new, |c| {
        c.iter().copied().filter(|(s, _)| *s <= until).collect()
    })
}

/// The evaluation of `policy` in `summary.json`.
fn summary_key(policy: Policy) -> &'static str {
    match policy {
        Policy::Deterministic => "eval",
        Policy::Stochastic => "stochastic_eval",
    }
}

/// What `--metric` can name, from the run in `dir`.
fn known_metrics(dir: &std::path::Path) -> String {
    let mut fields: Vec<&str> = runs::read_summary(dir)
        .map(|s| {
            aec_train::Summary::NUMBERS
                .into_iter()
                .filter(|name| s.number(name).is_some())
                .collect()
        })
        .unwrap_or_default();
    fields.sort_unstable();
    let columns: Vec<String> = runs::read_metrics(dir)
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
    /// What a reader should know about runs left out: unfinished ones, or
    /// with an `at_step`, ones that have not reached it.
    pub fn missing_note(&self) -> Option<String> {
        let unreadable = self.unreadable.len();
        let missing = self.cells.iter().map(|c| c.runs - c.seeds).sum::<usize>() - unreadable;
        let mut notes = Vec::new();
        if missing > 0 {
            notes.push(match (self.at_step, self.last_evals) {
                (None, 1) => format!("{missing} run(s) have no summary.json yet and are left out"),
                (Some(step), 1) => {
                    format!("{missing} run(s) have no evaluation at step {step} and are left out")
                }
                (None, n) => format!(
                    "{missing} run(s) have not finished or have fewer than {n} evaluations \
                     and are left out"
                ),
                (Some(step), n) => format!(
                    "{missing} run(s) have no evaluation at step {step} or fewer than {n} \
                     up to it and are left out"
                ),
            });
        }
        if unreadable > 0 {
            notes.push(format!(
                "{unreadable} run(s) have a summary.json that does not read and are left out \
                 (`aec resume RUN_DIR`, or running a grid run's grid again, evaluates the run anew \
                 from its final checkpoint): {}",
                self.unreadable.join("; ")
            ));
        }
        (!notes.is_empty()).then(|| notes.join("; "))
    }
}
