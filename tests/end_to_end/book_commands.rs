//! Every shell block of the book that runs `aec` (or `target/debug/aec`)
//! runs, as pasted, with a tiny budget.
//!
//! The blocks of a page run in order in one scratch folder, so a later
//! block sees the runs of an earlier one. The folder holds `examples` (the
//! repository's) and an `aec` on `PATH` and at `target/debug/aec` that
//! runs this build's binary with a tiny budget: `train` gets short-run
//! overrides after the block's own, `resume` has a `train.steps=…` of the
//! block replaced by one twice the tiny budget. `cargo build …` lines are
//! dropped: the binary is built. A block preceded by
//! `<!-- illustration: REASON -->` is not run, and must say why; one
//! preceded by `<!-- before: COMMAND -->` runs COMMAND first.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The tiny budget of every `aec train` in a block.
/// An on-policy preset (no warm-up) gets two rollouts of 128 steps instead.
const TINY_ON_POLICY: &str = "--set train.steps=256 --set agent.rollout_steps=128 \
    --set agent.minibatch_size=32 --set agent.epochs=1 \
    --set train.eval_every=0 --set train.eval_episodes=1 --set train.log_every=64 \
    --set train.checkpoint_every=64 --set train.checkpoint_keep=5";

const TINY_TRAIN: &str = "--set train.steps=200 --set train.warmup_steps=150 \
    --set train.eval_every=0 --set train.eval_episodes=1 --set train.log_every=50 \
    --set train.checkpoint_every=50 --set train.checkpoint_keep=5";

#[derive(Debug)]
struct Block {
    page: PathBuf,
    line: usize,
    body: String,
    illustration: Option<String>,
    before: Option<String>,
}

fn book_src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../book/src")
}

/// The shell blocks of `page` that run `aec`.
fn aec_blocks(page: &Path) -> Vec<Block> {
    let text = std::fs::read_to_string(page).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let mut found = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        let fence = lines[i].trim();
        if !["```sh", "```bash", "```console"].contains(&fence) {
            i += 1;
            continue;
        }
        let start = i;
        let mut body = Vec::new();
        i += 1;
        while i < lines.len() && lines[i].trim() != "```" {
            body.push(lines[i]);
            i += 1;
        }
        let runs_aec = body.iter().any(|l| {
            let first = l.split_whitespace().next().unwrap_or("");
            first == "aec" || first == "target/debug/aec"
        });
        if runs_aec {
            let comment = |tag: &str| {
                lines[start.saturating_sub(2)..start].iter().find_map(|l| {
                    l.trim()
                        .strip_prefix(&format!("<!-- {tag}:"))
                        .and_then(|rest| rest.strip_suffix("-->"))
                        .map(|rest| rest.trim().to_string())
                })
            };
            found.push(Block {
                page: page.to_path_buf(),
                line: start + 1,
                body: body.join("\n"),
                illustration: comment("illustration"),
                before: comment("before"),
            });
        }
        i += 1;
    }
    found
}

/// A scratch folder with the repository's examples and the tiny-budget
/// `aec`.
fn scratch() -> tempfile::TempDir {
    let dir = tempfile::tempdir().unwrap();
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    std::os::unix::fs::symlink(
        repo.join("examples").canonicalize().unwrap(),
        dir.path().join("examples"),
    )
    .unwrap();
    let wrapper = format!(
        r#"#!/usr/bin/env bash
set -euo pipefail
real="{real}"
case "${{1:-}}" in
  train)
    case " $* " in
      *ppolag.yaml*|*ppopid.yaml*|*cpo.yaml*|*focops.yaml*|*cup.yaml*|*p3o.yaml*)
        exec "$real" "$@" {TINY_ON_POLICY} ;;
      *) exec "$real" "$@" {TINY_TRAIN} ;;
    esac ;;
  grid)
    case "${{2:-}}" in
      status|exec|export) exec "$real" "$@" ;;
      *) exec "$real" "$@" {TINY_TRAIN} ;;
    esac ;;
  resume)
    args=()
    for a in "$@"; do
      case "$a" in train.steps=*) args+=("train.steps=400") ;; *) args+=("$a") ;; esac
    done
    exec "$real" "${{args[@]}}" ;;
  *) exec "$real" "$@" ;;
esac
"#,
        real = crate::common::aec_binary().display()
    );
    for at in ["bin/aec", "target/debug/aec"] {
        let path = dir.path().join(at);
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        std::fs::write(&path, &wrapper).unwrap();
        std::process::Command::new("chmod")
            .args(["+x"])
            .arg(&path)
            .status()
            .unwrap();
    }
    dir
}

fn run_in(dir: &Path, script: &str) -> std::process::Output {
    let path = format!(
        "{}:{}",
        dir.join("bin").display(),
        std::env::var("PATH").unwrap_or_default()
    );
    Command::new("bash")
        .args(["-euo", "pipefail", "-c", script])
        .current_dir(dir)
        .env("PATH", path)
        .output()
        .unwrap()
}

/// Runs the `aec` blocks of `page` in order in one scratch folder; returns
/// how many ran.
fn run_page(page: &Path) -> usize {
    let blocks = aec_blocks(page);
    if blocks.is_empty() {
        return 0;
    }
    let dir = scratch();
    let mut ran = 0;
    for block in blocks {
        let at = format!("{}:{}", block.page.display(), block.line);
        if let Some(reason) = &block.illustration {
            assert!(
                !reason.is_empty(),
                "{at}: an illustration must say why it is not run"
            );
            continue;
        }
        let script: Vec<&str> = block
            .body
            .lines()
            .filter(|l| !l.trim_start().starts_with("cargo build"))
            .collect();
        let script = match &block.before {
            Some(before) => format!("{before}\n{}", script.join("\n")),
            None => script.join("\n"),
        };
        let out = run_in(dir.path(), &script);
        assert!(
            out.status.success(),
            "{at}: the block failed\n{script}\n--- stderr\n{}",
            String::from_utf8_lossy(&out.stderr)
        );
        ran += 1;
    }
    ran
}

#[test]
fn every_aec_shell_block_of_the_book_runs_or_says_why_not() {
    let mut pages: Vec<PathBuf> = std::fs::read_dir(book_src())
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    pages.sort();
    // Pages are independent (each has its own scratch folder) and their
    // blocks run one-thread `aec` processes, so one worker per core takes
    // pages off a shared queue.
    let queue = std::sync::Mutex::new(pages);
    let workers = std::thread::available_parallelism().map_or(1, usize::from);
    let ran: usize = std::thread::scope(|scope| {
        let handles: Vec<_> = (0..workers)
            .map(|_| {
                scope.spawn(|| {
                    let mut ran = 0;
                    loop {
                        // Popped in a statement of its own, so that the
                        // lock is released before the page runs.
                        let next = queue.lock().unwrap().pop();
                        let Some(page) = next else { return ran };
                        ran += run_page(&page);
                    }
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
            .sum()
    });
    assert!(ran >= 6, "only {ran} blocks ran");
}
