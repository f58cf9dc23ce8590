//! The REST calls of MLflow's tracking API the sender makes, each with a
//! time limit, their failures told apart into refusals and retries.

use std::path::Path;
use std::time::Duration;

use serde_json::{json, Value};

use super::values::{mlflow_key, now_ms};

/// Why a request did not go through.
pub(super) enum Failure {
    /// The server refused it for good (HTTP 4xx other than 408 and 429):
    /// the item is dropped.
    Refused(String),
    /// The server is down, slow or failing: the item stays queued.
    Retry(String),
}

impl Failure {
    pub(super) fn text(&self) -> &str {
        match self {
            Failure::Refused(t) | Failure::Retry(t) => t,
        }
    }
}

/// The REST calls the tracker makes.
pub(super) struct Client {
    base: String,
    agent: ureq::Agent,
}

/// The longest any one request may take.
pub(super) const REQUEST_TIMEOUT: Duration = Duration::from_secs(5);

impl Client {
    pub(super) fn new(tracking_uri: &str) -> Self {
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

    pub(super) fn experiment_id(
        &self,
        name: &str,
        time: Duration,
    ) -> std::result::Result<String, Failure> {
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

    pub(super) fn create_run(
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

    pub(super) fn log_batch(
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

    pub(super) fn set_status(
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
    pub(super) fn upload_artifact(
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
