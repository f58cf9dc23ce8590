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
//! `mlflow.json` in the run directory holds the run's id and how many log
//! rows the server has, so that a resumed run continues the same MLflow
//! run: rows the server missed are sent from `metrics.csv`, and rows it got
//! after the checkpoint are not sent again.
//!
//! - this file: the training thread's side ([`MlflowTracker`]), the state
//!   file and the report;
//! - `worker.rs`: the sender thread, its queue, retries and deadline;
//! - `client.rs`: the REST calls;
//! - `values.rs`: the config as parameters, the summary as metrics, keys.

mod client;
mod values;
mod worker;

use std::collections::VecDeque;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{channel, Receiver, Sender};
use std::time::Duration;

use aec_core::Result;
use serde::{Deserialize, Serialize};

use client::Client;
pub use values::{config_params, mlflow_key, summary_metrics};
use values::{now_ms, rows_from_csv};
use worker::{Pending, Worker};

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

#[cfg(test)]
mod tests {
    use std::time::Instant;

    use serde_json::json;

    use super::values::cut;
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
