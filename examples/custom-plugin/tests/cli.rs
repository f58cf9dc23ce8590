//! The crate's binary knows its plugins, and both YAMLs train with them on a
//! native task.

use std::path::{Path, PathBuf};
use std::process::Command;

fn my_aec() -> Command {
    Command::new(env!("CARGO_BIN_EXE_my-aec"))
}

fn config(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("configs")
        .join(name)
}

#[test]
fn plugins_lists_the_new_names_beside_the_built_in_ones() {
    let out = my_aec().args(["plugins", "--json"]).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let listed: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let has = |role: &str, name: &str| {
        listed
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p["role"] == role && p["name"] == name)
    };
    assert!(has("TargetReducer", "trimmed_mean"));
    assert!(has("MultiplierController", "augmented_lagrangian"));
    assert!(
        has("TargetReducer", "aec"),
        "the built-in plugins are linked too"
    );
}

/// Trains `name` for a short budget and returns the run's metrics.csv.
fn train_briefly(name: &str) -> String {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let out = my_aec()
        .arg("train")
        .arg(config(name))
        .args([
            "--quiet",
            "--set",
            "train.steps=1200",
            "--set",
            "train.warmup_steps=400",
            "--set",
            "train.eval_every=0",
            "--set",
            "train.eval_episodes=1",
            "--set",
            "train.log_every=400",
            "--set",
            "agent.cost_critic.jc_every=50",
            "--set",
            "agent.cost_critic.probe_every=0",
            "--out",
        ])
        .arg(&run)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{name}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read_to_string(run.join("metrics.csv")).unwrap()
}

/// The last number in `column` of a metrics.csv text.
fn last_value(metrics: &str, column: &str) -> Option<f64> {
    let mut lines = metrics.lines();
    let header: Vec<&str> = lines.next()?.split(',').collect();
    let at = header.iter().position(|h| *h == column)?;
    lines
        .rev()
        .find_map(|l| l.split(',').nth(at).and_then(|v| v.parse().ok()))
}

#[test]
fn both_configs_train_with_the_new_plugins() {
    for name in ["sac_point_run.yaml", "tqc_point_run.yaml"] {
        let metrics = train_briefly(name);
        let jc = last_value(&metrics, "constraint/jc_estimate");
        assert!(jc.is_some_and(f64::is_finite), "{name}: no Jc estimate");
        let loss = last_value(&metrics, "loss/cost_critic");
        assert!(loss.is_some_and(f64::is_finite), "{name}: no cost loss");
        assert!(last_value(&metrics, "constraint/beta").is_some(), "{name}");
    }
}

#[test]
fn a_bad_plugin_value_is_refused_naming_its_key_path() {
    let out = my_aec()
        .arg("train")
        .arg(config("sac_point_run.yaml"))
        .args([
            "--dry-run",
            "--set",
            "agent.cost_critic.multiplier.rho_growth=0.5",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("agent.cost_critic.multiplier.rho_growth"),
        "{stderr}"
    );
    assert!(!stderr.contains("panicked"), "{stderr}");
}
