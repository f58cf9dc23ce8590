//! Aggregates metrics over a log interval and writes one row per interval to
//! `metrics.csv` and the TensorBoard event file.

use std::collections::HashMap;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

use aec_core::metrics::{check_name, names};
use aec_core::{Error, Metrics, Result};
use serde::{Deserialize, Serialize};

use crate::tensorboard::EventWriter;

/// The metric log of a run. Each row holds, per metric, the mean of the
/// values recorded since the previous row; a metric with no value in an
/// interval leaves its cell empty.
#[derive(Debug)]
pub struct MetricsLog {
    columns: Vec<String>,
    csv_path: PathBuf,
    csv: BufWriter<File>,
    /// The TensorBoard event file, unless `train.trackers` leaves it out.
    events: Option<EventWriter>,
    pending: HashMap<String, (f64, u64)>,
}

/// Where a log stands at a checkpoint: the files' lengths, and the sums and
/// counts of the interval in progress, so that a resumed run writes the
/// same next row as one that never stopped.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct LogPosition {
    /// Bytes of `metrics.csv` written.
    pub csv_bytes: u64,
    /// The event file's name under `tb/` (empty for a run without
    /// TensorBoard).
    pub events_file: String,
    /// Bytes of the event file written.
    pub events_bytes: u64,
    /// `(metric, sum, count)`, sorted by metric.
    pub pending: Vec<(String, f64, u64)>,
}

impl MetricsLog {
    /// Creates `metrics.csv` (header: `step`, the public names, then
    /// `extra_columns`) and, with `tensorboard`, `tb/` under `run_dir`.
    pub fn create(run_dir: &Path, extra_columns: &[String], tensorboard: bool) -> Result<Self> {
        let columns = Self::columns(extra_columns)?;
        let csv_path = run_dir.join(crate::run_dir::METRICS);
        let file = File::create(&csv_path).map_err(|e| Error::io(&csv_path, e))?;
        let mut csv = BufWriter::new(file);
        writeln!(csv, "step,{}", columns.join(",")).map_err(|e| Error::io(&csv_path, e))?;
        Ok(MetricsLog {
            columns,
            csv_path,
            csv,
            events: if tensorboard {
                Some(EventWriter::create(
                    &run_dir.join(crate::run_dir::TENSORBOARD),
                )?)
            } else {
                None
            },
            pending: HashMap::new(),
        })
    }

    /// Reopens the log of a run at `position`: both files are cut to their
    /// lengths there and appended to. The CSV header must be the one this
    /// agent writes. A run resumed with `tensorboard` that had no event
    /// file starts one (its rows from here on); one resumed without it
    /// leaves its event file as it was.
    pub fn reopen(
        run_dir: &Path,
        extra_columns: &[String],
        position: &LogPosition,
        tensorboard: bool,
    ) -> Result<Self> {
        let columns = Self::columns(extra_columns)?;
        let csv_path = run_dir.join(crate::run_dir::METRICS);
        let io = |e| Error::io(&csv_path, e);
        let text_start = {
            let mut header = String::new();
            let file = File::open(&csv_path).map_err(io)?;
            std::io::BufRead::read_line(&mut std::io::BufReader::new(file), &mut header)
                .map_err(io)?;
            header
        };
        let expected = format!("step,{}", columns.join(","));
        if text_start.trim_end() != expected {
            return Err(Error::State(format!(
                "{}: its header is not the one this agent writes; was the agent changed?",
                csv_path.display()
            )));
        }
        let file = std::fs::OpenOptions::new()
            .write(true)
            .open(&csv_path)
            .map_err(io)?;
        let len = file.metadata().map_err(io)?.len();
        if len < position.csv_bytes {
            return Err(Error::State(format!(
                "{} has {len} bytes, fewer than the {} its checkpoint recorded",
                csv_path.display(),
                position.csv_bytes
            )));
        }
        file.set_len(position.csv_bytes).map_err(io)?;
        let mut file = file;
        std::io::Seek::seek(&mut file, std::io::SeekFrom::End(0)).map_err(io)?;
        let tb_dir = run_dir.join(crate::run_dir::TENSORBOARD);
        let events = if !tensorboard {
            None
        } else if position.events_file.is_empty() {
            Some(EventWriter::create(&tb_dir)?)
        } else {
            let path = run_dir
                .join(crate::run_dir::TENSORBOARD)
                .join(&position.events_file);
            Some(EventWriter::reopen(&path, position.events_bytes)?)
        };
        Ok(MetricsLog {
            columns,
            csv_path: csv_path.clone(),
            csv: BufWriter::new(file),
            events,
            pending: position
                .pending
                .iter()
                .map(|(name, sum, count)| (name.clone(), (*sum, *count)))
                .collect(),
        })
    }

    /// Flushes and syncs both files, and returns where the log stands.
    pub fn position(&mut self) -> Result<LogPosition> {
        self.csv.flush().map_err(|e| Error::io(&self.csv_path, e))?;
        let file = self.csv.get_ref();
        file.sync_data().map_err(|e| Error::io(&self.csv_path, e))?;
        let csv_bytes = file
            .metadata()
            .map_err(|e| Error::io(&self.csv_path, e))?
            .len();
        let events_bytes = match &mut self.events {
            Some(events) => events.sync()?,
            None => 0,
        };
        let mut pending: Vec<(String, f64, u64)> = self
            .pending
            .iter()
            .map(|(name, (sum, count))| (name.clone(), *sum, *count))
            .collect();
        pending.sort_by(|a, b| a.0.cmp(&b.0));
        Ok(LogPosition {
            csv_bytes,
            events_file: self
                .events
                .as_ref()
                .and_then(|e| e.path().file_name())
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default(),
            events_bytes,
            pending,
        })
    }

