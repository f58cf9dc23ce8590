//! MLflow tracking through its REST API (`/api/2.0/mlflow/…`), on a thread
//! of its own, so that a server that is down or slow never stops or slows
//! training.
//!
//! The training thread hands every log row to [`MlflowTracker::row`]
//! (a channel send, never blocking). The sender thread creates or reopens
//! the run, logs the resolved config as parameters once, and sends the rows
//! in batches; on an error it keeps them queued and retries with a growing
//! pause (1 s doubling to 30 s). At a checkpoint it is told to try at once;
//! at the end of the run it gets [`FINISH_WAIT`] to send what is left, the
//! summary as final metrics and the config and summary files as artifacts,
//! and reports what it could not send. Those rows stay in `metrics.csv`.
//!
//! `mlflow.json` in the run directory holds the run's id and the last step
//! the server has, so that a resumed run continues the same MLflow run:
//! rows the server already has are not sent again (a resumed run logs the
//! same rows, bit for bit), and rows it missed are sent from
//! `metrics.csv`.

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver, RecvTimeoutError, Sender};
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use aec_core::{Error, Result};
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};

/// The file in the run directory that ties it to its MLflow run.
pub const STATE_FILE: &str = "mlflow.json";
/// How long the end of a run waits for the server to take what is queued.
pub const FINISH_WAIT: Duration = Duration::from_secs(10);
/// The longest pause between retries.
const MAX_BACKOFF: Duration = Duration::from_secs(30);
/// MLflow's limits per `log-batch` request.
const BATCH_METRICS: usize = 1000;
const BATCH_PARAMS: usize = 100;
/// MLflow's limit on a parameter value's length (6000 characters in 2.x
/// and 3.x); longer values are cut, and say so.
const PARAM_VALUE_MAX: usize = 6000;

/// Where and as what a run is logged.
#[derive(Clone, Debug, PartialEq)]
pub struct MlflowTarget {
    /// `http://host:port`, without a trailing slash.
    pub tracking_uri: String,
    /// The experiment's name.
    pub experiment: String,
    /// The run's name.
    pub run_name: String,
    /// The run's tags.
    pub tags: Vec<(String, String)>,
    /// The resolved config as `(dotted key, value)`.
    pub params: Vec<(String, String)>,
}

/// What `mlflow.json` holds.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct MlflowState {
    /// The server the run was logged to.
    pub tracking_uri: String,
    /// The experiment's id.
    pub experiment_id: String,
    /// The run's id.
    pub run_id: String,
    /// Where the server keeps the run's artifacts.
    pub artifact_uri: String,
    /// The parameters were logged.
    pub params_logged: bool,
    /// How many of the run's log rows the server has, in `metrics.csv`'s
    /// order: a resumed run sends the CSV's rows from there, and skips as
    /// many of its own first rows as the server holds beyond the CSV.
    pub rows: u64,
    /// The step of the last of them.
    pub last_step: Option<u64>,
}

impl MlflowState {
    /// `mlflow.json` of `run_dir`, if it has one that reads.
    pub fn read(run_dir: &Path) -> Option<MlflowState> {
        let text = std::fs::read_to_string(run_dir.join(STATE_FILE)).ok()?;
        serde_json::from_str(&text).ok()
    }

    fn write(&self, run_dir: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self).expect("the state serialises");
        crate::run_dir::write_atomic(&run_dir.join(STATE_FILE), text.as_bytes())
    }
}

/// What the sender could not do, reported at the end.
#[derive(Clone, Debug, Default, PartialEq, Serialize)]
pub struct MlflowReport {
    /// The MLflow run, once created.
    pub run_id: Option<String>,
    /// Rows the server took.
    pub rows_sent: usize,
    /// Rows it did not, and their first and last step.
    pub rows_unsent: usize,
    /// The steps of the first and last row not sent.
    pub unsent_steps: Option<(u64, u64)>,
    /// Everything queued was sent (for a finished run: the summary, the
    /// status and the artifacts too).
    pub finished: bool,
    /// The run ended (it was not stopped to be resumed).
    pub ended: bool,
    /// Items the server refused for good (an HTTP 4xx), dropped so that
    /// the rest goes on.
    pub refused: usize,
    /// The last error from the server, if any.
    pub last_error: Option<String>,
}

