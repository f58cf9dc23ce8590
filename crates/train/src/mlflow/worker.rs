//! The sender thread: its queue of rows and end-of-run items, retries with
//! a growing pause, and the deadline at the end of the run.

use std::collections::VecDeque;
use std::path::PathBuf;
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use serde_json::{json, Value};

use super::client::{Client, Failure, REQUEST_TIMEOUT};
use super::values::{mlflow_key, now_ms};
use super::{
    Message, MlflowReport, MlflowState, MlflowTarget, Row, RunEnd, BATCH_METRICS, BATCH_PARAMS,
    FINISH_WAIT, MAX_BACKOFF,
};

pub(super) enum Pending {
    Row(Row),
    Summary(u64, Vec<(String, f64)>),
    Artifact(PathBuf),
    End(RunEnd),
}

pub(super) struct Worker {
    pub(super) client: Client,
    pub(super) target: MlflowTarget,
    pub(super) run_dir: PathBuf,
    pub(super) state: MlflowState,
    pub(super) queue: VecDeque<Pending>,
    pub(super) report: MlflowReport,
    /// The run's own first rows the server already holds (see
    /// [`MlflowTracker::start`]).
    pub(super) skip_live: usize,
    /// The run of `mlflow.json` is continued: it is set running again.
    pub(super) reopened: bool,
    /// When the end of the run stops waiting for the server.
    pub(super) deadline: Option<Instant>,
}

impl Worker {
    pub(super) fn run(mut self, receiver: Receiver<Message>) -> MlflowReport {
        let mut backoff = Duration::ZERO;
        let mut retry_at = Instant::now();
        let mut connected = true;
        loop {
            // Wait for work, or for the next retry, or for the deadline.
            let now = Instant::now();
            let until = match self.deadline {
                Some(d) => d.min(retry_at.max(now)),
                None if self.queue.is_empty() => now + Duration::from_secs(3600),
                None => retry_at,
            };
            let wait = until.saturating_duration_since(now);
            let mut messages = Vec::new();
            if connected {
                match receiver.recv_timeout(wait) {
                    Ok(m) => messages.push(m),
                    Err(RecvTimeoutError::Timeout) => {}
                    Err(RecvTimeoutError::Disconnected) => {
                        // The run ended without finishing (a panic): a last
                        // short try.
                        connected = false;
                        self.deadline.get_or_insert(now + Duration::from_secs(2));
                        retry_at = now;
                    }
                }
                messages.extend(receiver.try_iter());
            } else {
                std::thread::sleep(wait);
            }
            for message in messages {
                match message {
                    Message::Row(row) => {
                        if self.skip_live > 0 {
                            self.skip_live -= 1;
                        } else {
                            self.queue.push_back(Pending::Row(row));
                        }
                    }
                    Message::Flush => retry_at = Instant::now(),
                    Message::Finish(finish) => {
                        if let Some((step, summary)) = finish.summary {
                            self.queue.push_back(Pending::Summary(step, summary));
                        }
                        // The status first: a run whose artifacts cannot be
                        // stored still ends.
                        self.queue.push_back(Pending::End(finish.status));
                        self.queue
                            .extend(finish.artifacts.into_iter().map(Pending::Artifact));
                        self.report.ended = finish.status == RunEnd::Finished;
                        self.deadline = Some(Instant::now() + FINISH_WAIT);
                        retry_at = Instant::now();
                    }
                }
            }
            if Instant::now() >= retry_at && !self.queue.is_empty() {
                match self.send_queued() {
                    Ok(()) => backoff = Duration::ZERO,
                    Err(e) => {
                        self.report.last_error = Some(e);
                        backoff = (backoff * 2).max(Duration::from_secs(1)).min(MAX_BACKOFF);
                        // Near the end, retry every half second.
                        let pause = if self.deadline.is_some() {
                            Duration::from_millis(500)
                        } else {
                            backoff
                        };
                        retry_at = Instant::now() + pause;
                    }
                }
            }
            if let Some(d) = self.deadline {
                if self.queue.is_empty() || Instant::now() >= d {
                    break;
                }
            }
        }
        self.account_unsent();
        self.report
    }

    fn account_unsent(&mut self) {
        let steps: Vec<u64> = self
            .queue
            .iter()
            .filter_map(|p| match p {
                Pending::Row(r) => Some(r.step),
                _ => None,
            })
            .collect();
        self.report.rows_unsent = steps.len();
        self.report.unsent_steps = steps.first().zip(steps.last()).map(|(a, b)| (*a, *b));
        self.report.finished = self.queue.is_empty();
        if !self.state.run_id.is_empty() {
            self.report.run_id = Some(self.state.run_id.clone());
        }
    }

    /// The time a request may take: the client's timeout, or what is left
    /// before the deadline; `None` once it has passed.
    fn time_left(&self) -> Option<Duration> {
        match self.deadline {
            None => Some(REQUEST_TIMEOUT),
            Some(d) => {
                let left = d.saturating_duration_since(Instant::now());
                (!left.is_zero()).then(|| left.min(REQUEST_TIMEOUT))
            }
        }
    }

