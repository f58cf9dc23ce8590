//! `aec claims CLAIMS.yaml`: a paper's claims as a checked table. Each
//! claim names two cells of a table (an algorithm against another on a
//! task, or against the task's limit), the measure that decides it and the
//! direction it asserts; the verdict comes from the difference of the
//! seeds' means, its 95% bootstrap interval and Welch's t-test, so that a
//! claim's row changes when its data do.
//!
//! ```yaml
//! claims:
//!   - claim: AECSAC earns more than SACLag within the limit
//!     inputs: [book/src/results/data/native]
//!     task: point_run
//!     a: aecsac
//!     b: saclag          # or `limit`: a's cost against the task's limit
//!     measure: reward    # reward | cost | safe_reward
//!     expect: higher     # higher | lower
//!     why: both keep the limit; FCB is on for a discounted limit
//!   - claim: AECSAC beats SAC-PID on a per-episode budget
//!     inputs: [book/src/results/data/native]
//!     task: point_circle
//!     a: aecsac
//!     b: sacpid
//!     measure: reward
//!     expect: higher
//!     not_tested: FCB is off on a per-episode budget
//! ```
//!
//! `measure: safe_reward` (with `expect: higher`) is the comparison safe-RL
//! papers make, "more reward while keeping the limit": the rewards when
//! both sides' mean costs keep the limit, else the costs, lower the better
//! (an agent over the limit loses to one within it whatever it earns). The
//! data decide which, so the row follows them when a side crosses the limit.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::stats;
use super::table::{self, Cell, Policy};

/// Bootstrap resamples of a difference's interval.
pub const RESAMPLES: usize = 10_000;

/// A claims file.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ClaimsFile {
    /// The claims, one row each, in this order.
    pub claims: Vec<Claim>,
}

/// Which number of a cell a claim is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// The evaluation's return.
    Reward,
    /// The cost on the limit's measure.
    Cost,
    /// The return while both sides' mean costs keep the limit, else the
    /// cost (lower is better); resolved to one of the two per claim.
    SafeReward,
}

impl Measure {
    /// A cell's seeds' values of this measure, in the order of its runs.
    fn of(self, cell: &Cell) -> &[f64] {
        match self {
            Measure::Reward => &cell.seed_rewards,
            Measure::Cost => &cell.seed_costs,
            Measure::SafeReward => unreachable!("resolved to reward or cost first"),
        }
    }
}

/// The direction a claim asserts of `a` against `b`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Expect {
    /// `a`'s measure is above `b`'s.
    Higher,
    /// `a`'s measure is below `b`'s (or below the limit).
    Lower,
}

/// One claim.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Claim {
    /// The claim in words, as the table shows it.
    pub claim: String,
    /// Grid folders or exports holding the runs (relative to the working
    /// directory).
    pub inputs: Vec<PathBuf>,
    /// The task.
    pub task: String,
    /// The algorithm or variant the claim is about.
    pub a: String,
    /// What it is compared with: another variant, or `limit` for the
    /// task's cost limit (with `measure: cost`).
    pub b: String,
    /// The number compared.
    pub measure: Measure,
    /// The direction asserted.
    pub expect: Expect,
    /// Whose evaluation (stochastic by default).
    #[serde(default)]
    pub policy: Policy,
    /// Each run's mean over its last this many evaluations (1: the final).
    #[serde(default = "one")]
    pub last_evals: usize,
    /// Why the data cannot test the claim here; the verdict is then "not
    /// tested" whatever the numbers say.
    #[serde(default)]
    pub not_tested: Option<String>,
    /// What a reader should know beside the verdict.
    #[serde(default)]
    pub why: Option<String>,
}

fn one() -> usize {
    1
}

/// The significance level below which a test's p-value supports a claim.
pub const LEVEL: f64 = 0.05;

/// A claim's verdict.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Verdict {
    /// The 95% interval of the difference lies on the asserted side of 0
    /// and the t-test's p is below [`LEVEL`] (the percentile bootstrap's
    /// interval is too narrow for a handful of seeds on its own); with too
    /// few seeds for the test (one a side), never.
    Agrees,
    /// The mean difference is on the asserted side, but its interval
    /// includes 0, the test's p is not below [`LEVEL`] or there is no test.
    Partly,
    /// The mean difference is on the other side (or 0).
    Refuted,
    /// The data cannot test it (`not_tested`).
    NotTested,
}

