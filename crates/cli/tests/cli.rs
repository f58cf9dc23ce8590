//! The `aec` binary end to end: plugin listing, config errors, a short run.

use std::path::Path;
use std::process::Command;

fn aec() -> Command {
    Command::new(env!("CARGO_BIN_EXE_aec"))
}

fn run_ok(cmd: &mut Command) -> String {
    let out = cmd.output().expect("aec runs");
    assert!(
        out.status.success(),
        "aec failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

/// Runs `aec train --dry-run` with `extra` arguments and returns its error.
fn train_error(extra: &[&str]) -> String {
    let out = aec()
        .args(["train", "--dry-run"])
        .args(extra)
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(1),
        "expected a clean error exit, not a panic or success"
    );
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(!stderr.contains("panicked"), "{stderr}");
    stderr
}

#[test]
fn plugins_json_lists_every_role_and_builtin_plugin() {
    let out = run_ok(aec().args(["plugins", "--json"]));
    let listed: serde_json::Value = serde_json::from_str(&out).unwrap();
    let has = |role: &str, name: &str| {
        listed.as_array().unwrap().iter().any(|p| {
            p["role"] == role
                && p["name"] == name
                && p["summary"].as_str().is_some_and(|s| !s.is_empty())
        })
    };
    for (role, name) in [
        ("CriticEnsemble", "mlp"),
        ("CriticEnsemble", "quantile"),
        ("TargetReducer", "tqc_truncation"),
        ("TargetReducer", "min"),
        ("TargetReducer", "max"),
        ("TargetReducer", "mean"),
        ("TargetReducer", "aec"),
        ("MultiplierController", "pid"),
        ("MultiplierController", "lagrangian"),
        ("MultiplierController", "fixed"),
        ("StartStateBuffer", "first_c_buffer"),
        ("StartStateBuffer", "replay"),
        ("Env", "point_run"),
        ("Env", "point_circle"),
        ("Env", "point_goal"),
        ("Agent", "sac"),
        ("Agent", "tqc"),
        ("Agent", "td3"),
        ("Agent", "cvpo"),
    ] {
        assert!(
            has(role, name),
            "{role} `{name}` missing from `aec plugins --json`"
        );
    }
    for p in listed.as_array().unwrap() {
        let default: serde_yaml_ng::Value =
            serde_yaml_ng::from_str(p["default_yaml"].as_str().unwrap()).unwrap();
        assert_eq!(
            default["type"],
            p["name"].as_str().unwrap(),
            "default YAML of {p}"
        );
    }
}

#[test]
fn every_registered_default_config_round_trips_and_names_are_unique() {
    aec_cli::link_builtin_plugins();
    aec_core::registry::check_unique().unwrap();
    let entries = aec_core::registry::entries();
    assert!(entries.len() >= 14);
    for entry in entries {
        let original = (entry.default_config)();
        let again = aec_core::registry::round_trip_default(entry).unwrap();
        assert_eq!(original, again, "{} `{}`", entry.role, entry.name);
    }
}

#[test]
fn the_embedded_default_config_is_its_own_resolved_form() {
    // Loading the default and writing it back changes nothing: it already
    // spells out every key.
    aec_cli::link_builtin_plugins();
    let source = aec_core::config::Source::Text {
        name: "default",
        text: aec_cli::DEFAULT_CONFIG,
    };
    let resolved = aec_core::config::load(source, &[]).unwrap().to_yaml();
    let reparsed: serde_yaml_ng::Value = serde_yaml_ng::from_str(&resolved).unwrap();
    let original: serde_yaml_ng::Value = serde_yaml_ng::from_str(aec_cli::DEFAULT_CONFIG).unwrap();
    assert_eq!(reparsed, original);
}

#[test]
fn an_unknown_key_inside_a_plugin_is_named_with_its_full_path() {
    let err = train_error(&["--set", "agent.reward_critic.ensemble.hiden=[8]"]);
    assert!(
        err.contains("`agent.reward_critic.ensemble.hiden`"),
        "{err}"
    );
    assert!(err.contains("`hidden`"), "{err}");
}

#[test]
fn an_unknown_type_lists_the_registered_names_for_its_role() {
    let err = train_error(&["--set", "agent.reward_critic.reducer.type=median"]);
    assert!(err.contains("`agent.reward_critic.reducer.type`"), "{err}");
    assert!(err.contains("median"), "{err}");
    assert!(err.contains("`aec`, `max`, `mean`, `min`"), "{err}");
    let err = train_error(&["--set", "env.type=hopper"]);
    assert!(
        err.contains("`point_circle`, `point_goal`, `point_run`"),
        "{err}"
    );
}

#[test]
fn out_of_range_and_wrongly_typed_values_are_named() {
    let err = train_error(&["--set", "agent.gamma=1.5"]);
    assert!(err.contains("`agent.gamma` = 1.5"), "{err}");
    let err = train_error(&["--set", "agent.reward_critic.ensemble.members=0"]);
    assert!(
        err.contains("`agent.reward_critic.ensemble.members` = 0"),
        "{err}"
    );
    let err = train_error(&["--set", "agent.batch_size=lots"]);
    assert!(
        err.contains("`agent.batch_size`") && err.contains("lots"),
        "{err}"
    );
    let err = train_error(&["--set", "train.steps=-5"]);
    assert!(err.contains("`train.steps`"), "{err}");
}

#[test]
fn a_missing_file_and_malformed_yaml_are_reported() {
    let err = train_error(&["/definitely/not/here.yaml"]);
    assert!(
        err.contains("/definitely/not/here.yaml") && err.contains("not found"),
        "{err}"
    );

    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.yaml");
    std::fs::write(&bad, "seed: 1\nagent:\n  type: sac\n   gamma: 3\n").unwrap();
    let err = train_error(&[bad.to_str().unwrap()]);
    assert!(
        err.contains("malformed YAML") && err.contains("line 4"),
        "{err}"
    );

    let err = train_error(&["--set", "agent.gamma"]);
    assert!(
        err.contains("agent.gamma") && err.contains("key.path=value"),
        "{err}"
    );
}

fn short_run(dir: &Path) -> String {
    run_ok(aec().args([
        "train",
        "--quiet",
        "--out",
        dir.to_str().unwrap(),
        "--set",
        "train.steps=400",
        "--set",
        "train.warmup_steps=200",
        "--set",
        "train.log_every=100",
        "--set",
        "train.eval_every=200",
        "--set",
        "train.eval_episodes=2",
        "--set",
        "agent.batch_size=32",
        "--set",
        "agent.actor.hidden=[16]",
        "--set",
        "agent.reward_critic.ensemble.hidden=[16]",
    ]))
}

#[test]
fn train_writes_a_complete_run_directory() {
    let root = tempfile::tempdir().unwrap();
    let dir = root.path().join("run");
    let printed = short_run(&dir);

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["steps"], 400);
    assert!(summary["wall_s"].as_f64().unwrap() > 0.0);
    assert!(summary["steps_per_s"].as_f64().unwrap() > 0.0);
    for key in [
        "return_mean",
        "return_std",
        "cost_mean",
        "cost_std",
        "discounted_cost_mean",
    ] {
        assert!(
            summary["eval"][key].as_f64().unwrap().is_finite(),
            "eval.{key}"
        );
    }
    assert_eq!(summary["eval"]["episodes"], 2);
    let printed: serde_json::Value = serde_json::from_str(&printed).unwrap();
    assert_eq!(printed["steps"], 400);

    // The resolved config reproduces the run's settings, defaults filled in.
    let resolved: serde_yaml_ng::Value =
        serde_yaml_ng::from_str(&std::fs::read_to_string(dir.join("config.yaml")).unwrap())
            .unwrap();
    assert_eq!(resolved["train"]["steps"], 400);
    assert_eq!(resolved["agent"]["tau"].as_f64(), Some(0.005));
    assert_eq!(resolved["agent"]["reward_critic"]["reducer"]["type"], "min");

    let csv = std::fs::read_to_string(dir.join("metrics.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    assert_eq!(header[0], "step");
    for name in aec_core::metrics::names::ALL {
        assert!(header.contains(name), "metrics.csv lacks column {name}");
    }
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    let steps: Vec<&str> = rows.iter().map(|r| r[0]).collect();
    assert_eq!(steps, vec!["100", "200", "300", "400", "400"]);
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    assert!(!rows[3][col("loss/reward_critic")].is_empty());
    assert!(!rows[4][col("eval/return")].is_empty());

    let events: Vec<_> = std::fs::read_dir(dir.join("tb")).unwrap().collect();
    assert_eq!(events.len(), 1);

    // A second run into the same directory is refused, keeping the first.
    let out = aec()
        .args([
            "train",
            "--quiet",
            "--out",
            dir.to_str().unwrap(),
            "--set",
            "train.steps=10",
        ])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("already holds files"));
    assert!(dir.join("summary.json").exists());
}

#[test]
fn theory_prints_the_table_for_min_cost() {
    let out = run_ok(aec().args([
        "theory",
        "--n",
        "10",
        "--m",
        "10",
        "--mode",
        "min_cost",
        "--samples",
        "2000",
    ]));
    let report: serde_json::Value = serde_json::from_str(&out).unwrap();
    let rows = report["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 19);
    assert_eq!(rows[0]["k"], -9);
    assert_eq!(rows[18]["k"], 9);
    assert!(report["bounds"]["lower_bound_at_k_max"].as_f64().unwrap() > 0.0);
    let out = aec().args(["theory", "--n", "0"]).output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--n"));
}

#[test]
fn summarize_reports_each_run_and_the_mean_and_std_across_runs() {
    let dir = tempfile::tempdir().unwrap();
    let write = |name: &str, ret: f64, cost: f64| {
        let run = dir.path().join(name);
        std::fs::create_dir(&run).unwrap();
        let summary = serde_json::json!({
            "steps": 100, "wall_s": 1.0, "steps_per_s": 100.0,
            "eval": { "return_mean": ret, "return_std": 0.0, "cost_mean": cost,
                      "cost_std": 0.0, "discounted_cost_mean": cost / 10.0, "episodes": 5 },
            "stochastic_eval": { "return_mean": ret - 1.0, "return_std": 0.0, "cost_mean": cost + 2.0,
                      "cost_std": 0.0, "discounted_cost_mean": cost / 9.0, "episodes": 5 },
            "cost_limit": { "limit": 25.0, "kind": "per_episode", "measure": "cost per episode",
                            "bound": 25.0, "met": false }
        });
        std::fs::write(run.join("summary.json"), summary.to_string()).unwrap();
        run
    };
    let (a, b) = (write("seed0", 10.0, 20.0), write("seed1", 14.0, 30.0));
    let out = run_ok(aec().arg("summarize").arg(&a).arg(&b).arg("--json"));
    let report: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(report["runs"].as_array().unwrap().len(), 2);
    assert_eq!(report["eval_return"]["mean"], 12.0);
    // Sample std of {10, 14}: sqrt(((−2)² + 2²) / 1).
    assert!((report["eval_return"]["std"].as_f64().unwrap() - 8f64.sqrt()).abs() < 1e-12);
    assert_eq!(report["eval_cost"]["mean"], 25.0);
    assert_eq!(report["stochastic_cost"]["mean"], 27.0);
    assert_eq!(report["runs"][0]["limit"], "25 per episode");

    let empty = dir.path().join("not_a_run");
    std::fs::create_dir(&empty).unwrap();
    let out = aec().arg("summarize").arg(&a).arg(&empty).output().unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("not_a_run") && stderr.contains("summary.json"),
        "{stderr}"
    );
}
