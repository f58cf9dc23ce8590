//! `aec quote QUOTES.yaml`: the numbers a chapter's sentences quote, each
//! read from a cell of a table of committed runs and written as an mdBook
//! anchor, so that prose includes a number (`{{#include
//! results/quotes/NAME.md:saclag_reward}}`) instead of typing it, and a
//! test that regenerates the file notices when the data no longer say it.
//!
//! ```yaml
//! quotes:
//!   saclag_reward:            # the anchor's name
//!     inputs: [book/src/results/data/lagrangian_ep]
//!     task: point_run
//!     variant: saclag
//!     value: reward           # see [`Value`]
//!   saclag_over_replay:
//!     inputs: [book/src/results/data/lagrangian_ep]
//!     task: point_run
//!     variant: saclag
//!     value: reward_ratio
//!     over: saclag_replay
//! ```

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::table::{self, render, Policy};

/// A quotes file: anchor names and where each number comes from.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuotesFile {
    /// The quotes of runs by anchor name, written in name order.
    #[serde(default)]
    pub quotes: BTreeMap<String, Quote>,
    /// The quotes of a committed `aec bench --json` report by anchor name.
    #[serde(default)]
    pub figures: BTreeMap<String, FigureQuote>,
    /// The quotes of its step profiles (where a step's time goes) by
    /// anchor name.
    #[serde(default)]
    pub profiles: BTreeMap<String, ProfileQuote>,
}

/// One number of a step profile of a committed `aec bench --json` report:
/// a whole step's, or one phase's.
///
/// ```yaml
/// profiles:
///   sac_actor_ms:
///     bench: book/src/bench/aec/report.json
///     preset: SAC on point_run
///     phase: "update: actor"     # leave out for the whole step
///     value: ms_per_step         # ms_per_step | share | steps_per_s | outside_update_share
/// ```
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProfileQuote {
    /// The report (relative to the working directory).
    pub bench: PathBuf,
    /// The profile's `preset`.
    pub preset: String,
    /// One of its `phases`' `phase`; none for the whole step.
    #[serde(default)]
    pub phase: Option<String>,
    /// Which number.
    pub value: ProfileValue,
}

/// Which number of a step profile a quote is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ProfileValue {
    /// Milliseconds per step, to three decimals (`0.143`).
    MsPerStep,
    /// A phase's share of the step, as a percentage to one decimal (`4.8%`).
    Share,
    /// The whole step's rate.
    StepsPerS,
    /// The share of the step spent outside the update, as a percentage.
    OutsideUpdateShare,
}

/// One number of a committed `aec bench --json` report: a figure's median
/// (or another of its fields), or the ratio of two figures' medians.
///
/// ```yaml
/// figures:
///   sac_update_ms:
///     bench: book/src/bench/aec/report.json
///     figure: "update: SAC, 2 critics [256, 256], batch 256"
///     threads: 1
///     value: median        # median | median_millions | min | max | gflop_per_s | peak_fraction | speedup_over_fp32 | ratio
///   aecsac_over_sac:
///     bench: book/src/bench/aec/report.json
///     figure: "update: AECSAC, + 10 cost critics [256, 256], batch 256"
///     over: "update: SAC, 2 critics [256, 256], batch 256"
///     value: ratio         # over_bench: another report of the same session
/// ```
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FigureQuote {
    /// The report (relative to the working directory).
    pub bench: PathBuf,
    /// The figure's `name`.
    pub figure: String,
    /// Its `threads`; needed where the name appears at several.
    #[serde(default)]
    pub threads: Option<usize>,
    /// Its `precision` (`fp32`, `bf16`); needed where the name appears at both.
    #[serde(default)]
    pub precision: Option<String>,
    /// Which number.
    pub value: FigureValue,
    /// For `ratio`: the figure whose median divides this one's (at the
    /// same `threads` and `precision`).
    #[serde(default)]
    pub over: Option<String>,
    /// For `ratio`: the report `over` is in, when another one measured in
    /// the same session (another library's figures); default `bench`.
    #[serde(default)]
    pub over_bench: Option<PathBuf>,
}

