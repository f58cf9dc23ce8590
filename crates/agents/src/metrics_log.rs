//! Aggregates metrics over a log interval and writes one row per interval to
//! `metrics.csv` and the TensorBoard event file.

use std::collections::HashMap;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use aec_core::metrics::names;
use aec_core::{Error, Metrics, Result};

use crate::tensorboard::EventWriter;

/// The metric log of a run. Each row holds, per metric, the mean of the
/// values recorded since the previous row; a metric with no value in an
/// interval leaves its cell empty.
#[derive(Debug)]
pub struct MetricsLog {
    columns: Vec<String>,
    csv_path: PathBuf,
    csv: BufWriter<File>,
    events: EventWriter,
    pending: HashMap<String, (f64, u64)>,
}

impl MetricsLog {
    /// Creates `metrics.csv` (header: `step`, the public names, then
    /// `extra_columns`) and `tb/` under `run_dir`.
    pub fn create(run_dir: &Path, extra_columns: &[String]) -> Result<Self> {
        let mut columns: Vec<String> = names::ALL.iter().map(|s| s.to_string()).collect();
        for extra in extra_columns {
            if !columns.contains(extra) {
                columns.push(extra.clone());
            }
        }
        let csv_path = run_dir.join("metrics.csv");
        let file = File::create(&csv_path).map_err(|e| Error::io(&csv_path, e))?;
        let mut csv = BufWriter::new(file);
        writeln!(csv, "step,{}", columns.join(",")).map_err(|e| Error::io(&csv_path, e))?;
        Ok(MetricsLog {
            columns,
            csv_path,
            csv,
            events: EventWriter::create(&run_dir.join("tb"))?,
            pending: HashMap::new(),
        })
    }

    /// Adds one value of `name` to the current interval.
    pub fn record(&mut self, name: &str, value: f64) {
        let entry = self.pending.entry(name.to_string()).or_insert((0.0, 0));
        entry.0 += value;
        entry.1 += 1;
    }

    /// Adds every value of `metrics` to the current interval.
    pub fn record_all(&mut self, metrics: &Metrics) {
        for (name, value) in metrics.iter() {
            self.record(name, value);
        }
    }

    /// Writes the interval's means as the row of `step`, returns them, and
    /// starts a new interval. Metrics without a column still reach
    /// TensorBoard.
    pub fn write_row(&mut self, step: u64) -> Result<HashMap<String, f64>> {
        let means: HashMap<String, f64> = self
            .pending
            .drain()
            .map(|(name, (sum, count))| (name, sum / count as f64))
            .collect();
        let mut line = step.to_string();
        for column in &self.columns {
            line.push(',');
            if let Some(v) = means.get(column) {
                line.push_str(&v.to_string());
            }
        }
        writeln!(self.csv, "{line}").map_err(|e| Error::io(&self.csv_path, e))?;
        let mut sorted: Vec<(&str, f64)> = means.iter().map(|(n, v)| (n.as_str(), *v)).collect();
        sorted.sort_by(|a, b| a.0.cmp(b.0));
        self.events.scalars(step, sorted)?;
        Ok(means)
    }

    /// Flushes both files, so a crash loses nothing already logged.
    pub fn flush(&mut self) -> Result<()> {
        self.csv.flush().map_err(|e| Error::io(&self.csv_path, e))?;
        self.events.flush()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_hold_interval_means_with_empty_cells_for_missing_metrics() {
        let dir = tempfile::tempdir().unwrap();
        let mut log = MetricsLog::create(dir.path(), &["custom/x".to_string()]).unwrap();
        log.record(names::LOSS_ACTOR, 1.0);
        log.record(names::LOSS_ACTOR, 3.0);
        log.record("custom/x", 5.0);
        log.write_row(100).unwrap();
        log.record(names::EVAL_RETURN, -2.5);
        log.write_row(200).unwrap();
        log.flush().unwrap();
        let text = std::fs::read_to_string(dir.path().join("metrics.csv")).unwrap();
        let rows: Vec<Vec<&str>> = text.lines().map(|l| l.split(',').collect()).collect();
        let header = &rows[0];
        assert_eq!(header[0], "step");
        let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
        assert_eq!(rows[1][0], "100");
        assert_eq!(rows[1][col(names::LOSS_ACTOR)], "2");
        assert_eq!(rows[1][col("custom/x")], "5");
        assert_eq!(rows[1][col(names::EVAL_RETURN)], "");
        assert_eq!(rows[2][col(names::EVAL_RETURN)], "-2.5");
        assert_eq!(rows[2][col(names::LOSS_ACTOR)], "");
        assert!(rows.iter().all(|r| r.len() == header.len()));
    }
}
