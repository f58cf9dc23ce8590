//! Every preset under `examples/configs/` loads, validates, and spells out
//! every key (its resolved form equals the file).

use std::path::{Path, PathBuf};

use aec_core::config::{load, Source};

/// Every `examples/configs/<task>/<preset>.yaml`.
fn presets() -> Vec<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs");
    let mut found = Vec::new();
    for task in std::fs::read_dir(&root).unwrap() {
        for file in std::fs::read_dir(task.unwrap().path()).unwrap() {
            let path = file.unwrap().path();
            if path.extension().is_some_and(|e| e == "yaml") {
                found.push(path);
            }
        }
    }
    found
}

#[test]
fn every_preset_loads_and_is_fully_spelled_out() {
    aec_cli::link_builtin_plugins();
    let mut checked = 0;
    for path in presets() {
        let config =
            load(Source::File(&path), &[]).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let resolved: serde_yaml_ng::Value = serde_yaml_ng::from_str(&config.to_yaml()).unwrap();
        let written: serde_yaml_ng::Value =
            serde_yaml_ng::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        assert_eq!(
            resolved,
            written,
            "{} leaves keys to defaults",
            path.display()
        );
        checked += 1;
    }
    assert!(checked >= 65, "only {checked} presets found");
}

/// AEC's K needs readings to act on: every preset with an `aec` reducer
/// probes at least 20 times after its warm-up within its own budget.
#[test]
fn every_aec_preset_gives_k_twenty_readings_after_warm_up() {
    let mut checked = 0;
    for path in presets() {
        let preset: serde_yaml_ng::Value =
            serde_yaml_ng::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
        let cost = &preset["agent"]["cost_critic"];
        if cost["reducer"]["type"].as_str() != Some("aec") {
            continue;
        }
        let number = |v: &serde_yaml_ng::Value| v.as_u64().unwrap();
        let after_warm_up =
            number(&preset["train"]["steps"]) - number(&preset["train"]["warmup_steps"]);
        let readings = after_warm_up / number(&cost["probe_every"]);
        assert!(
            readings >= 20,
            "{}: {readings} probes after warm-up",
            path.display()
        );
        assert!(number(&cost["probe_episodes"]) >= 2, "{}", path.display());
        checked += 1;
    }
    assert!(checked >= 20, "only {checked} AEC presets found");
}