/// Which number of a bench figure a quote is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FigureValue {
    /// The median of the repetitions, as the table writes a number.
    Median,
    /// The median in millions (`22.0M`), for rates such as a native env's
    /// steps/s.
    MedianMillions,
    /// The fastest repetition.
    Min,
    /// The slowest.
    Max,
    /// An update's documented FLOPs over its median time.
    GflopPerS,
    /// That over the matmul peak at the same threads, as a percentage.
    PeakFraction,
    /// A bf16 update's speed-up over fp32, `1.06×`.
    SpeedupOverFp32,
    /// The median over `over`'s median, `5.6×`.
    Ratio,
}

/// Which number of a cell a quote is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Value {
    /// The mean return over seeds, as the table writes it (`794.9`).
    Reward,
    /// The mean return ± its sample std (`794.9 ± 12.3`).
    RewardPm,
    /// The mean cost on the limit's measure (`9.12`).
    Cost,
    /// The mean cost ± its sample std.
    CostPm,
    /// How many seeds ended at or below the limit, of how many (`5/5`).
    SeedsWithin,
    /// The mean over seeds of `metric`'s last logged value (or its
    /// summary.json number).
    Metric,
    /// The same ± its sample std.
    MetricPm,
    /// The mean return over the mean return of `over`, to one decimal.
    RewardRatio,
    /// The lowest and highest seed's return (`412.0–455.1`).
    RewardRange,
    /// The lowest and highest seed's cost on the limit's measure.
    CostRange,
    /// The lowest and highest seed's last value of `metric`.
    MetricRange,
    /// The interquartile mean of the seeds' returns with its 95% bootstrap
    /// interval (`431.2 [415.0, 447.9]`).
    RewardIqm,
    /// The same of the seeds' costs.
    CostIqm,
    /// The hours `steps` steps take at the mean of `metric`, a rate in
    /// steps per second (`perf/steps_per_s`): `22.8`.
    HoursFor,
}

/// One quoted number.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Quote {
    /// Grid folders or exports holding the runs (relative to the working
    /// directory).
    pub inputs: Vec<PathBuf>,
    /// The task.
    pub task: String,
    /// The algorithm or variant.
    pub variant: String,
    /// Which number.
    pub value: Value,
    /// The metrics.csv column or summary.json number of `metric` and
    /// `metric_pm`.
    #[serde(default)]
    pub metric: Option<String>,
    /// The variant whose mean return divides this one's (`reward_ratio`).
    #[serde(default)]
    pub over: Option<String>,
    /// Whose evaluation (stochastic by default).
    #[serde(default)]
    pub policy: Policy,
    /// Each run's evaluation at this step instead of its final one.
    #[serde(default)]
    pub at_step: Option<u64>,
    /// Each run's mean over its last this many evaluations (1: the last).
    #[serde(default = "one")]
    pub last_evals: usize,
    /// The steps whose hours `hours_for` gives.
    #[serde(default)]
    pub steps: Option<u64>,
}

fn one() -> usize {
    1
}

