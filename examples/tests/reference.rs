//! The generated reference pages in `book/src/reference/` are current:
//! each equals what `aec_cli::reference` renders from the code now.
//! `AEC_BLESS=1 cargo test -p aec-examples --test reference` rewrites them.

use std::path::Path;

#[test]
fn generated_reference_pages_are_up_to_date() {
    aec_cli::link_builtin_plugins();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../book/src/reference");
    let bless = std::env::var_os("AEC_BLESS").is_some_and(|v| v == "1");
    let mut stale = Vec::new();
    for (name, rendered) in aec_cli::reference::pages() {
        let path = dir.join(name);
        if bless {
            std::fs::create_dir_all(&dir).unwrap();
            std::fs::write(&path, &rendered).unwrap();
            continue;
        }
        let written = std::fs::read_to_string(&path).unwrap_or_default();
        if written != rendered {
            stale.push(path.display().to_string());
        }
    }
    assert!(
        stale.is_empty(),
        "stale generated pages: {stale:?}; regenerate them with \
         `AEC_BLESS=1 cargo test -p aec-examples --test reference`"
    );
}
