//! What the tracker sends, in MLflow's terms: the resolved config as
//! parameters, the summary as final metrics, the CSV's rows, keys MLflow
//! accepts.

use std::path::Path;
use std::time::{SystemTime, UNIX_EPOCH};

use aec_core::{Error, Result};
use serde_json::Value;

use super::{Row, PARAM_VALUE_MAX};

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

pub(super) fn now_ms() -> i64 {
    SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map_or(0, |d| d.as_millis() as i64)
}

/// The rows of `metrics.csv`, their filled cells as metrics.
pub(super) fn rows_from_csv(run_dir: &Path) -> Vec<Row> {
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

pub(super) fn cut(mut value: String) -> String {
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