/// Reads a quotes file and checks that each quote names what its value
/// needs.
pub fn read(path: &Path) -> anyhow::Result<QuotesFile> {
    let text =
        std::fs::read_to_string(path).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    let file: QuotesFile =
        serde_yaml_ng::from_str(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    // Anchor names: one namespace over the three sections.
    let mut seen = std::collections::BTreeSet::new();
    let names = (file.quotes.keys().map(|n| ("quotes", n)))
        .chain(file.figures.keys().map(|n| ("figures", n)))
        .chain(file.profiles.keys().map(|n| ("profiles", n)));
    for (section, name) in names {
        if !name
            .chars()
            .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        {
            anyhow::bail!(
                "{}: `{section}.{name}`: an anchor name is letters, digits, `_` and `-`",
                path.display()
            );
        }
        if !seen.insert(name) {
            anyhow::bail!(
                "{}: `{section}.{name}`: another section has an anchor of that name",
                path.display()
            );
        }
    }
    for (name, profile) in &file.profiles {
        let per_phase = matches!(profile.value, ProfileValue::Share);
        let per_step = matches!(
            profile.value,
            ProfileValue::StepsPerS | ProfileValue::OutsideUpdateShare
        );
        if (per_phase && profile.phase.is_none()) || (per_step && profile.phase.is_some()) {
            anyhow::bail!(
                "{}: `profiles.{name}.phase`: share is a phase's, steps_per_s and \
                 outside_update_share the whole step's; ms_per_step is either",
                path.display()
            );
        }
    }
    for (name, figure) in &file.figures {
        if figure.over_bench.is_some() && figure.over.is_none() {
            anyhow::bail!(
                "{}: `figures.{name}.over_bench`: only a ratio reads another report; give `over`",
                path.display()
            );
        }
        if (figure.value == FigureValue::Ratio) != figure.over.is_some() {
            anyhow::bail!(
                "{}: `figures.{name}.over`: value ratio, and only it, divides by the median of \
                 the figure `over` names",
                path.display()
            );
        }
    }
    for (name, quote) in &file.quotes {
        let needs_metric = matches!(
            quote.value,
            Value::Metric | Value::MetricPm | Value::MetricRange | Value::HoursFor
        );
        if needs_metric != quote.metric.is_some() {
            anyhow::bail!(
                "{}: `quotes.{name}.metric`: {}",
                path.display(),
                if needs_metric {
                    "values metric, metric_pm, metric_range and hours_for read a metric; name it (`metric: constraint/beta`)"
                } else {
                    "only values metric, metric_pm, metric_range and hours_for read a metric"
                }
            );
        }
        if (quote.value == Value::RewardRatio) != quote.over.is_some() {
            anyhow::bail!(
                "{}: `quotes.{name}.over`: value reward_ratio, and only it, divides by the \
                 mean return of the variant `over` names",
                path.display()
            );
        }
        if (quote.value == Value::HoursFor) != quote.steps.is_some() {
            anyhow::bail!(
                "{}: `quotes.{name}.steps`: value hours_for, and only it, gives the hours of \
                 `steps` steps at the rate `metric` reads (`steps: 1000000`)",
                path.display()
            );
        }
    }
    Ok(file)
}

/// Every quote's number, by anchor name.
pub fn evaluate(file: &QuotesFile) -> anyhow::Result<BTreeMap<String, String>> {
    let mut values: BTreeMap<String, String> = file
        .quotes
        .iter()
        .map(|(name, quote)| {
            let text = evaluate_one(quote).map_err(|e| anyhow::anyhow!("`quotes.{name}`: {e}"))?;
            Ok((name.clone(), text))
        })
        .collect::<anyhow::Result<_>>()?;
    // Every report once, before any is read: a figure's ratio may read two.
    let mut reports: BTreeMap<&Path, serde_json::Value> = BTreeMap::new();
    let paths = (file.figures.iter())
        .flat_map(|(name, f)| {
            std::iter::once((format!("figures.{name}.bench"), f.bench.as_path())).chain(
                f.over_bench
                    .as_deref()
                    .map(|p| (format!("figures.{name}.over_bench"), p)),
            )
        })
        .chain(
            (file.profiles.iter())
                .map(|(name, p)| (format!("profiles.{name}.bench"), p.bench.as_path())),
        );
    for (key, path) in paths {
        if !reports.contains_key(path) {
            let report = read_report(path).map_err(|e| anyhow::anyhow!("`{key}`: {e}"))?;
            reports.insert(path, report);
        }
    }
    for (name, figure) in &file.figures {
        let report = &reports[figure.bench.as_path()];
        let over = figure.over_bench.as_deref().map_or(report, |p| &reports[p]);
        let text = evaluate_figure(report, over, figure)
            .map_err(|e| anyhow::anyhow!("`figures.{name}`: {e}"))?;
        values.insert(name.clone(), text);
    }
    for (name, profile) in &file.profiles {
        let text = evaluate_profile(&reports[profile.bench.as_path()], profile)
            .map_err(|e| anyhow::anyhow!("`profiles.{name}`: {e}"))?;
        values.insert(name.clone(), text);
    }
    Ok(values)
}

fn evaluate_profile(report: &serde_json::Value, quote: &ProfileQuote) -> anyhow::Result<String> {
    let profiles = report["step_profiles"]
        .as_array()
        .ok_or_else(|| anyhow::anyhow!("the report has no `step_profiles` list"))?;
    let profile = profiles
        .iter()
        .find(|p| p["preset"] == quote.preset.as_str())
        .ok_or_else(|| {
            let presets: Vec<&str> = profiles
                .iter()
                .filter_map(|p| p["preset"].as_str())
                .collect();
            anyhow::anyhow!(
                "no profile of `{}`; the report's: {}",
                quote.preset,
                presets.join("; ")
            )
        })?;
    let row = match &quote.phase {
        None => profile,
        Some(phase) => {
            let phases = profile["phases"]
                .as_array()
                .map(Vec::as_slice)
                .unwrap_or(&[]);
            phases
                .iter()
                .find(|p| p["phase"] == phase.as_str())
                .ok_or_else(|| {
                    let names: Vec<&str> =
                        phases.iter().filter_map(|p| p["phase"].as_str()).collect();
                    anyhow::anyhow!(
                        "`{}` has no phase `{phase}`; its phases: {}",
                        quote.preset,
                        names.join("; ")
                    )
                })?
        }
    };
    let field = |key: &str| {
        row[key]
            .as_f64()
            .ok_or_else(|| anyhow::anyhow!("`{}` has no `{key}`", quote.preset))
    };
    Ok(match quote.value {
        ProfileValue::MsPerStep => format!("{:.3}", field("ms_per_step")?),
        ProfileValue::Share => format!("{:.1}%", 100.0 * field("share")?),
        ProfileValue::StepsPerS => format!("{:.0}", field("steps_per_s")?),
        ProfileValue::OutsideUpdateShare => {
            format!("{:.1}%", 100.0 * field("outside_update_share")?)
        }
    })
}

/// A committed `aec bench --json` report (or another library's figures in
/// its format).
fn read_report(path: &Path) -> anyhow::Result<serde_json::Value> {
    let text =
        std::fs::read_to_string(path).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    serde_json::from_str(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))
}

