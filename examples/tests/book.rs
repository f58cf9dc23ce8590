//! The book's includes resolve: every `{{#include path:anchor}}` names a file
//! that exists and an anchor that it defines, and no code block is `ignore`d.

use std::path::{Path, PathBuf};

fn book_pages() -> Vec<PathBuf> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("../book/src");
    let mut pages: Vec<PathBuf> = std::fs::read_dir(&src)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "md"))
        .collect();
    pages.sort();
    assert!(!pages.is_empty(), "no pages under {}", src.display());
    pages
}

/// `(path, anchor)` of every include directive in `text`.
fn includes(text: &str) -> Vec<(String, Option<String>)> {
    let mut found = Vec::new();
    for directive in ["{{#include ", "{{#rustdoc_include "] {
        for (at, _) in text.match_indices(directive) {
            let rest = &text[at + directive.len()..];
            let target = rest.split("}}").next().unwrap().trim();
            let mut parts = target.splitn(2, ':');
            let path = parts.next().unwrap().to_string();
            let anchor = parts.next().map(str::to_string);
            found.push((path, anchor));
        }
    }
    found
}

#[test]
fn every_include_names_an_existing_file_and_anchor() {
    let mut checked = 0;
    for page in book_pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        for (path, anchor) in includes(&text) {
            let file = page.parent().unwrap().join(&path);
            let body = std::fs::read_to_string(&file)
                .unwrap_or_else(|e| panic!("{}: include {path}: {e}", page.display()));
            if let Some(anchor) = anchor.filter(|a| !a.chars().next().unwrap().is_ascii_digit()) {
                assert!(
                    body.contains(&format!("ANCHOR: {anchor}"))
                        && body.contains(&format!("ANCHOR_END: {anchor}")),
                    "{}: anchor `{anchor}` not found in {path}",
                    page.display()
                );
            }
            checked += 1;
        }
    }
    assert!(checked >= 3, "only {checked} includes found");
}

#[test]
fn no_code_block_is_ignored() {
    for page in book_pages() {
        let text = std::fs::read_to_string(&page).unwrap();
        for fence in ["```rust,ignore", "```ignore", "```rust,no_run"] {
            assert!(
                !text.contains(fence),
                "{} has a `{fence}` block",
                page.display()
            );
        }
    }
}
