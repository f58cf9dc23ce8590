//! `aec grid export`: a grid's runs as small files to commit (the book's
//! Results chapter is drawn from such copies): each run's `config.yaml`, its
//! `summary.json` once it finished, its `metrics.csv` thinned to the
//! evaluation steps, and the manifest. Unfinished runs come along as far as
//! they got, so that `aec table` counts their seeds as missing and `aec
//! plot` draws how far they got; `aec table` and `aec plot` read the copy as
//! they read the grid. Checkpoints, TensorBoard files and logs stay behind.

use std::path::{Path, PathBuf};

use super::manifest::{self, Manifest, RunState};
use super::run_state;

/// Which rows of each `metrics.csv` the copy keeps.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Rows {
    /// The rows at the steps that hold an evaluation (the final training
    /// row included): what `aec table` and the return and cost curves read.
    Eval,
    /// Every row: for curves of training metrics such as `probe/c_bias`.
    All,
}

/// What an export did.
#[derive(Debug, Default, PartialEq)]
pub struct Exported {
    /// Finished runs.
    pub finished: usize,
    /// Started runs without a final evaluation yet, with their last step.
    pub unfinished: Vec<(String, Option<u64>)>,
    /// Runs that had not logged a step: in the manifest only.
    pub not_started: usize,
    /// Bytes written.
    pub bytes: u64,
}

/// The evaluation column that marks an evaluation row.
const EVAL_MARK: &str = aec_core::metrics::names::EVAL_RETURN;

/// Copies the runs of the grid in `grid_dir` to `to`. A folder already at
/// `to` must be an earlier export of the same grid; its runs are replaced.
pub fn export(grid_dir: &Path, to: &Path, rows: Rows) -> anyhow::Result<Exported> {
    let source = Manifest::read(grid_dir)?;
    if std::path::absolute(grid_dir)? == std::path::absolute(to)? {
        anyhow::bail!("to {}: that is the grid's own folder", to.display());
    }
    clear_earlier_export(to, &source.name)?;
    let names = PortableNames::for_grid(&source);
    let mut entries = Vec::with_capacity(source.runs.len());
    let mut done = Exported::default();
    for entry in &source.runs {
        let from = grid_dir.join(&entry.id);
        let seen = run_state::observe(&from, &entry.config_hash);
        if seen.config_changed {
            anyhow::bail!("{}: {}", entry.id, seen.detail.unwrap_or_default());
        }
        let mut entry = entry.clone();
        entry.pid = None;
        entry.slurm_task = None;
        entry.config = names.portable(&entry.config);
        entry.state = seen.state;
        let metrics_path = from.join("metrics.csv");
        if !metrics_path.is_file() {
            done.not_started += 1;
            entries.push(entry);
            continue;
        }
        let dest = to.join(&entry.id);
        std::fs::create_dir_all(&dest)?;
        // Each file whole or not at all, as the run wrote it.
        let mut copy = |name: &str| -> anyhow::Result<()> {
            let bytes = std::fs::read(from.join(name))
                .map_err(|e| anyhow::anyhow!("{}: {e}", from.join(name).display()))?;
            aec_train::run_dir::write_atomic(&dest.join(name), &bytes)?;
            done.bytes += bytes.len() as u64;
            Ok(())
        };
        copy("config.yaml")?;
        if seen.state == RunState::Done {
            copy("summary.json")?;
            done.finished += 1;
        } else {
            done.unfinished.push((entry.id.clone(), seen.step));
        }
        let metrics = std::fs::read_to_string(&metrics_path)
            .map_err(|e| anyhow::anyhow!("{}: {e}", metrics_path.display()))?;
        let thinned = match rows {
            Rows::All => metrics,
            Rows::Eval => thin_to_eval_steps(&metrics),
        };
        aec_train::run_dir::write_atomic(&dest.join("metrics.csv"), thinned.as_bytes())?;
        done.bytes += thinned.len() as u64;
        entries.push(entry);
    }
    let from = std::path::absolute(grid_dir)?;
    let copy = Manifest {
        grid_file: names.portable(&source.grid_file),
        runs: entries,
        exported_from: Some(match relative_to_here(&from) {
            Some(below_here) => below_here,
            None => from.file_name().map_or(from.clone(), PathBuf::from),
        }),
        ..source
    };
    copy.write(to)?;
    Ok(done)
}

/// Removes the run folders of an earlier export of `name` at `to`; refuses
/// a folder that holds anything else, a grid's own folder above all (its
/// checkpoints are not for an export to remove).
fn clear_earlier_export(to: &Path, name: &str) -> anyhow::Result<()> {
    if !to.exists() {
        return Ok(());
    }
    let Some(earlier) = Manifest::read_if_any(to)? else {
        if std::fs::read_dir(to)?.next().is_some() {
            anyhow::bail!(
                "to {}: the folder holds files but no {}; export into a new or empty folder",
                to.display(),
                manifest::FILE
            );
        }
        return Ok(());
    };
    if earlier.exported_from.is_none() {
        anyhow::bail!(
            "to {}: it is a grid's own folder, not an export; give another folder",
            to.display()
        );
    }
    if earlier.name != name {
        anyhow::bail!(
            "to {}: it holds the grid `{}`, not `{name}`; give another folder",
            to.display(),
            earlier.name
        );
    }
    for entry in &earlier.runs {
        let dir = to.join(&entry.id);
        if dir.exists() {
            std::fs::remove_dir_all(&dir)?;
        }
    }
    Ok(())
}