/// The figure of `report` that `name`, `threads` and `precision` pick out:
/// exactly one.
fn find_figure<'a>(
    report: &'a serde_json::Value,
    name: &str,
    quote: &FigureQuote,
) -> anyhow::Result<&'a serde_json::Value> {
    let figures = report["figures"]
        .as_array()
        .ok_or_else(|| anyhow::anyhow!("the report has no `figures` list"))?;
    let named: Vec<&serde_json::Value> = figures.iter().filter(|f| f["name"] == name).collect();
    if named.is_empty() {
        let mut names: Vec<&str> = figures.iter().filter_map(|f| f["name"].as_str()).collect();
        names.dedup();
        anyhow::bail!(
            "no figure `{name}`; the report's figures: {}",
            names.join("; ")
        );
    }
    let picked: Vec<&serde_json::Value> = named
        .iter()
        .copied()
        .filter(|f| quote.threads.is_none_or(|t| f["threads"] == t))
        .filter(|f| {
            quote
                .precision
                .as_deref()
                .is_none_or(|p| f["precision"] == p)
        })
        .collect();
    match picked[..] {
        [one] => Ok(one),
        [] => anyhow::bail!(
            "`{name}` is at no such threads/precision (it is at: {})",
            named
                .iter()
                .map(|f| format!(
                    "threads {} {}",
                    f["threads"],
                    f["precision"].as_str().unwrap_or("")
                ))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        _ => anyhow::bail!(
            "`{name}` appears {} times; give `threads` (and `precision`) to pick one",
            picked.len()
        ),
    }
}

fn evaluate_figure(
    report: &serde_json::Value,
    over_report: &serde_json::Value,
    quote: &FigureQuote,
) -> anyhow::Result<String> {
    let figure = find_figure(report, &quote.figure, quote)?;
    let field = |key: &str| {
        figure[key]
            .as_f64()
            .ok_or_else(|| anyhow::anyhow!("`{}` has no `{key}`", quote.figure))
    };
    Ok(match quote.value {
        FigureValue::Median => render::number(field("median")?),
        FigureValue::MedianMillions => format!("{}M", render::number(field("median")? / 1e6)),
        FigureValue::Min => render::number(field("min")?),
        FigureValue::Max => render::number(field("max")?),
        FigureValue::GflopPerS => render::number(field("gflop_per_s")?),
        FigureValue::PeakFraction => format!("{:.0}%", 100.0 * field("peak_fraction")?),
        FigureValue::SpeedupOverFp32 => format!("{:.2}×", field("speedup_over_fp32")?),
        FigureValue::Ratio => {
            let over = quote.over.as_deref().expect("checked on reading");
            let below = find_figure(over_report, over, quote)?["median"]
                .as_f64()
                .ok_or_else(|| anyhow::anyhow!("`{over}` has no `median`"))?;
            format!("{:.1}×", field("median")? / below)
        }
    })
}

