//! The crate's binary knows its environment, and an agent trains on it.

use std::path::Path;
use std::process::Command;

fn my_aec_env() -> Command {
    Command::new(env!("CARGO_BIN_EXE_my-aec-env"))
}

#[test]
fn plugins_lists_cart_wall_beside_the_built_in_envs() {
    let out = my_aec_env().args(["plugins", "--json"]).output().unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let listed: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let has = |name: &str| {
        listed
            .as_array()
            .unwrap()
            .iter()
            .any(|p| p["role"] == "Env" && p["name"] == name)
    };
    assert!(has("cart_wall"));
    assert!(has("point_run"), "the built-in envs are linked too");
}

#[test]
fn sac_with_a_constraint_head_trains_on_cart_wall_and_resumes() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    let config = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs/sac_cart_wall.yaml");
    let out = my_aec_env()
        .arg("train")
        .arg(&config)
        .args([
            "--quiet",
            "--set",
            "train.steps=900",
            "--set",
            "train.warmup_steps=300",
            "--set",
            "train.eval_every=0",
            "--set",
            "train.eval_episodes=1",
            "--set",
            "agent.batch_size=32",
            "--set",
            "agent.cost_critic.probe_every=300",
            "--pause-at",
            "500",
            "--out",
        ])
        .arg(&run)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = my_aec_env()
        .arg("resume")
        .arg(&run)
        .arg("--quiet")
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value =
        serde_json::from_slice(&std::fs::read(run.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["steps"], 900);
    assert!(summary["eval"]["return_mean"].as_f64().unwrap().is_finite());
    let metrics = std::fs::read_to_string(run.join("metrics.csv")).unwrap();
    let header: Vec<&str> = metrics.lines().next().unwrap().split(',').collect();
    assert!(header.contains(&"cost_critic/aec/k"), "{header:?}");
}
