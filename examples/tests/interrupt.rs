//! Ctrl-C on a program that trains through the library, as the examples do
//! (`stop: Some(aec_train::stop_on_signals())`): a real SIGINT to this
//! process writes a checkpoint, the run returns `Stopped`, and it resumes.

use std::process::Command;
use std::time::{Duration, Instant};

use aec_core::config::{load, Source};
use aec_train::{resume, stop_on_signals, train, Outcome, TrainOptions};

#[test]
fn sigint_leaves_a_checkpoint_that_resumes() {
    aec_plugins::link_all();
    tch::set_num_threads(1);
    let preset = aec_examples::preset("point_run", "aecsac");
    let overrides: Vec<String> = [
        "train.steps=1000000",
        "train.warmup_steps=1000000",
        "train.log_every=200",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    let config = load(Source::File(&preset), &overrides).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let run_dir = dir.path().join("run");
    let options = TrainOptions {
        progress: false,
        stop: Some(stop_on_signals()),
        ..TrainOptions::new(&run_dir)
    };
    let training = std::thread::spawn(move || train(&config, &options));

    let csv = run_dir.join("metrics.csv");
    let started = Instant::now();
    while !std::fs::read_to_string(&csv).is_ok_and(|t| t.lines().count() > 3) {
        assert!(started.elapsed() < Duration::from_secs(120), "no log rows");
        std::thread::sleep(Duration::from_millis(20));
    }
    let sent = Command::new("kill")
        .args(["-INT", &std::process::id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());

    let Outcome::Stopped { step, checkpoint } = training.join().unwrap().unwrap() else {
        panic!("the run finished a million steps instead of stopping");
    };
    assert!(checkpoint.is_dir(), "{}", checkpoint.display());
    let resumed = resume(
        &TrainOptions {
            progress: false,
            pause_at: Some(step + 10),
            observer: None,
            ..TrainOptions::new(&run_dir)
        },
        &[],
    )
    .unwrap();
    assert!(
        matches!(resumed, Outcome::Stopped { step: s, .. } if s == step + 10),
        "{resumed:?}"
    );
}
