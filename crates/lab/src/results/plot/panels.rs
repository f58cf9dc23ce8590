//! What a figure shows, before it is drawn: per task and metric, each
//! variant's seeds as (step, value) series, smoothed, and the limit.

use std::collections::BTreeMap;

use super::PlotRequest;
use crate::results::runs::{self, RunRef};

/// A logged series: (step, value) points.
pub type Series = Vec<(f64, f64)>;

/// A band over seeds: (step, mean − std, mean + std) points.
pub type Band = Vec<(f64, f64, f64)>;

/// One panel: its task, its label, its limit, and its lines: per variant,
/// its seeds' (step, value) series.
#[derive(Debug)]
pub struct Panel {
    /// The task of its column.
    pub task: String,
    /// What it plots (`eval return`, a metric's name).
    pub label: String,
    /// Per variant, its seeds' series.
    pub lines: Vec<(String, Vec<Series>)>,
    /// The limit drawn dashed, on the cost panel.
    pub limit: Option<f64>,
    /// Whether its values cannot be negative (a cost): its band is cut at 0.
    pub non_negative: bool,
}

/// The panels of `runs` as `request` asks for them, a column per task and a
/// row per metric, and the variants in the order of their colours.
pub fn build(
    runs: &[RunRef],
    request: &PlotRequest,
) -> anyhow::Result<(Vec<Vec<Panel>>, Vec<String>)> {
    runs::check_cells(runs)?;
    let mut metrics_by_run: Vec<BTreeMap<String, Vec<(f64, f64)>>> = Vec::new();
    for run in runs {
        metrics_by_run.push(runs::read_metrics(&run.dir)?);
    }
    // A grid's runs that have not logged yet draw nothing, and a task none
    // of whose runs has logged gets no column.
    let logged = |i: &usize| !metrics_by_run[*i].is_empty();
    let tasks = runs::ordered(
        (0..runs.len())
            .filter(logged)
            .map(|i| runs[i].task.as_str()),
    );
    if tasks.is_empty() {
        anyhow::bail!("none of the {} runs has logged a step yet", runs.len());
    }
    let variants = runs::ordered(runs.iter().map(|r| r.variant.as_str()));
    let eval = aec_core::metrics::names::eval_columns(request.policy.is_stochastic());
    let policy = request.policy.name();
    let mut panels: Vec<Vec<Panel>> = Vec::new();
    for task in &tasks {
        let members: Vec<usize> = (0..runs.len()).filter(|&i| &runs[i].task == task).collect();
        let limit = runs::shared_limit(members.iter().map(|&i| &runs[i]));
        let discounted = runs::bounds_discounted_cost(limit.as_ref());
        let mut column = vec![
            (
                eval.ret.to_string(),
                format!("eval return ({policy})"),
                None,
                false,
            ),
            (
                eval.cost_on(discounted).to_string(),
                if discounted {
                    format!("eval discounted cost ({policy})")
                } else {
                    format!("eval cost ({policy})")
                },
                limit.map(|l| l.limit),
                true,
            ),
        ];
        for metric in &request.metrics {
            column.push((metric.clone(), metric.clone(), None, false));
        }
        let mut task_panels = Vec::new();
        for (metric, label, limit, non_negative) in column {
            let mut lines = Vec::new();
            for variant in &variants {
                let seeds: Vec<Vec<(f64, f64)>> = members
                    .iter()
                    .filter(|&&i| &runs[i].variant == variant)
                    .filter_map(|&i| metrics_by_run[i].get(&metric).cloned())
                    .filter(|s| !s.is_empty())
                    .map(|s| smooth(&s, request.smooth))
                    .collect();
                if !seeds.is_empty() {
                    lines.push((variant.clone(), seeds));
                }
            }
            let known = metrics_by_run
                .iter()
                .enumerate()
                .any(|(i, m)| runs[i].task == *task && m.contains_key(&metric));
            if !known {
                let some: Vec<&String> = metrics_by_run
                    .iter()
                    .find(|m| !m.is_empty())
                    .map(|m| m.keys().collect())
                    .unwrap_or_default();
                let hint = if metric.starts_with("eval/stochastic_") {
                    " (runs older than the stochastic evaluation log none: plot the \
                     deterministic policy with --policy deterministic)"
                } else {
                    ""
                };
                anyhow::bail!(
                    "metrics: no run of task {task} logs `{metric}`{hint}; its columns are {}",
                    some.iter()
                        .map(|s| s.as_str())
                        .collect::<Vec<_>>()
                        .join(", ")
                );
            }
            task_panels.push(Panel {
                task: task.clone(),
                label,
                lines,
                limit,
                non_negative,
            });
        }
        panels.push(task_panels);
    }
    Ok((panels, variants))
}

/// At each step some seed logged: the mean ± std over the seeds that
/// logged it, as (step, mean − std, mean + std).
pub fn mean_band(seeds: &[Series]) -> Band {
    let mut by_step: BTreeMap<u64, Vec<f64>> = BTreeMap::new();
    for seed in seeds {
        for &(step, value) in seed {
            by_step.entry(step as u64).or_default().push(value);
        }
    }
    by_step
        .into_iter()
        .map(|(step, values)| {
            let (mean, std) = crate::results::stats::mean_std(&values);
            (step as f64, mean - std, mean + std)
        })
        .collect()
}

/// A trailing moving average over `window` points.
fn smooth(series: &[(f64, f64)], window: usize) -> Vec<(f64, f64)> {
    if window <= 1 {
        return series.to_vec();
    }
    (0..series.len())
        .map(|i| {
            let from = (i + 1).saturating_sub(window);
            let part = &series[from..=i];
            (
                series[i].0,
                part.iter().map(|p| p.1).sum::<f64>() / part.len() as f64,
            )
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_band_is_mean_and_sample_std_over_the_seeds_at_each_step() {
        let seeds = vec![
            vec![(10.0, 1.0), (20.0, 4.0)],
            vec![(10.0, 3.0), (20.0, 4.0)],
        ];
        let band = mean_band(&seeds);
        // Step 10: mean 2, sample std sqrt(2); step 20: 4 ± 0.
        let s = 2f64.sqrt();
        assert_eq!(band.len(), 2);
        assert!((band[0].1 - (2.0 - s)).abs() < 1e-12 && (band[0].2 - (2.0 + s)).abs() < 1e-12);
        assert_eq!((band[1].1, band[1].2), (4.0, 4.0));
    }

    #[test]
    fn smoothing_averages_the_trailing_window() {
        let series = [(1.0, 0.0), (2.0, 3.0), (3.0, 6.0)];
        assert_eq!(smooth(&series, 2), vec![(1.0, 0.0), (2.0, 1.5), (3.0, 4.5)]);
        assert_eq!(smooth(&series, 1), series.to_vec());
    }
}