impl MlflowReport {
    /// A line for the end of the run when something was not sent.
    pub fn warning(&self, tracking_uri: &str) -> Option<String> {
        let error = self.last_error.as_deref().unwrap_or("no answer");
        let refused = if self.refused > 0 {
            format!(" ({} item(s) refused by the server)", self.refused)
        } else {
            String::new()
        };
        let resume = if !self.ended && self.run_id.is_some() {
            ", and `aec resume` sends them"
        } else {
            ""
        };
        match (self.rows_unsent, self.unsent_steps) {
            (0, _) if self.finished && self.refused == 0 => None,
            (0, _) => Some(format!(
                "mlflow: not everything reached {tracking_uri}{refused} ({error}); \
                 summary.json and config.yaml hold it"
            )),
            (n, Some((first, last))) => Some(format!(
                "mlflow: {n} log row(s), steps {first} to {last}, {}were not sent to \
                 {tracking_uri}{refused} ({error}); they are in metrics.csv{resume}",
                if self.ended && !self.finished {
                    "and the summary "
                } else {
                    ""
                },
            )),
            (n, None) => Some(format!("mlflow: {n} log row(s) were not sent ({error})")),
        }
    }
}

enum Message {
    Row(Row),
    Flush,
    Finish(Finish),
}

#[derive(Clone, Debug)]
struct Row {
    step: u64,
    timestamp_ms: i64,
    metrics: Vec<(String, f64)>,
}

struct Finish {
    /// The summary as final metrics at `step`, the files to upload, and
    /// the MLflow status the run ends in.
    summary: Option<(u64, Vec<(String, f64)>)>,
    artifacts: Vec<PathBuf>,
    status: RunEnd,
}

/// How a run's session ended, as MLflow's run status.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RunEnd {
    /// Every step ran: `FINISHED`.
    Finished,
    /// Stopped with a checkpoint, to be resumed: `KILLED` until then.
    Stopped,
    /// Ended by an error: `FAILED`.
    Failed,
}

impl RunEnd {
    fn status(self) -> &'static str {
        match self {
            RunEnd::Finished => "FINISHED",
            RunEnd::Stopped => "KILLED",
            RunEnd::Failed => "FAILED",
        }
    }
}

/// The training thread's end of the sender.
pub struct MlflowTracker {
    sender: Sender<Message>,
    reports: Receiver<MlflowReport>,
    tracking_uri: String,
}

impl std::fmt::Debug for MlflowTracker {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MlflowTracker")
            .field("tracking_uri", &self.tracking_uri)
            .finish_non_exhaustive()
    }
}

impl MlflowTracker {
    /// Starts the sender for the run in `run_dir`. A resumed run whose
    /// `mlflow.json` names a run on the same server continues it, after
    /// sending the rows of `metrics.csv` up to `resume_step` the server
    /// missed.
    pub fn start(target: MlflowTarget, run_dir: &Path, resume_step: Option<u64>) -> Self {
        let tracking_uri = target.tracking_uri.clone();
        let state = MlflowState::read(run_dir)
            .filter(|s| s.tracking_uri == tracking_uri)
            .unwrap_or_default();
        // A resumed run's CSV holds its rows up to the checkpoint: those the
        // server lacks are sent first, and as many of the run's own first
        // rows as the server holds beyond them (sent before a crash, and
        // logged again now) are skipped.
        let mut queue = VecDeque::new();
        let mut skip_live = 0;
        if resume_step.is_some() {
            let rows = rows_from_csv(run_dir);
            let have = usize::try_from(state.rows).unwrap_or(usize::MAX);
            skip_live = have.saturating_sub(rows.len());
            queue.extend(rows.into_iter().skip(have).map(Pending::Row));
        }
        let (sender, receiver) = channel();
        let (report_sender, reports) = channel();
        let reopened = !state.run_id.is_empty();
        let worker = Worker {
            client: Client::new(&tracking_uri),
            target,
            run_dir: run_dir.to_path_buf(),
            state,
            queue,
            report: MlflowReport::default(),
            skip_live,
            reopened,
            deadline: None,
        };
        std::thread::Builder::new()
            .name("mlflow".into())
            .spawn(move || {
                let _ = report_sender.send(worker.run(receiver));
            })
            .expect("a thread starts");
        MlflowTracker {
            sender,
            reports,
            tracking_uri,
        }
    }