/// The header and the rows at steps that hold an evaluation. A step's
/// training row and its evaluation row may be separate rows; both stay.
pub fn thin_to_eval_steps(metrics: &str) -> String {
    let mut lines = metrics.lines();
    let Some(header) = lines.next() else {
        return String::new();
    };
    let Some(mark) = header.split(',').position(|c| c == EVAL_MARK) else {
        return format!("{header}\n");
    };
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let eval_steps: std::collections::HashSet<&str> = rows
        .iter()
        .filter(|cells| cells.get(mark).is_some_and(|c| !c.is_empty()))
        .map(|cells| cells[0])
        .collect();
    let mut out = format!("{header}\n");
    for cells in rows.iter().filter(|cells| eval_steps.contains(cells[0])) {
        out.push_str(&cells.join(","));
        out.push('\n');
    }
    out
}

/// How a committed copy names the grid file and the presets: by no
/// machine's folders. A path below the working directory is named from it
/// (an export made in the repository names `examples/…`); any other from
/// the deepest folder that holds the grid file and every preset (a grid run
/// from a copy of `examples/` names `grids/…` and `configs/…`).
struct PortableNames {
    here: Option<PathBuf>,
    common: Option<PathBuf>,
}

impl PortableNames {
    fn for_grid(manifest: &Manifest) -> Self {
        let mut files = std::iter::once(&manifest.grid_file)
            .chain(manifest.runs.iter().map(|r| &r.config))
            .filter(|p| p.is_absolute());
        let first = files.next().and_then(|p| p.parent()).map(Path::to_path_buf);
        let common = files.fold(first, |common, path| {
            let common = common?;
            common
                .ancestors()
                .find(|folder| path.starts_with(folder))
                .map(Path::to_path_buf)
        });
        PortableNames {
            here: std::env::current_dir().ok(),
            common: common.filter(|c| c.parent().is_some()),
        }
    }

    fn portable(&self, path: &Path) -> PathBuf {
        [&self.here, &self.common]
            .into_iter()
            .flatten()
            .find_map(|base| path.strip_prefix(base).ok())
            .map_or_else(|| path.to_path_buf(), Path::to_path_buf)
    }
}

/// `path` relative to the working directory when it lies below it.
fn relative_to_here(path: &Path) -> Option<PathBuf> {
    let here = std::env::current_dir().ok()?;
    path.strip_prefix(here).ok().map(Path::to_path_buf)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_every_row_at_an_evaluation_step_and_no_other() {
        let metrics = "step,train/episode_return,eval/return,loss/actor\n\
                       1000,1.0,,\n\
                       2000,2.0,,0.5\n\
                       2000,,20.0,\n\
                       3000,3.0,,0.4\n\
                       4000,4.0,40.0,0.3\n";
        assert_eq!(
            thin_to_eval_steps(metrics),
            "step,train/episode_return,eval/return,loss/actor\n\
             2000,2.0,,0.5\n\
             2000,,20.0,\n\
             4000,4.0,40.0,0.3\n"
        );
    }

    #[test]
    fn a_log_without_evaluations_keeps_its_header_only() {
        assert_eq!(
            thin_to_eval_steps("step,loss/actor\n1,2\n"),
            "step,loss/actor\n"
        );
        assert_eq!(thin_to_eval_steps(""), "");
    }

    fn manifest(grid_file: &str, configs: &[&str]) -> Manifest {
        let runs: Vec<String> = configs
            .iter()
            .enumerate()
            .map(|(seed, config)| {
                format!(
                    r#"{{"id": "t/a/seed{seed}", "task": "t", "algorithm": "a", "variant": "a",
                        "seed": {seed}, "config": "{config}", "overrides": [],
                        "config_hash": "0", "steps": 1, "threads": 1, "state": "done"}}"#
                )
            })
            .collect();
        serde_json::from_str(&format!(
            r#"{{"format": 1, "name": "g", "grid_file": "{grid_file}", "runs": [{}]}}"#,
            runs.join(",")
        ))
        .unwrap()
    }

    #[test]
    fn a_copy_names_presets_from_the_folder_that_holds_them_and_the_grid_file() {
        let source = manifest(
            "/elsewhere/copy/examples/grids/g.yaml",
            &[
                "/elsewhere/copy/examples/configs/point_run/sac.yaml",
                "/elsewhere/copy/examples/configs/point_goal/sac.yaml",
            ],
        );
        let names = PortableNames::for_grid(&source);
        assert_eq!(names.portable(&source.grid_file), Path::new("grids/g.yaml"));
        assert_eq!(
            names.portable(&source.runs[1].config),
            Path::new("configs/point_goal/sac.yaml")
        );
        // Files with no folder in common but the root keep their paths.
        let scattered = manifest("/a/g.yaml", &["/b/sac.yaml"]);
        let names = PortableNames::for_grid(&scattered);
        assert_eq!(
            names.portable(Path::new("/b/sac.yaml")),
            Path::new("/b/sac.yaml")
        );
        // Paths below the working directory are named from it.
        let here = std::env::current_dir().unwrap();
        let below = here.join("examples/grids/g.yaml");
        assert_eq!(names.portable(&below), Path::new("examples/grids/g.yaml"));
    }
}
