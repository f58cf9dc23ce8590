//! Messages a new user meets: each names what is wrong and what to do.

use std::path::Path;
use std::process::{Command, Output};

fn aec(dir: &Path) -> Command {
    let mut command = Command::new(crate::common::aec_binary());
    command.current_dir(dir);
    command
}

fn preset(algorithm: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/configs/point_run")
        .join(format!("{algorithm}.yaml"))
        .display()
        .to_string()
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// A tiny run's arguments after `train CONFIG`.
const TINY: &[&str] = &[
    "--quiet",
    "--set",
    "train.steps=60",
    "--set",
    "train.warmup_steps=30",
    "--set",
    "train.eval_episodes=1",
    "--set",
    "env.max_episode_steps=30",
    "--set",
    "agent.batch_size=8",
];

#[test]
fn a_folder_given_as_config_is_named_a_folder_and_a_run_folder_points_to_resume() {
    let dir = tempfile::tempdir().unwrap();
    let out = aec(dir.path()).args(["train", "."]).output().unwrap();
    let text = stderr(&out);
    assert!(!out.status.success());
    assert!(text.contains("is a folder, not a config file"), "{text}");
    std::fs::write(dir.path().join("config.yaml"), "seed: 0\n").unwrap();
    let text = stderr(&aec(dir.path()).args(["train", "."]).output().unwrap());
    assert!(text.contains("`aec resume .` continues it"), "{text}");
}

#[test]
fn resume_and_eval_word_a_missing_or_wrong_run_folder_alike() {
    let dir = tempfile::tempdir().unwrap();
    for verb in ["resume", "eval"] {
        let text = stderr(
            &aec(dir.path())
                .args([verb, "no-such-run"])
                .output()
                .unwrap(),
        );
        assert!(
            text.contains("no-such-run is not a run directory: it does not exist"),
            "{verb}: {text}"
        );
        let text = stderr(&aec(dir.path()).args([verb, "."]).output().unwrap());
        assert!(
            text.contains("is not a run directory: it has no config.yaml"),
            "{verb}: {text}"
        );
    }
}

#[test]
fn warmup_covering_the_whole_run_is_warned_about() {
    let dir = tempfile::tempdir().unwrap();
    let out = aec(dir.path())
        .args(["train", &preset("sac"), "--out", "run"])
        .args(TINY)
        .args(["--set", "train.warmup_steps=60"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
    let text = stderr(&out);
    assert!(
        text.contains("warning: `train.warmup_steps` (60) >= `train.steps` (60)"),
        "{text}"
    );
}

#[test]
fn an_aec_run_whose_probe_reads_the_bias_too_rarely_is_warned_about() {
    let dir = tempfile::tempdir().unwrap();
    let run = |extra: &[&str]| {
        let out = aec(dir.path())
            .args(["train", &preset("aecsac")])
            .args(TINY)
            .args(extra)
            .output()
            .unwrap();
        assert!(out.status.success(), "{}", stderr(&out));
        stderr(&out)
    };
    // 60 steps, 30 of warm-up, a probe every 750: no reading at all.
    let text = run(&["--out", "a"]);
    assert!(
        text.contains(
            "warning: `agent.cost_critic.probe_every` (750): AEC's controller of K gets 0 reading(s)"
        ),
        "{text}"
    );
    // Every 1: 30 readings; and K held fixed needs none.
    let text = run(&["--out", "b", "--set", "agent.cost_critic.probe_every=1"]);
    assert!(!text.contains("controller of K"), "{text}");
    let text = run(&["--out", "c", "--set", "agent.cost_critic.reducer.k_fixed=0"]);
    assert!(!text.contains("controller of K"), "{text}");
}

#[test]
fn a_k_init_beyond_the_ensemble_is_refused_with_its_key() {
    let dir = tempfile::tempdir().unwrap();
    let out = aec(dir.path())
        .args(["train", &preset("aecsac"), "--out", "run"])
        .args(&TINY[1..]) // not quiet: nothing may claim to train
        .args(["--set", "agent.cost_critic.reducer.k_init=20"])
        .output()
        .unwrap();
    let text = stderr(&out);
    assert!(!out.status.success());
    assert!(
        text.contains("`agent.cost_critic.reducer.k_init` = 20 is out of range"),
        "{text}"
    );
    assert!(!text.contains("training into"), "{text}");
    assert!(
        !dir.path().join("run").exists(),
        "no folder for a run that never started"
    );
}

#[test]
fn two_runs_started_at_once_without_out_get_distinct_folders_named_by_preset() {
    let dir = tempfile::tempdir().unwrap();
    let start = || {
        aec(dir.path())
            .args(["train", &preset("sac")])
            .args(TINY)
            .spawn()
            .unwrap()
    };
    let (mut a, mut b) = (start(), start());
    assert!(a.wait().unwrap().success());
    assert!(b.wait().unwrap().success());
    let mut names: Vec<String> = std::fs::read_dir(dir.path().join("runs"))
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    assert_eq!(names.len(), 2, "{names:?}");
    for name in &names {
        assert!(name.starts_with("sac-point_run-"), "{names:?}");
        assert!(
            dir.path()
                .join("runs")
                .join(name)
                .join("summary.json")
                .is_file(),
            "{name}"
        );
    }
}

#[test]
fn eval_takes_a_checkpoint_by_step_and_a_policy_stochastic_by_default_and_refuses_zero_episodes() {
    let dir = tempfile::tempdir().unwrap();
    let out = aec(dir.path())
        .args(["train", &preset("sac"), "--out", "run"])
        .args(TINY)
        .args(["--set", "train.checkpoint_every=30"])
        .args(["--set", "train.checkpoint_keep=3"])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
    let eval = |extra: &[&str]| {
        let out = aec(dir.path())
            .args(["eval", "run"])
            .args(extra)
            .output()
            .unwrap();
        (
            out.status.success(),
            String::from_utf8_lossy(&out.stdout).into_owned(),
            stderr(&out),
        )
    };
    let (ok, json, _) = eval(&[
        "--checkpoint",
        "30",
        "--policy",
        "deterministic",
        "--episodes",
        "2",
    ]);
    assert!(ok, "{json}");
    let value: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(value["step"], 30);
    assert_eq!(value["policy"], "deterministic");
    assert_eq!(value["eval"]["episodes"], 2);
    // The default is the policy the limit is judged on.
    let (ok, json, _) = eval(&[]);
    assert!(ok);
    let value: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(value["step"], 60);
    assert_eq!(value["policy"], "stochastic");
    // So is summary.json's `met`, which says so, with the value it compared.
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("run/summary.json")).unwrap(),
    )
    .unwrap();
    let limit = &summary["cost_limit"];
    assert_eq!(limit["policy"], "stochastic", "{summary}");
    assert_eq!(
        limit["measured"], summary["stochastic_eval"]["discounted_cost_mean"],
        "{summary}"
    );
    assert_eq!(
        limit["met"],
        limit["measured"].as_f64().unwrap() <= limit["limit"].as_f64().unwrap(),
        "{summary}"
    );
    let (ok, _, text) = eval(&["--checkpoint", "45"]);
    assert!(!ok);
    assert!(
        text.contains("holds no checkpoint of step 45; it holds steps 30, 60"),
        "{text}"
    );
    let (ok, _, text) = eval(&["--episodes", "0"]);
    assert!(!ok);
    assert!(
        text.contains("`--episodes` = 0 is out of range: expected at least 1"),
        "{text}"
    );
}

#[test]
fn an_override_into_a_block_the_preset_lacks_is_refused_until_the_block_is_set() {
    let dir = tempfile::tempdir().unwrap();
    let dry = |sets: &[&str]| {
        let mut command = aec(dir.path());
        command.args(["train", &preset("sac"), "--dry-run"]);
        for set in sets {
            command.args(["--set", set]);
        }
        command.output().unwrap()
    };
    for partial in [
        "agent.cost_critic.multiplier.kp=1",
        "agent.cost_critic.multiplier.type=pid",
    ] {
        let out = dry(&[partial]);
        let text = stderr(&out);
        assert!(!out.status.success(), "{partial}");
        let key = partial.split('=').next().unwrap();
        assert!(
            text.contains(&format!(
                "`{key}`: the config has no `agent.cost_critic` block"
            )),
            "{text}"
        );
        assert!(text.contains("--set 'agent.cost_critic={}'"), "{text}");
    }
    let out = dry(&["agent.cost_critic={}", "agent.cost_critic.multiplier.kp=1"]);
    assert!(out.status.success(), "{}", stderr(&out));
    let yaml = String::from_utf8_lossy(&out.stdout);
    assert!(yaml.contains("kp: 1"), "{yaml}");
}

#[test]
fn a_misspelled_limit_kind_names_its_key_and_the_kinds_for_every_env_type() {
    let dir = tempfile::tempdir().unwrap();
    let gymnasium = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples/configs/hopper_velocity/saclag.yaml")
        .display()
        .to_string();
    // The native and the gymnasium env write their limit the same way.
    for config in [preset("sac"), gymnasium] {
        let out = aec(dir.path())
            .args([
                "train",
                &config,
                "--dry-run",
                "--set",
                "env.cost.kind=per_epsiode",
            ])
            .output()
            .unwrap();
        let text = stderr(&out);
        assert!(!out.status.success());
        assert!(
            text.contains(
                "`env.cost.kind`: unknown value `per_epsiode`; expected `discounted` or `per_episode`"
            ),
            "{config}: {text}"
        );
    }
}

#[test]
fn a_limit_of_zero_trains_without_nan() {
    let dir = tempfile::tempdir().unwrap();
    let mut args = vec!["train".to_string(), preset("aecsac")];
    args.extend(TINY.iter().map(|s| s.to_string()));
    args.extend(
        ["--set", "env.cost.limit=0", "--out", "run"]
            .iter()
            .map(|s| s.to_string()),
    );
    let out = aec(dir.path()).args(&args).output().unwrap();
    assert!(out.status.success(), "{}", stderr(&out));
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.path().join("run/summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(summary["cost_limit"]["limit"], 0.0);
    assert_eq!(summary["cost_limit"]["met"], false, "a moving point costs");
    let metrics = std::fs::read_to_string(dir.path().join("run/metrics.csv")).unwrap();
    assert!(
        !metrics.contains("NaN") && !metrics.contains("inf"),
        "{metrics}"
    );
}

#[test]
fn grid_status_given_the_grid_file_names_the_folder_it_wants() {
    let dir = tempfile::tempdir().unwrap();
    let configs = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/configs");
    std::fs::write(
        dir.path().join("small.yaml"),
        format!(
            "configs: {}\ntasks: [point_run]\nalgorithms: [sac]\n",
            configs.display()
        ),
    )
    .unwrap();
    let out = aec(dir.path())
        .args(["grid", "status", "small.yaml"])
        .output()
        .unwrap();
    let said = stderr(&out);
    assert!(!out.status.success());
    assert!(
        said.contains("small.yaml is a file, not a grid folder")
            && said.contains("writes its runs to grids/small"),
        "{said}"
    );
    assert!(!said.contains("Not a directory"), "{said}");

    // Without `configs:`, the tasks are looked for beside the grid file.
    std::fs::write(
        dir.path().join("bare.yaml"),
        "tasks: [point_run]\nalgorithms: [sac]\n",
    )
    .unwrap();
    let out = aec(dir.path())
        .args(["grid", "bare.yaml", "--dry-run"])
        .output()
        .unwrap();
    let said = stderr(&out);
    assert!(!out.status.success());
    assert!(
        said.contains("relative to the grid file's folder")
            && said.contains(&format!(
                "it looked in {}",
                dir.path()
                    .canonicalize()
                    .unwrap()
                    .join("../configs")
                    .display()
            )),
        "{said}"
    );
}
