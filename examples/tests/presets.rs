//! Every preset under `examples/configs/` loads, validates, and spells out
//! every key (its resolved form equals the file).

use std::path::Path;

use aec_core::config::{load, Source};

#[test]
fn every_preset_loads_and_is_fully_spelled_out() {
    aec_cli::link_builtin_plugins();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("configs");
    let mut checked = 0;
    for task in std::fs::read_dir(&root).unwrap() {
        for file in std::fs::read_dir(task.unwrap().path()).unwrap() {
            let path = file.unwrap().path();
            if path.extension().is_none_or(|e| e != "yaml") {
                continue;
            }
            let config = load(Source::File(&path), &[])
                .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
            let resolved: serde_yaml_ng::Value =
                serde_yaml_ng::from_str(&config.to_yaml()).unwrap();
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
    }
    assert!(checked >= 65, "only {checked} presets found");
}
