//! Runs found under the folders given to a plot or a table: a
//! grid folder (its manifest names every run), a run folder, or any folder
//! holding run folders; and what each run wrote (metrics, summary, limit).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use aec_core::CostLimit;
use aec_train::run_dir::{CONFIG, METRICS};
use aec_train::Summary;

use crate::grid::manifest::{self, Manifest};

/// A run and where it belongs in a plot or table.
#[derive(Clone, Debug)]
pub struct RunRef {
    /// The task: a plot's column, a table's column.
    pub task: String,
    /// The line of a plot, the row of a table.
    pub variant: String,
    /// The run's folder.
    pub dir: PathBuf,
}

/// Which of the runs found a plot or table shows, and in what order.
#[derive(Clone, Debug, Default)]
pub struct Selection {
    /// Only these tasks, in this order (`point_run`, `point_circle`).
    pub tasks: Vec<String>,
    /// Only these algorithms or variants, in this order: a plot's lines, a
    /// table's rows (`aecsac`, `aecsac_no_aec`).
    pub variants: Vec<String>,
}

impl Selection {
    /// The runs of the chosen tasks and variants, ordered as the lists
    /// name them (runs of an unlisted kind keep the order found); a name
    /// that matches no run is an error naming the ones there are.
    pub fn apply(&self, runs: Vec<RunRef>) -> anyhow::Result<Vec<RunRef>> {
        let check = |field: &str, wanted: &[String], found: Vec<String>| -> anyhow::Result<()> {
            for name in wanted {
                if !found.contains(name) {
                    anyhow::bail!(
                        "{field} {name}: no run has it; the runs have {}",
                        found.join(", ")
                    );
                }
            }
            Ok(())
        };
        check(
            "tasks",
            &self.tasks,
            ordered(runs.iter().map(|r| r.task.as_str())),
        )?;
        check(
            "variants",
            &self.variants,
            ordered(runs.iter().map(|r| r.variant.as_str())),
        )?;
        let rank = |list: &[String], name: &str| list.iter().position(|n| n == name);
        let mut chosen: Vec<RunRef> = runs
            .into_iter()
            .filter(|r| self.tasks.is_empty() || rank(&self.tasks, &r.task).is_some())
            .filter(|r| self.variants.is_empty() || rank(&self.variants, &r.variant).is_some())
            .collect();
        chosen.sort_by_key(|r| (rank(&self.tasks, &r.task), rank(&self.variants, &r.variant)));
        Ok(chosen)
    }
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
        if input.join(manifest::FILE).is_file() {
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
    if dir.join(CONFIG).is_file() {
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
    let config: serde_yaml_ng::Value = std::fs::read_to_string(dir.join(CONFIG))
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

/// A run's `metrics.csv` as columns of (step, value), empty cells left out;
/// none for a run that has not logged yet (a grid's pending run).
pub fn read_metrics(dir: &Path) -> anyhow::Result<BTreeMap<String, Vec<(f64, f64)>>> {
    let path = dir.join(METRICS);
    if !path.exists() {
        return Ok(BTreeMap::new());
    }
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
    let with_discount = |limit: CostLimit| CostLimit {
        gamma: limit.discount(),
        ..limit
    };
    if let Some(summary) = read_summary(dir) {
        if let Some(l) = summary.cost_limit {
            return Some(with_discount(CostLimit {
                limit: l.limit,
                kind: l.kind,
                gamma: l.gamma,
            }));
        }
    }
    let config: serde_yaml_ng::Value =
        serde_yaml_ng::from_str(&std::fs::read_to_string(dir.join(CONFIG)).ok()?).ok()?;
    let cost = serde_json::to_value(&config["env"]["cost"]).ok()?;
    Some(with_discount(CostLimit {
        limit: cost["limit"].as_f64()?,
        kind: serde_json::from_value(cost["kind"].clone()).ok()?,
        gamma: cost["gamma"].as_f64(),
    }))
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

/// The run's `summary.json`, if it finished (and the file reads).
pub fn read_summary(dir: &Path) -> Option<Summary> {
    Summary::read(dir).ok().flatten()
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

/// Keys a table's or plot's cell may differ in: the seed, and settings that
/// change how a run is run, not what it learns.
pub const CELL_FREE_KEYS: [&str; 7] = [
    "seed",
    "train.threads",
    "train.checkpoint_every",
    "train.checkpoint_keep",
    "train.video_every",
    "train.trackers",
    // and every key under it: a tracked run's names and tags
    "train.mlflow",
];

/// Whether configs may differ at `key` within one cell: a key of
/// [`CELL_FREE_KEYS`] or under one.
pub fn is_cell_free(key: &str) -> bool {
    aec_core::config::is_at_or_under(key, &CELL_FREE_KEYS)
}

/// Refuses to pool runs that are not seeds of one experiment: within each
/// cell (task × variant), a seed that appears twice, or configs that differ
/// in anything but [`CELL_FREE_KEYS`], is an error naming the folders and
/// the keys (two grids of different budgets given together, say).
pub fn check_cells(runs: &[RunRef]) -> anyhow::Result<()> {
    // Per (task, variant): its runs with their resolved configs.
    type Members<'a> = Vec<(&'a RunRef, serde_yaml_ng::Value)>;
    let mut cells: Vec<((&str, &str), Members<'_>)> = Vec::new();
    for run in runs {
        let Some(config) = resolved_config(&run.dir) else {
            continue; // a run that has not written its config yet
        };
        let key = (run.task.as_str(), run.variant.as_str());
        match cells.iter_mut().find(|(k, _)| *k == key) {
            Some((_, members)) => members.push((run, config)),
            None => cells.push((key, vec![(run, config)])),
        }
    }
    for ((task, variant), members) in &cells {
        let (first, first_config) = &members[0];
        let mut seeds: Vec<(i64, &Path)> = Vec::new();
        for (run, config) in members {
            if let Some(seed) = config["seed"].as_i64() {
                if let Some((_, other)) = seeds.iter().find(|(s, _)| *s == seed) {
                    anyhow::bail!(
                        "{task} / {variant}: seed {seed} appears twice, in {} and {}; a cell \
                         pools distinct seeds of one experiment: give one of the two folders",
                        other.display(),
                        run.dir.display()
                    );
                }
                seeds.push((seed, &run.dir));
            }
            let differing: Vec<String> = aec_core::config::differences(first_config, config)
                .into_iter()
                .filter(|(key, _, _)| !is_cell_free(key))
                .map(|(key, a, b)| format!("{key}: {a} against {b}"))
                .collect();
            if !differing.is_empty() {
                anyhow::bail!(
                    "{task} / {variant}: {} and {} are not seeds of one experiment; their configs \
                     differ in {}. Tabulate or plot them apart (one input at a time), or give \
                     them different variant names",
                    first.dir.display(),
                    run.dir.display(),
                    differing.join(", ")
                );
            }
        }
    }
    Ok(())
}

/// The run's `config.yaml` resolved by this build (so that a key added
/// since with its old behaviour as default does not set two runs apart).
fn resolved_config(dir: &Path) -> Option<serde_yaml_ng::Value> {
    let text = std::fs::read_to_string(dir.join(CONFIG)).ok()?;
    serde_yaml_ng::from_str(&crate::grid::run_state::resolved_by_this_build(text)).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(task: &str, variant: &str, seed: u32) -> RunRef {
        RunRef {
            task: task.into(),
            variant: variant.into(),
            dir: PathBuf::from(format!("{task}/{variant}/seed{seed}")),
        }
    }

    #[test]
    fn a_selection_keeps_the_named_kinds_in_the_named_order() {
        let runs = vec![
            run("a", "sac", 0),
            run("a", "aecsac", 0),
            run("b", "sac", 0),
            run("b", "aecsac", 0),
            run("a", "aecsac", 1),
        ];
        let selection = Selection {
            tasks: vec!["b".into(), "a".into()],
            variants: vec!["aecsac".into()],
        };
        let chosen: Vec<PathBuf> = selection
            .apply(runs.clone())
            .unwrap()
            .into_iter()
            .map(|r| r.dir)
            .collect();
        let want: Vec<PathBuf> = ["b/aecsac/seed0", "a/aecsac/seed0", "a/aecsac/seed1"]
            .iter()
            .map(PathBuf::from)
            .collect();
        assert_eq!(chosen, want);
        assert_eq!(Selection::default().apply(runs.clone()).unwrap().len(), 5);
        let wrong = Selection {
            tasks: vec!["c".into()],
            variants: vec![],
        };
        let err = wrong.apply(runs).unwrap_err().to_string();
        assert_eq!(err, "tasks c: no run has it; the runs have a, b");
    }

    /// A run folder of `variant` holding a config of `seed` and `steps`.
    fn written(root: &Path, grid: &str, seed: u32, steps: u32) -> RunRef {
        let dir = root.join(grid).join(format!("sac/seed{seed}"));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(
            dir.join(CONFIG),
            format!(
                "seed: {seed}\ntrain:\n  steps: {steps}\n  threads: {}\n",
                seed + 1
            ),
        )
        .unwrap();
        RunRef {
            task: "point_run".into(),
            variant: "sac".into(),
            dir,
        }
    }

    #[test]
    fn seeds_of_one_experiment_pool_and_two_experiments_or_a_seed_twice_are_refused() {
        let root = tempfile::tempdir().unwrap();
        let a0 = written(root.path(), "a", 0, 1500);
        let a1 = written(root.path(), "a", 1, 1500);
        // Seeds and thread counts may differ within a cell.
        check_cells(&[a0.clone(), a1.clone()]).unwrap();

        let b0 = written(root.path(), "b", 0, 3000);
        let b2 = written(root.path(), "b", 2, 3000);
        let err = check_cells(&[a0.clone(), a1.clone(), b2.clone()])
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("point_run / sac")
                && err.contains(&a0.dir.display().to_string())
                && err.contains(&b2.dir.display().to_string())
                && err.contains("train.steps: 1500 against 3000"),
            "{err}"
        );
        let err = check_cells(&[a0.clone(), b0.clone()])
            .unwrap_err()
            .to_string();
        assert!(err.contains("seed 0 appears twice"), "{err}");
        // Different variants are different cells.
        let mut other = b0.clone();
        other.variant = "sac-long".into();
        check_cells(&[a0, a1, other]).unwrap();
    }
}