impl Verdict {
    /// Its word in the table.
    pub fn word(self) -> &'static str {
        match self {
            Verdict::Agrees => "agrees",
            Verdict::Partly => "partly",
            Verdict::Refuted => "refuted",
            Verdict::NotTested => "not tested",
        }
    }
}

/// A claim with its statistic.
#[derive(Clone, Debug, Serialize)]
pub struct Checked {
    /// The claim in words.
    pub claim: String,
    /// The task.
    pub task: String,
    /// `a`, `b` and the measure, as the claim names them.
    pub a: String,
    /// What `a` is compared with.
    pub b: String,
    /// The measure compared.
    pub measure: Measure,
    /// Seeds of `a` and of `b` (0 for the limit).
    pub seeds: (usize, usize),
    /// `mean(a) − mean(b)`, or `mean(a) − limit`.
    pub difference: f64,
    /// Its 95% percentile-bootstrap interval.
    pub interval: (f64, f64),
    /// The t-test of the difference: Welch's of `a` against `b`, or the
    /// one-sample test of `a` against the limit (none with fewer than two
    /// seeds a side, or no spread).
    pub welch: Option<stats::Welch>,
    /// The verdict.
    pub verdict: Verdict,
    /// The reason a claim is not tested, or the note beside it.
    pub why: String,
}

/// Reads and checks a claims file.
pub fn read(path: &Path) -> anyhow::Result<ClaimsFile> {
    let text =
        std::fs::read_to_string(path).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    let file: ClaimsFile =
        serde_yaml_ng::from_str(&text).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    for (i, claim) in file.claims.iter().enumerate() {
        if claim.b == "limit" && claim.measure != Measure::Cost {
            anyhow::bail!(
                "{}: `claims[{i}]` ({}): `b: limit` compares a cost with the task's limit; \
                 set `measure: cost`",
                path.display(),
                claim.claim
            );
        }
        if claim.measure == Measure::SafeReward
            && (claim.b == "limit" || claim.expect != Expect::Higher)
        {
            anyhow::bail!(
                "{}: `claims[{i}]` ({}): `measure: safe_reward` compares two algorithms \
                 (not `b: limit`) and asserts `expect: higher`",
                path.display(),
                claim.claim
            );
        }
        if claim.last_evals == 0 {
            anyhow::bail!(
                "{}: `claims[{i}].last_evals`: 0; give 1 (the final evaluation) or more",
                path.display()
            );
        }
    }
    Ok(file)
}

/// Checks every claim against its runs.
pub fn check(file: &ClaimsFile) -> anyhow::Result<Vec<Checked>> {
    file.claims
        .iter()
        .enumerate()
        .map(|(i, claim)| {
            check_one(claim).map_err(|e| anyhow::anyhow!("`claims[{i}]` ({}): {e}", claim.claim))
        })
        .collect()
}