    /// Queues the row of `step`.
    pub fn row(&self, step: u64, metrics: &std::collections::HashMap<String, f64>) {
        let mut metrics: Vec<(String, f64)> = metrics
            .iter()
            .filter(|(_, v)| v.is_finite())
            .map(|(k, v)| (k.clone(), *v))
            .collect();
        metrics.sort_by(|a, b| a.0.cmp(&b.0));
        let _ = self.sender.send(Message::Row(Row {
            step,
            timestamp_ms: now_ms(),
            metrics,
        }));
    }

    /// Asks the sender to try what is queued now (at a checkpoint).
    pub fn flush(&self) {
        let _ = self.sender.send(Message::Flush);
    }

    /// Ends the sender: sends the summary (a finished run's, at its last
    /// step), sets the run's status and uploads `artifacts`, waiting at most
    /// [`FINISH_WAIT`] for the server, and says what could not be sent. A
    /// sender still busy after that is left behind.
    pub fn finish(
        self,
        summary: Option<(u64, Vec<(String, f64)>)>,
        artifacts: Vec<PathBuf>,
        status: RunEnd,
    ) -> MlflowReport {
        let _ = self.sender.send(Message::Finish(Finish {
            summary,
            artifacts,
            status,
        }));
        // The sender checks its deadline before every request, each of
        // which times out within it; a second of grace covers the last.
        match self
            .reports
            .recv_timeout(FINISH_WAIT + Duration::from_secs(2))
        {
            Ok(report) => report,
            Err(_) => MlflowReport {
                ended: status == RunEnd::Finished,
                last_error: Some("the sender did not finish in time".into()),
                ..MlflowReport::default()
            },
        }
    }

    /// The server.
    pub fn tracking_uri(&self) -> &str {
        &self.tracking_uri
    }
}

enum Pending {
    Row(Row),
    Summary(u64, Vec<(String, f64)>),
    Artifact(PathBuf),
    End(RunEnd),
}

struct Worker {
    client: Client,
    target: MlflowTarget,
    run_dir: PathBuf,
    state: MlflowState,
    queue: VecDeque<Pending>,
    report: MlflowReport,
    /// The run's own first rows the server already holds (see
    /// [`MlflowTracker::start`]).
    skip_live: usize,
    /// The run of `mlflow.json` is continued: it is set running again.
    reopened: bool,
    /// When the end of the run stops waiting for the server.
    deadline: Option<Instant>,
}

/// Why a request did not go through.
enum Failure {
    /// The server refused it for good (HTTP 4xx other than 408 and 429):
    /// the item is dropped.
    Refused(String),
    /// The server is down, slow or failing: the item stays queued.
    Retry(String),
}

impl Failure {
    fn text(&self) -> &str {
        match self {
            Failure::Refused(t) | Failure::Retry(t) => t,
        }
    }
}