fn evaluate_one(quote: &Quote) -> anyhow::Result<String> {
    let mut variants = vec![quote.variant.clone()];
    variants.extend(quote.over.clone());
    let options = table::Options {
        policy: quote.policy,
        metrics: quote.metric.iter().cloned().collect(),
        iqm: matches!(quote.value, Value::RewardIqm | Value::CostIqm),
        at_step: quote.at_step,
        last_evals: quote.last_evals,
        ..table::Options::default()
    };
    let built = table::of_task(&quote.inputs, &quote.task, variants, &options)?;
    let cell = |name: &str| built.finished_cell(name, &quote.task);
    let c = cell(&quote.variant)?;
    Ok(match quote.value {
        Value::Reward => render::number(c.reward_mean),
        Value::RewardPm => render::pm(c.reward_mean, c.reward_std, c.seeds),
        Value::Cost => render::number(c.cost_mean),
        Value::CostPm => render::pm(c.cost_mean, c.cost_std, c.seeds),
        Value::SeedsWithin => match c.seeds_within {
            Some(within) => format!("{within}/{}", c.seeds),
            None => anyhow::bail!("{} has no cost limit, so no seeds within it", quote.task),
        },
        Value::Metric | Value::MetricPm | Value::MetricRange | Value::HoursFor => {
            let m = &c.metrics[0];
            if m.seeds == 0 {
                anyhow::bail!("no finished run of {} logs {}", quote.variant, m.name);
            }
            match quote.value {
                Value::Metric => render::number(m.mean),
                Value::MetricPm => render::pm(m.mean, m.std, m.seeds),
                Value::HoursFor => {
                    if m.mean <= 0.0 {
                        anyhow::bail!(
                            "{} reads {} for {}: not a rate in steps per second",
                            m.name,
                            m.mean,
                            quote.variant
                        );
                    }
                    let steps = quote.steps.expect("checked on reading") as f64;
                    render::number(steps / m.mean / 3600.0)
                }
                _ => range(&m.seed_values),
            }
        }
        Value::RewardRange => range(&c.seed_rewards),
        Value::CostRange => range(&c.seed_costs),
        Value::RewardIqm | Value::CostIqm => {
            let interval = if quote.value == Value::RewardIqm {
                c.reward_iqm
            } else {
                c.cost_iqm
            };
            let i = interval.expect("asked of the table");
            format!(
                "{} [{}, {}]",
                render::number(i.value),
                render::number(i.low),
                render::number(i.high)
            )
        }
        Value::RewardRatio => {
            let over = cell(quote.over.as_deref().expect("checked on reading"))?;
            format!("{:.1}", c.reward_mean / over.reward_mean)
        }
    })
}

/// The lowest and highest of the seeds' values, `low–high`, both to the
/// decimals the table gives the larger of the two.
/// The lowest and highest value, `9.0–999.0`; `-0.50 to -0.01` when the
/// lowest is negative, where a dash beside a minus sign would misread.
fn range(values: &[f64]) -> String {
    let low = values.iter().copied().fold(f64::INFINITY, f64::min);
    let high = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let decimals = render::decimals(low.abs().max(high.abs()));
    let between = if low < 0.0 { " to " } else { "–" };
    format!("{low:.decimals$}{between}{high:.decimals$}")
}

/// The quotes as mdBook anchors, one per number, headed by where they come
/// from.
pub fn anchors(source: &Path, quotes: &BTreeMap<String, String>) -> String {
    let mut text = format!(
        "<!-- Generated by `aec quote {}`: a chapter includes one number by \
         this file's path and the number's anchor name. -->\n",
        source.display()
    );
    for (name, value) in quotes {
        text.push_str(&format!(
            "<!-- ANCHOR: {name} -->\n{value}\n<!-- ANCHOR_END: {name} -->\n"
        ));
    }
    text
}

#[cfg(test)]
mod tests {
    use super::range;

    #[test]
    fn a_range_is_written_with_a_dash_unless_it_starts_below_zero() {
        assert_eq!(range(&[999.0, 9.0, 29.0]), "9.0–999.0");
        assert_eq!(range(&[-0.01, -0.5, -0.2]), "-0.50 to -0.01");
        assert_eq!(range(&[2.5, -14.0]), "-14.0 to 2.5");
    }
}