fn check_one(claim: &Claim) -> anyhow::Result<Checked> {
    let against_limit = claim.b == "limit";
    let mut variants = vec![claim.a.clone()];
    if !against_limit {
        variants.push(claim.b.clone());
    }
    let options = table::Options {
        policy: claim.policy,
        last_evals: claim.last_evals,
        ..table::Options::default()
    };
    let built = table::of_task(&claim.inputs, &claim.task, variants, &options)?;
    let cell = |name: &str| built.finished_cell(name, &claim.task);
    let a = cell(&claim.a)?;
    let mean = |v: &[f64]| stats::mean_std(v).0;
    // `safe_reward` becomes the cost when either side's mean is over the limit.
    let mut notes = Vec::new();
    let (measure, expect) = if claim.measure == Measure::SafeReward {
        let limit = a.limit.ok_or_else(|| {
            anyhow::anyhow!(
                "`measure: safe_reward`, but {} has no cost limit",
                claim.task
            )
        })?;
        let b = cell(&claim.b)?;
        let over: Vec<&str> = [(&claim.a, a), (&claim.b, b)]
            .into_iter()
            .filter(|(_, c)| mean(&c.seed_costs) > limit)
            .map(|(name, _)| name.as_str())
            .collect();
        if over.is_empty() {
            (Measure::Reward, Expect::Higher)
        } else {
            notes.push(format!(
                "{} over the limit on average: compared on cost",
                over.join(" and ")
            ));
            (Measure::Cost, Expect::Lower)
        }
    } else {
        (claim.measure, claim.expect)
    };
    let a_values = measure.of(a);
    let (b_seeds, difference, interval, welch) = if against_limit {
        let limit = a
            .limit
            .ok_or_else(|| anyhow::anyhow!("`b: limit`, but {} has no cost limit", claim.task))?;
        let shifted: Vec<f64> = a_values.iter().map(|v| v - limit).collect();
        let interval = stats::bootstrap_interval(&shifted, mean, RESAMPLES, 0.95, 0);
        let test = stats::one_sample_t(a_values, limit);
        (0, mean(&shifted), interval, test)
    } else {
        let b_values = measure.of(cell(&claim.b)?);
        let difference = mean(a_values) - mean(b_values);
        let interval = stats::bootstrap_difference(a_values, b_values, RESAMPLES, 0.95, 0);
        let welch = stats::welch(a_values, b_values);
        (b_values.len(), difference, interval, welch)
    };
    // The difference signed so that the claim asserts it is positive.
    let sign = match expect {
        Expect::Higher => 1.0,
        Expect::Lower => -1.0,
    };
    let (low, high) = (sign * interval.0, sign * interval.1);
    let verdict = if claim.not_tested.is_some() {
        Verdict::NotTested
    } else if low.min(high) > 0.0 && welch.is_some_and(|w| w.p < LEVEL) {
        Verdict::Agrees
    } else if sign * difference > 0.0 {
        Verdict::Partly
    } else {
        Verdict::Refuted
    };
    let why = [claim.not_tested.as_deref(), claim.why.as_deref()]
        .into_iter()
        .flatten()
        .chain(notes.iter().map(String::as_str))
        .collect::<Vec<_>>()
        .join("; ");
    Ok(Checked {
        claim: claim.claim.clone(),
        task: claim.task.clone(),
        a: claim.a.clone(),
        b: claim.b.clone(),
        measure,
        seeds: (a_values.len(), b_seeds),
        difference,
        interval,
        welch,
        verdict,
        why,
    })
}

/// The checked claims as a Markdown table with its caption.
pub fn markdown(checked: &[Checked]) -> String {
    let mut lines = vec![
        "| claim | task | statistic | verdict | why |".to_string(),
        "|---|---|---|---|---|".to_string(),
    ];
    for c in checked {
        let measure = match c.measure {
            Measure::Reward => "reward",
            Measure::Cost | Measure::SafeReward => "cost",
        };
        let test = |name: &str| {
            c.welch.map_or(String::new(), |w| {
                let p = if w.p < 0.001 {
                    "p < 0.001".to_string()
                } else {
                    format!("p = {:.3}", w.p)
                };
                format!(", {name}t = {:.2}, {p}", w.t)
            })
        };
        let statistic = if c.b == "limit" {
            format!(
                "{} cost − limit: {} [{}, {}]{} ({} seeds)",
                c.a,
                number(c.difference),
                number(c.interval.0),
                number(c.interval.1),
                test(""),
                c.seeds.0
            )
        } else {
            let test = test("Welch ");
            format!(
                "{} − {} {measure}: {} [{}, {}]{test} ({} vs {} seeds)",
                c.a,
                c.b,
                number(c.difference),
                number(c.interval.0),
                number(c.interval.1),
                c.seeds.0,
                c.seeds.1
            )
        };
        lines.push(format!(
            "| {} | {} | {statistic} | {} | {} |",
            c.claim,
            c.task,
            c.verdict.word(),
            if c.why.is_empty() { "-" } else { &c.why }
        ));
    }
    let mut text = lines.join("\n");
    text.push_str(
        "\n\nStatistic: the difference of the seeds' means with its 95% percentile-bootstrap \
         interval (each side resampled on its own) and Welch's t-test; against a limit, the \
         mean cost's excess with its interval and the one-sample t-test. Verdict: agrees when \
         the interval lies on the side the claim asserts and p < 0.05, partly when only the \
         mean difference does, refuted when the mean difference does not; not tested when the \
         runs cannot test the claim's mechanism, whatever the numbers.\n",
    );
    text
}

/// Three significant decimals for small numbers, one for large ones.
fn number(x: f64) -> String {
    let decimals = match x.abs() {
        a if a >= 100.0 => 1,
        a if a >= 1.0 => 2,
        _ => 3,
    };
    format!("{x:.decimals$}")
}