    /// The public names, then `extra_columns` in order; every name is
    /// checked ([`aec_core::metrics::check_name`]), so a bad one is refused
    /// before the header is written.
    fn columns(extra_columns: &[String]) -> Result<Vec<String>> {
        let mut columns: Vec<String> = names::ALL.iter().map(|s| s.to_string()).collect();
        for extra in extra_columns {
            check_name(extra)?;
            if !columns.contains(extra) {
                columns.push(extra.clone());
            }
        }
        Ok(columns)
    }

    /// Adds one value of `name` to the current interval. A name never
    /// declared as a column still reaches TensorBoard, so it is checked the
    /// first time it is seen.
    pub fn record(&mut self, name: &str, value: f64) -> Result<()> {
        let entry = match self.pending.get_mut(name) {
            Some(entry) => entry,
            None => {
                if !self.columns.iter().any(|c| c == name) {
                    check_name(name)?;
                }
                self.pending.entry(name.to_string()).or_insert((0.0, 0))
            }
        };
        entry.0 += value;
        entry.1 += 1;
        Ok(())
    }

    /// Adds every value of `metrics` to the current interval.
    pub fn record_all(&mut self, metrics: &Metrics) -> Result<()> {
        for (name, value) in metrics.iter() {
            self.record(name, value)?;
        }
        Ok(())
    }

    /// Writes the interval's means as the row of `step`, returns them, and
    /// starts a new interval. Metrics without a column still reach
    /// TensorBoard.
    /// The means the next row would write, without writing it.
    pub fn pending_means(&self) -> HashMap<String, f64> {
        self.pending
            .iter()
            .map(|(name, (sum, count))| (name.clone(), sum / *count as f64))
            .collect()
    }

    /// Writes the pending means as the row of `step` to `metrics.csv` and
    /// TensorBoard, and returns them.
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
        if let Some(events) = &mut self.events {
            events.scalars(step, sorted)?;
        }
        Ok(means)
    }

    /// Flushes both files, so a crash loses nothing already logged.
    pub fn flush(&mut self) -> Result<()> {
        self.csv.flush().map_err(|e| Error::io(&self.csv_path, e))?;
        match &mut self.events {
            Some(events) => events.flush(),
            None => Ok(()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_reopened_log_drops_what_followed_its_position_and_continues_the_interval() {
        let extra = ["custom/x".to_string()];
        // Steps 0..4, one value each, a row after every odd step.
        let record = |log: &mut MetricsLog, steps: std::ops::Range<u64>| {
            for step in steps {
                log.record(names::LOSS_ACTOR, step as f64 + 0.1).unwrap();
                if step % 2 == 1 {
                    log.write_row(step).unwrap();
                }
            }
        };
        let straight = tempfile::tempdir().unwrap();
        let mut log = MetricsLog::create(straight.path(), &extra, true).unwrap();
        record(&mut log, 0..4);
        log.flush().unwrap();

        let resumed = tempfile::tempdir().unwrap();
        let mut log = MetricsLog::create(resumed.path(), &extra, true).unwrap();
        record(&mut log, 0..3);
        // A checkpoint mid-interval: step 2's value is pending.
        let position = log.position().unwrap();
        assert_eq!(
            position.pending,
            vec![(names::LOSS_ACTOR.to_string(), 2.1, 1)]
        );
        // What the run wrote after its checkpoint, before it was killed.
        record(&mut log, 3..8);
        log.flush().unwrap();
        drop(log);
        let mut log = MetricsLog::reopen(resumed.path(), &extra, &position, true).unwrap();
        record(&mut log, 3..4);
        log.flush().unwrap();
        let read = |d: &Path| std::fs::read_to_string(d.join("metrics.csv")).unwrap();
        assert_eq!(read(resumed.path()), read(straight.path()));
        let events = |d: &Path| {
            let tb = d.join("tb");
            let file = std::fs::read_dir(&tb).unwrap().next().unwrap().unwrap();
            std::fs::metadata(file.path()).unwrap().len()
        };
        // Same events (wall times differ in value, not in size).
        assert_eq!(events(resumed.path()), events(straight.path()));

        let err = MetricsLog::reopen(resumed.path(), &[], &position, true).unwrap_err();
        assert!(err.to_string().contains("header"), "{err}");
    }

    #[test]
    fn rows_hold_interval_means_with_empty_cells_for_missing_metrics() {
        let dir = tempfile::tempdir().unwrap();
        let mut log = MetricsLog::create(dir.path(), &["custom/x".to_string()], true).unwrap();
        log.record(names::LOSS_ACTOR, 1.0).unwrap();
        log.record(names::LOSS_ACTOR, 3.0).unwrap();
        log.record("custom/x", 5.0).unwrap();
        log.write_row(100).unwrap();
        log.record(names::EVAL_RETURN, -2.5).unwrap();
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