    /// Runs one request within the time left, counting what the server
    /// refuses for good; `Ok(false)` for a refused item, to be dropped.
    fn attempt(
        &mut self,
        request: impl FnOnce(&Client, Duration) -> std::result::Result<(), Failure>,
    ) -> std::result::Result<bool, String> {
        let Some(time) = self.time_left() else {
            return Err("out of time at the end of the run".into());
        };
        match request(&self.client, time) {
            Ok(()) => Ok(true),
            Err(Failure::Refused(e)) => {
                self.report.refused += 1;
                self.report.last_error = Some(e);
                Ok(false)
            }
            Err(Failure::Retry(e)) => Err(e),
        }
    }

    /// Sends the queue's head until it is empty or the server fails.
    fn send_queued(&mut self) -> std::result::Result<(), String> {
        self.ensure_run()?;
        while let Some(head) = self.queue.front() {
            match head {
                Pending::Row(_) => {
                    // Consecutive rows, up to MLflow's batch size (a row of
                    // more metrics than that goes in parts).
                    let mut metrics = Vec::new();
                    let mut rows = 0;
                    let mut last_step = None;
                    for pending in &self.queue {
                        let Pending::Row(row) = pending else { break };
                        if rows > 0 && metrics.len() + row.metrics.len() > BATCH_METRICS {
                            break;
                        }
                        metrics.extend(row.metrics.iter().map(|(k, v)| {
                            json!({"key": mlflow_key(k), "value": v, "timestamp": row.timestamp_ms, "step": row.step})
                        }));
                        rows += 1;
                        last_step = Some(row.step);
                    }
                    let run_id = self.state.run_id.clone();
                    let mut all = true;
                    for part in metrics.chunks(BATCH_METRICS) {
                        all &= self
                            .attempt(|c, t| c.log_batch(&run_id, part.to_vec(), Vec::new(), t))?;
                    }
                    self.queue.drain(..rows);
                    if all {
                        self.report.rows_sent += rows;
                    }
                    self.state.rows += rows as u64;
                    self.state.last_step = last_step;
                    let _ = self.state.write(&self.run_dir);
                }
                Pending::Summary(step, summary) => {
                    let timestamp = now_ms();
                    let metrics: Vec<Value> = summary
                        .iter()
                        .map(|(k, v)| json!({"key": mlflow_key(k), "value": v, "timestamp": timestamp, "step": step}))
                        .collect();
                    let run_id = self.state.run_id.clone();
                    self.attempt(|c, t| c.log_batch(&run_id, metrics, Vec::new(), t))?;
                    self.queue.pop_front();
                }
                Pending::Artifact(path) => {
                    let (uri, path) = (self.state.artifact_uri.clone(), path.clone());
                    self.attempt(|c, t| c.upload_artifact(&uri, &path, t))?;
                    self.queue.pop_front();
                }
                Pending::End(end) => {
                    let (run_id, status) = (self.state.run_id.clone(), end.status());
                    self.attempt(|c, t| c.set_status(&run_id, status, t))?;
                    self.queue.pop_front();
                }
            }
        }
        Ok(())
    }

    /// Creates the experiment and the run on first contact (or reopens the
    /// run of `mlflow.json`), and logs the parameters once.
    fn ensure_run(&mut self) -> std::result::Result<(), String> {
        let Some(time) = self.time_left() else {
            return Err("out of time at the end of the run".into());
        };
        if self.state.run_id.is_empty() {
            let experiment_id = self
                .client
                .experiment_id(&self.target.experiment, time)
                .map_err(|f| f.text().to_string())?;
            let (run_id, artifact_uri) = self
                .client
                .create_run(
                    &experiment_id,
                    &self.target.run_name,
                    &self.target.tags,
                    time,
                )
                .map_err(|f| f.text().to_string())?;
            self.state = MlflowState {
                tracking_uri: self.target.tracking_uri.clone(),
                experiment_id,
                run_id,
                artifact_uri,
                params_logged: false,
                rows: self.state.rows,
                last_step: self.state.last_step,
            };
            let _ = self.state.write(&self.run_dir);
        } else if self.reopened {
            let run_id = self.state.run_id.clone();
            self.attempt(|c, t| c.set_status(&run_id, "RUNNING", t))?;
            self.reopened = false;
        }
        if !self.state.params_logged {
            let run_id = self.state.run_id.clone();
            let chunks: Vec<Vec<Value>> = self
                .target
                .params
                .chunks(BATCH_PARAMS)
                .map(|chunk| {
                    chunk
                        .iter()
                        .map(|(k, v)| json!({"key": mlflow_key(k), "value": v}))
                        .collect()
                })
                .collect();
            for params in chunks {
                self.attempt(|c, t| c.log_batch(&run_id, Vec::new(), params, t))?;
            }
            self.state.params_logged = true;
            let _ = self.state.write(&self.run_dir);
        }
        Ok(())
    }
}