impl Worker {
    fn run(mut self, receiver: Receiver<Message>) -> MlflowReport {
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

/// `name` as MLflow accepts a metric or parameter key: letters, digits,
/// `_ - . : /` and spaces; anything else becomes `_`.
pub fn mlflow_key(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_alphanumeric() || "_-.:/ ".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

/// The REST calls the tracker makes.
struct Client {
    base: String,
    agent: ureq::Agent,
}

/// The longest any one request may take.
const REQUEST_TIMEOUT: Duration = Duration::from_secs(5);

impl Client {
    fn new(tracking_uri: &str) -> Self {
        Client {
            base: tracking_uri.trim_end_matches('/').to_string(),
            agent: ureq::AgentBuilder::new()
                .timeout_connect(Duration::from_secs(2))
                .timeout(REQUEST_TIMEOUT)
                .build(),
        }
    }

    fn post(
        &self,
        endpoint: &str,
        body: &Value,
        time: Duration,
    ) -> std::result::Result<Value, Failure> {
        let url = format!("{}/api/2.0/mlflow/{endpoint}", self.base);
        answer(
            self.agent
                .post(&url)
                .timeout(time)
                .set("Content-Type", "application/json")
                .send_string(&body.to_string()),
        )
    }

    fn experiment_by_name(
        &self,
        name: &str,
        time: Duration,
    ) -> std::result::Result<Value, Failure> {
        let url = format!("{}/api/2.0/mlflow/experiments/get-by-name", self.base);
        answer(
            self.agent
                .get(&url)
                .timeout(time)
                .query("experiment_name", name)
                .call(),
        )
    }

    fn experiment_id(&self, name: &str, time: Duration) -> std::result::Result<String, Failure> {
        let missing = |f: &Failure| f.text().contains("RESOURCE_DOES_NOT_EXIST");
        match self.experiment_by_name(name, time) {
            Ok(v) => id_at(&v, "/experiment/experiment_id"),
            Err(f) if missing(&f) => {
                match self.post("experiments/create", &json!({ "name": name }), time) {
                    Ok(v) => id_at(&v, "/experiment_id"),
                    // Another run of the grid created it first.
                    Err(f) if f.text().contains("RESOURCE_ALREADY_EXISTS") => id_at(
                        &self.experiment_by_name(name, time)?,
                        "/experiment/experiment_id",
                    ),
                    Err(f) => Err(f),
                }
            }
            Err(f) => Err(f),
        }
    }

    fn create_run(
        &self,
        experiment_id: &str,
        run_name: &str,
        tags: &[(String, String)],
        time: Duration,
    ) -> std::result::Result<(String, String), Failure> {
        let tags: Vec<Value> = tags
            .iter()
            .map(|(k, v)| json!({"key": mlflow_key(k), "value": v}))
            .collect();
        let v = self.post(
            "runs/create",
            &json!({
                "experiment_id": experiment_id,
                "run_name": run_name,
                "start_time": now_ms(),
                "tags": tags,
            }),
            time,
        )?;
        let run_id = id_at(&v, "/run/info/run_id")?;
        let artifact_uri = v
            .pointer("/run/info/artifact_uri")
            .and_then(Value::as_str)
            .unwrap_or_default()
            .to_string();
        Ok((run_id, artifact_uri))
    }

    fn log_batch(
        &self,
        run_id: &str,
        metrics: Vec<Value>,
        params: Vec<Value>,
        time: Duration,
    ) -> std::result::Result<(), Failure> {
        self.post(
            "runs/log-batch",
            &json!({"run_id": run_id, "metrics": metrics, "params": params}),
            time,
        )
        .map(|_| ())
    }

    fn set_status(
        &self,
        run_id: &str,
        status: &str,
        time: Duration,
    ) -> std::result::Result<(), Failure> {
        let mut body = json!({"run_id": run_id, "status": status});
        if status != "RUNNING" {
            body["end_time"] = json!(now_ms());
        }
        self.post("runs/update", &body, time).map(|_| ())
    }

    /// Uploads `path` into the run's artifacts: through the server's
    /// artifact proxy for an `mlflow-artifacts:` root (`mlflow server`'s
    /// default), by copying for an absolute local one on a server on this
    /// machine; any other store is refused.
    fn upload_artifact(
        &self,
        artifact_uri: &str,
        path: &Path,
        time: Duration,
    ) -> std::result::Result<(), Failure> {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let bytes = std::fs::read(path)
            .map_err(|e| Failure::Refused(format!("{}: {e}", path.display())))?;
        if let Some(rest) = artifact_uri.strip_prefix("mlflow-artifacts:") {
            // `mlflow-artifacts:/1/<run>/artifacts`, or with an authority,
            // `mlflow-artifacts://host:port/1/<run>/artifacts`.
            let rest = match rest.strip_prefix("//") {
                Some(with_host) => with_host.split_once('/').map_or("", |(_, p)| p),
                None => rest,
            };
            let rest = rest.trim_start_matches('/');
            let url = format!(
                "{}/api/2.0/mlflow-artifacts/artifacts/{rest}/{name}",
                self.base
            );
            return answer(self.agent.put(&url).timeout(time).send_bytes(&bytes)).map(|_| ());
        }
        let folder = artifact_uri.strip_prefix("file://").unwrap_or(artifact_uri);
        let local_server = ["http://127.0.0.1", "http://localhost", "http://[::1]"]
            .iter()
            .any(|p| self.base.starts_with(p));
        if !folder.starts_with('/') || !local_server {
            return Err(Failure::Refused(format!(
                "the run's artifact store `{artifact_uri}` is neither the server's proxy \
                 (mlflow-artifacts:, `mlflow server`'s default) nor an absolute folder of a \
                 server on this machine"
            )));
        }
        let refused = |e: std::io::Error| Failure::Refused(format!("{folder}/{name}: {e}"));
        std::fs::create_dir_all(folder).map_err(refused)?;
        std::fs::write(Path::new(folder).join(&name), bytes).map_err(refused)
    }
}

/// The JSON of a reply, or why there is none: MLflow's `error_code` and
/// message with the HTTP status (a 4xx other than 408 and 429 is a refusal),
/// or the transport's failure.
fn answer(
    reply: std::result::Result<ureq::Response, ureq::Error>,
) -> std::result::Result<Value, Failure> {
    match reply {
        Ok(response) => {
            let text = response
                .into_string()
                .map_err(|e| Failure::Retry(e.to_string()))?;
            if text.trim().is_empty() {
                return Ok(Value::Null);
            }
            serde_json::from_str(&text)
                .map_err(|e| Failure::Retry(format!("unreadable reply: {e}")))
        }
        Err(ureq::Error::Status(code, response)) => {
            let text = format!(
                "HTTP {code}: {}",
                response.into_string().unwrap_or_default().trim()
            );
            if (400..500).contains(&code) && code != 408 && code != 429 {
                Err(Failure::Refused(text))
            } else {
                Err(Failure::Retry(text))
            }
        }
        Err(e) => Err(Failure::Retry(e.to_string())),
    }
}

fn id_at(v: &Value, pointer: &str) -> std::result::Result<String, Failure> {
    v.pointer(pointer)
        .and_then(Value::as_str)
        .map(str::to_string)
        .ok_or_else(|| Failure::Retry(format!("the reply lacks {pointer}: {v}")))
}

fn now_ms() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as i64)
}

/// The rows of `metrics.csv`, their filled cells as metrics.
fn rows_from_csv(run_dir: &Path) -> Vec<Row> {
    let Ok(text) = std::fs::read_to_string(run_dir.join(crate::run_dir::METRICS)) else {
        return Vec::new();
    };
    let mut lines = text.lines();
    let Some(header) = lines.next() else {
        return Vec::new();
    };
    let columns: Vec<&str> = header.split(',').collect();
    lines
        .filter_map(|line| {
            let cells: Vec<&str> = line.split(',').collect();
            let step = cells.first()?.parse().ok()?;
            let metrics = columns
                .iter()
                .zip(&cells)
                .skip(1)
                .filter_map(|(c, v)| Some((c.to_string(), v.parse::<f64>().ok()?)))
                .filter(|(_, v)| v.is_finite())
                .collect();
            Some(Row {
                step,
                timestamp_ms: now_ms(),
                metrics,
            })
        })
        .collect()
}

/// The resolved config as MLflow parameters: one `(dotted key, value)` per
/// leaf (`agent.cost_critic.reducer.pid.kp`), lists and empty maps as their
/// YAML, values cut to MLflow's 6000 characters.
pub fn config_params(config_yaml: &str) -> Result<Vec<(String, String)>> {
    let tree: serde_yaml_ng::Value = serde_yaml_ng::from_str(config_yaml)
        .map_err(|e| Error::State(format!("the resolved config does not read: {e}")))?;
    let mut out = Vec::new();
    flatten("", &tree, &mut out);
    Ok(out)
}

fn flatten(prefix: &str, value: &serde_yaml_ng::Value, out: &mut Vec<(String, String)>) {
    use serde_yaml_ng::Value as Y;
    match value {
        Y::Mapping(map) if !map.is_empty() => {
            for (k, v) in map {
                let key = match k {
                    Y::String(s) => s.clone(),
                    other => serde_yaml_ng::to_string(other)
                        .unwrap_or_default()
                        .trim()
                        .to_string(),
                };
                let path = if prefix.is_empty() {
                    key
                } else {
                    format!("{prefix}.{key}")
                };
                flatten(&path, v, out);
            }
        }
        Y::String(s) => out.push((prefix.to_string(), cut(s.clone()))),
        other => {
            let text = serde_json::to_string(other).unwrap_or_else(|_| {
                serde_yaml_ng::to_string(other)
                    .unwrap_or_default()
                    .trim()
                    .to_string()
            });
            out.push((prefix.to_string(), cut(text)));
        }
    }
}

fn cut(mut value: String) -> String {
    if value.chars().count() > PARAM_VALUE_MAX {
        value = value.chars().take(PARAM_VALUE_MAX - 12).collect();
        value.push_str(" … (cut)");
    }
    value
}

/// A finished run's summary as final metrics: every number of
/// `summary.json` under `summary/` (`summary/eval/return_mean`).
pub fn summary_metrics(summary: &Value) -> Vec<(String, f64)> {
    let mut out = Vec::new();
    fn walk(prefix: &str, v: &Value, out: &mut Vec<(String, f64)>) {
        match v {
            Value::Object(map) => {
                for (k, v) in map {
                    walk(&format!("{prefix}/{k}"), v, out);
                }
            }
            Value::Number(n) => {
                if let Some(x) = n.as_f64().filter(|x| x.is_finite()) {
                    out.push((prefix.to_string(), x));
                }
            }
            Value::Bool(b) => out.push((prefix.to_string(), f64::from(u8::from(*b)))),
            _ => {}
        }
    }
    walk("summary", summary, &mut out);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_config_flattens_to_dotted_keys_and_the_summary_to_numbers() {
        let params = config_params(
            "seed: 3\nagent:\n  type: sac\n  hidden: [64, 64]\n  pid: {kp: 0.5}\ntrain:\n  mlflow: {tags: {}}\n",
        )
        .unwrap();
        assert_eq!(
            params,
            vec![
                ("seed".to_string(), "3".to_string()),
                ("agent.type".into(), "sac".into()),
                ("agent.hidden".into(), "[64,64]".into()),
                ("agent.pid.kp".into(), "0.5".into()),
                ("train.mlflow.tags".into(), "{}".into()),
            ]
        );
        let metrics = summary_metrics(&json!({
            "steps": 400, "eval": {"return_mean": 1.5, "episodes": 2},
            "cost_limit": {"met": true, "measure": "text"}, "peak_resident_mb": null
        }));
        assert_eq!(
            metrics,
            vec![
                ("summary/cost_limit/met".to_string(), 1.0),
                ("summary/eval/episodes".into(), 2.0),
                ("summary/eval/return_mean".into(), 1.5),
                ("summary/steps".into(), 400.0),
            ]
        );
        assert!(cut("x".repeat(7000)).chars().count() <= PARAM_VALUE_MAX);
    }

    #[test]
    fn a_server_that_is_not_there_costs_the_run_nothing_and_is_reported() {
        // A port nobody listens on: connections are refused at once.
        let port = std::net::TcpListener::bind("127.0.0.1:0")
            .unwrap()
            .local_addr()
            .unwrap()
            .port();
        let dir = tempfile::tempdir().unwrap();
        let target = MlflowTarget {
            tracking_uri: format!("http://127.0.0.1:{port}"),
            experiment: "aec".into(),
            run_name: "r".into(),
            tags: Vec::new(),
            params: vec![("seed".into(), "0".into())],
        };
        let tracker = MlflowTracker::start(target, dir.path(), None);
        let started = Instant::now();
        for step in [100, 200, 300] {
            tracker.row(
                step,
                &[("eval/return".to_string(), 1.0)].into_iter().collect(),
            );
        }
        tracker.flush();
        assert!(
            started.elapsed() < Duration::from_millis(100),
            "rows never wait"
        );
        let report = tracker.finish(None, Vec::new(), RunEnd::Finished);
        assert!(started.elapsed() < FINISH_WAIT + Duration::from_secs(3));
        assert_eq!((report.rows_sent, report.rows_unsent), (0, 3));
        assert_eq!(report.unsent_steps, Some((100, 300)));
        let warning = report.warning("http://x").unwrap();
        assert!(
            warning.contains("3 log row(s), steps 100 to 300"),
            "{warning}"
        );
        assert!(warning.contains("metrics.csv"), "{warning}");
    }
}
