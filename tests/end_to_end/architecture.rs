//! The crate graph as the book's architecture chapter draws it, read from
//! every workspace member's `Cargo.toml`: no circle, no library crate under
//! `crates/` that depends on a plugin crate or a front-end, `aec-lab`
//! without a command-line parser or terminal display, and Python on
//! `aec-lab` rather than on the CLI.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The quoted members of the workspace's `members = [...]`.
fn members() -> Vec<String> {
    let text = std::fs::read_to_string(root().join("Cargo.toml")).unwrap();
    let start = text.find("members = [").expect("a members list");
    let end = start + text[start..].find(']').unwrap();
    text[start..end]
        .split('"')
        .skip(1)
        .step_by(2)
        .map(str::to_string)
        .collect()
}

/// A member's package name and the names in its `[dependencies]` (not its
/// dev- or build-dependencies).
fn manifest(member: &str) -> (String, Vec<String>) {
    let text = std::fs::read_to_string(root().join(member).join("Cargo.toml")).unwrap();
    let mut name = None;
    let mut section = String::new();
    let mut dependencies = Vec::new();
    for line in text.lines().map(str::trim) {
        if line.starts_with('[') {
            section = line.to_string();
            continue;
        }
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if section == "[package]" && line.starts_with("name") {
            name = line.split('"').nth(1).map(str::to_string);
        }
        if section == "[dependencies]" {
            let key = line.split(['=', '.']).next().unwrap().trim();
            dependencies.push(key.to_string());
        }
    }
    (name.expect("a package name"), dependencies)
}

/// Every member's workspace dependencies, by package name, and its folder.
fn graph() -> (BTreeMap<String, BTreeSet<String>>, BTreeMap<String, String>) {
    let manifests: Vec<(String, String, Vec<String>)> = members()
        .into_iter()
        .map(|m| {
            let (name, deps) = manifest(&m);
            (m, name, deps)
        })
        .collect();
    let names: BTreeSet<String> = manifests.iter().map(|(_, n, _)| n.clone()).collect();
    let mut graph = BTreeMap::new();
    let mut folders = BTreeMap::new();
    for (folder, name, deps) in manifests {
        let inside: BTreeSet<String> = deps.into_iter().filter(|d| names.contains(d)).collect();
        graph.insert(name.clone(), inside);
        folders.insert(name, folder);
    }
    (graph, folders)
}

fn reachable(graph: &BTreeMap<String, BTreeSet<String>>, from: &str) -> BTreeSet<String> {
    let mut seen = BTreeSet::new();
    let mut stack = vec![from.to_string()];
    while let Some(next) = stack.pop() {
        for dep in &graph[&next] {
            if seen.insert(dep.clone()) {
                stack.push(dep.clone());
            }
        }
    }
    seen
}

#[test]
fn the_crate_graph_has_no_circle_and_no_arrow_back_up() {
    let (graph, folders) = graph();
    assert!(graph.len() >= 15, "read {} members", graph.len());
    for name in graph.keys() {
        assert!(
            !reachable(&graph, name).contains(name),
            "{name} depends on itself through {:?}",
            graph[name]
        );
    }
    // The libraries under crates/ below the front-ends depend on no plugin
    // crate and no front-end.
    let front_ends = [
        "aec-lab",
        "aec-perf",
        "aec-cli",
        "aec-py",
        "aec-tests",
        "aec-testing",
    ];
    for (name, folder) in &folders {
        if !folder.starts_with("crates/") || front_ends.contains(&name.as_str()) {
            continue;
        }
        for dep in &graph[name] {
            assert!(
                !folders[dep].starts_with("plugins/") && !front_ends.contains(&dep.as_str()),
                "{name} ({folder}) depends on {dep} ({}), an arrow back up",
                folders[dep]
            );
        }
    }
}

#[test]
fn python_and_the_cli_sit_on_aec_lab_which_has_no_terminal_front_end() {
    let (graph, _) = graph();
    let python = reachable(&graph, "aec-py");
    assert!(
        python.contains("aec-lab") && !python.contains("aec-cli"),
        "{python:?}"
    );
    assert!(reachable(&graph, "aec-cli").contains("aec-lab"));
    let (_, lab) = manifest("crates/lab");
    for front_end in ["clap", "indicatif"] {
        assert!(
            !lab.contains(&front_end.to_string()),
            "aec-lab depends on {front_end}"
        );
    }
}
