//! Runs found under the folders given to `aec plot` and `aec table`: a
//! grid folder (its manifest names every run), a run folder, or any folder
//! holding run folders; and what each run wrote (metrics, summary, limit).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use aec_core::CostLimit;

use super::manifest::Manifest;

/// A run and where it belongs in a plot or table.
#[derive(Clone, Debug)]
pub struct RunRef {
    pub task: String,
    /// The line of a plot, the row of a table.
    pub variant: String,
    pub dir: PathBuf,
}

/// Every run under `inputs`, in the order found.
pub fn discover(inputs: &[PathBuf]) -> anyhow::Result<Vec<RunRef>> {
    let mut runs = Vec::new();
    for input in inputs {
        if !input.is_dir() {
            anyhow::bail!(
                "{}: not a folder (give a grid folder or run folders)",
                input.display()
            );
        }
        if input.join(super::manifest::FILE).is_file() {
            let manifest = Manifest::read(input)?;
            for entry in manifest.runs {
                runs.push(RunRef {
                    task: entry.task,
                    variant: entry.variant,
                    dir: input.join(&entry.id),
                });
            }
        } else {
            let before = runs.len();
            find_runs(input, &mut runs)?;
            if runs.len() == before {
                anyhow::bail!(
                    "{}: holds no run (a run folder has config.yaml and metrics.csv)",
                    input.display()
                );
            }
        }
    }
    Ok(runs)
}

fn find_runs(dir: &Path, runs: &mut Vec<RunRef>) -> anyhow::Result<()> {
    if dir.join("config.yaml").is_file() {
        runs.push(describe_run(dir));
        return Ok(());
    }
    let mut children: Vec<PathBuf> = std::fs::read_dir(dir)?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_dir())
        .collect();
    children.sort();
    for child in children {
        find_runs(&child, runs)?;
    }
    Ok(())
}

/// A run outside a grid: its task is its env (`id` or `type`), its
/// variant the folder's name (its parent's, for `seed<k>` folders).
fn describe_run(dir: &Path) -> RunRef {
    let config: serde_yaml_ng::Value = std::fs::read_to_string(dir.join("config.yaml"))
        .ok()
        .and_then(|t| serde_yaml_ng::from_str(&t).ok())
        .unwrap_or_default();
    let env = &config["env"];
    let task = env["id"]
        .as_str()
        .or(env["type"].as_str())
        .unwrap_or("task")
        .to_string();
    let name = |p: &Path| {
        p.file_name()
            .map_or(String::new(), |n| n.to_string_lossy().into_owned())
    };
    let own = name(dir);
    let variant = if own.starts_with("seed") && own[4..].chars().all(|c| c.is_ascii_digit()) {
        dir.parent().map_or(own.clone(), name)
    } else {
        own
    };
    RunRef {
        task,
        variant,
        dir: dir.to_path_buf(),
    }
}

/// A run's `metrics.csv` as columns of (step, value), empty cells left out.
pub fn read_metrics(dir: &Path) -> anyhow::Result<BTreeMap<String, Vec<(f64, f64)>>> {
    let path = dir.join("metrics.csv");
    let text =
        std::fs::read_to_string(&path).map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap_or_default().split(',').collect();
    let mut columns: BTreeMap<String, Vec<(f64, f64)>> = header
        .iter()
        .skip(1)
        .map(|name| (name.to_string(), Vec::new()))
        .collect();
    for line in lines {
        let cells: Vec<&str> = line.split(',').collect();
        if cells.len() != header.len() {
            continue; // a row being written
        }
        let Ok(step) = cells[0].parse::<f64>() else {
            continue;
        };
        for (name, cell) in header.iter().zip(&cells).skip(1) {
            if let Ok(value) = cell.parse::<f64>() {
                if value.is_finite() {
                    columns
                        .get_mut(*name)
                        .expect("named in the header")
                        .push((step, value));
                }
            }
        }
    }
    Ok(columns)
}

/// The run's limit: from `summary.json` when it finished, else from the
/// `env.cost` block of its `config.yaml`. A discounted limit's default
/// discount is filled in, so both sources compare equal.
pub fn limit(dir: &Path) -> Option<CostLimit> {
    let from = |value: &serde_json::Value| -> Option<CostLimit> {
        let limit = CostLimit {
            limit: value["limit"].as_f64()?,
            kind: serde_json::from_value(value["kind"].clone()).ok()?,
            gamma: value["gamma"].as_f64(),
        };
        Some(CostLimit {
            gamma: limit.discount(),
            ..limit
        })
    };
    if let Some(summary) = read_summary(dir) {
        if let Some(limit) = from(&summary["cost_limit"]) {
            return Some(limit);
        }
    }
    let config: serde_yaml_ng::Value =
        serde_yaml_ng::from_str(&std::fs::read_to_string(dir.join("config.yaml")).ok()?).ok()?;
    let cost = serde_json::to_value(&config["env"]["cost"]).ok()?;
    from(&cost)
}

/// The limit all of `runs` were trained under; `None` when they have none
/// or differ.
pub fn shared_limit<'a>(runs: impl IntoIterator<Item = &'a RunRef>) -> Option<CostLimit> {
    let limits: Vec<CostLimit> = runs.into_iter().filter_map(|r| limit(&r.dir)).collect();
    limits
        .first()
        .copied()
        .filter(|l| limits.iter().all(|m| m == l))
}

/// Whether the cost to compare with `limit` is the discounted cost return
/// (a discounted limit) rather than the cost per episode (a budget, or no
/// limit).
pub fn bounds_discounted_cost(limit: Option<&CostLimit>) -> bool {
    limit.is_some_and(|l| l.kind == aec_core::LimitKind::Discounted)
}

/// The run's `summary.json`, if it finished.
pub fn read_summary(dir: &Path) -> Option<serde_json::Value> {
    serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).ok()?).ok()
}

/// Names in order of first appearance.
pub fn ordered<'a>(names: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut seen: Vec<String> = Vec::new();
    for name in names {
        if !seen.iter().any(|s| s == name) {
            seen.push(name.to_string());
        }
    }
    seen
}
