//! Videos from the `aec` binary: `train.video_every` writes one per
//! interval without changing what the run logs, and `aec eval --video`
//! records the evaluated episodes with the same numbers as without.

use std::path::{Path, PathBuf};

use crate::common::{aec, metrics_without_timing, text};

fn preset() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../examples/configs/point_goal/sac.yaml")
}

/// A short SAC run on 20-step point_goal episodes.
fn train(run: &Path, video_every: usize) {
    let output = aec()
        .arg("train")
        .arg(preset())
        .args(["--out"])
        .arg(run)
        .arg("--quiet")
        .args([
            "--set",
            "train.steps=400",
            "--set",
            "train.warmup_steps=200",
        ])
        .args([
            "--set",
            "train.eval_every=200",
            "--set",
            "train.eval_episodes=2",
        ])
        .args([
            "--set",
            "train.log_every=100",
            "--set",
            "env.max_episode_steps=20",
        ])
        .args(["--set", "agent.batch_size=32", "--set", "train.threads=1"])
        .args(["--set", &format!("train.video_every={video_every}")])
        .output()
        .unwrap();
    assert!(output.status.success(), "{}", text(&output));
}

/// A GIF's `(width, height, frames)`.
fn gif_frames(path: &Path) -> (u16, u16, usize) {
    let mut decoder = gif::DecodeOptions::new()
        .read_info(std::fs::File::open(path).unwrap())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let (width, height) = (decoder.width(), decoder.height());
    let mut frames = 0;
    while decoder.read_next_frame().unwrap().is_some() {
        frames += 1;
    }
    (width, height, frames)
}

#[test]
fn video_every_writes_a_video_per_interval_and_leaves_training_unchanged() {
    let dir = tempfile::tempdir().unwrap();
    let (plain, filmed) = (dir.path().join("plain"), dir.path().join("filmed"));
    train(&plain, 0);
    train(&filmed, 200);
    assert!(!plain.join("videos").exists());
    for step in [200, 400] {
        let video = filmed.join(format!("videos/step-{step}.gif"));
        assert_eq!(gif_frames(&video), (320, 320, 20), "{}", video.display());
    }
    assert_eq!(
        metrics_without_timing(&plain),
        metrics_without_timing(&filmed)
    );
}

#[test]
fn eval_video_records_the_evaluated_episodes_with_the_same_numbers() {
    let dir = tempfile::tempdir().unwrap();
    let run = dir.path().join("run");
    train(&run, 0);
    let eval = |extra: &[&str]| -> serde_json::Value {
        let output = aec()
            .arg("eval")
            .arg(&run)
            .args(["--episodes", "3"])
            .args(extra)
            .output()
            .unwrap();
        assert!(output.status.success(), "{}", text(&output));
        serde_json::from_slice(&output.stdout).unwrap()
    };
    let video = dir.path().join("clips/three.gif");
    let video_arg = video.to_str().unwrap();
    let with_video = eval(&["--video", video_arg, "--video-size", "96"]);
    let without = eval(&[]);
    assert_eq!(with_video["eval"], without["eval"]);
    assert_eq!(with_video["video"]["frames"], 60, "{with_video}");
    assert_eq!(gif_frames(&video), (96, 96, 60));

    // Bad requests name what is wrong and what would do.
    let output = aec()
        .arg("eval")
        .arg(&run)
        .args(["--video", "clip.avi"])
        .output()
        .unwrap();
    assert!(!output.status.success());
    let message = text(&output);
    assert!(
        message.contains("clip.avi") && message.contains(".gif or .mp4"),
        "{message}"
    );
    let output = aec()
        .arg("eval")
        .arg(&run)
        .args(["--video-size", "96"])
        .output()
        .unwrap();
    assert!(!output.status.success());
    assert!(text(&output).contains("--video"), "{}", text(&output));
}
