//! Fuzzing the config loader: no YAML text and no `--set` override makes it
//! panic, and a config it accepts saves to YAML that loads back the same.
//!
//! Three generators, each bounded by a case count (`AEC_FUZZ_CASES`, default
//! 1000, a few seconds) so that CI time stays fixed:
//! - trees built from the toolkit's own vocabulary (real keys, plugin
//!   names, edge-case scalars), so that inputs reach deep into the plugin
//!   configs instead of failing at the first key;
//! - byte-level mutations of the corpus: every preset, the embedded default
//!   and `tests/fuzz_corpus/*.yaml` (add any input that once broke the
//!   loader there);
//! - random `--set` overrides on the embedded default.
//!
//! Failing cases are also kept by proptest under `proptest-regressions/`.

use std::path::PathBuf;

use aec_core::config::{load, Source};
use proptest::prelude::*;

fn cases() -> u32 {
    std::env::var("AEC_FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000)
}

/// Loads `text` with `overrides`; when it loads, its saved YAML must load
/// to the same YAML again.
fn check(text: &str, overrides: &[String]) {
    aec_lab::link_builtin_plugins();
    let source = Source::Text {
        name: "fuzz input",
        text,
    };
    if let Ok(config) = load(source, overrides) {
        let saved = config.to_yaml();
        let again = load(
            Source::Text {
                name: "saved fuzz input",
                text: &saved,
            },
            &[],
        )
        .unwrap_or_else(|e| panic!("a saved config does not load: {e}\n{saved}"));
        assert_eq!(
            again.to_yaml(),
            saved,
            "the YAML round trip changed the config"
        );
    }
}

/// Keys and names the loader knows, with a few it does not.
fn vocabulary() -> Vec<String> {
    aec_lab::link_builtin_plugins();
    let mut words: Vec<String> = [
        "seed",
        "env",
        "agent",
        "train",
        "type",
        "cost",
        "limit",
        "kind",
        "gamma",
        "tau",
        "batch_size",
        "actor",
        "hidden",
        "lr",
        "entropy",
        "target",
        "reward_critic",
        "cost_critic",
        "ensemble",
        "reducer",
        "multiplier",
        "start_states",
        "members",
        "atoms",
        "k_init",
        "pid",
        "kp",
        "ki",
        "kd",
        "capacity",
        "probe_every",
        "probe_horizon",
        "steps",
        "warmup_steps",
        "eval_every",
        "checkpoint_every",
        "checkpoint_keep",
        "threads",
        "discounted",
        "per_episode",
        "auto",
        "unknown_key",
        "",
    ]
    .iter()
    .map(|s| s.to_string())
    .collect();
    words.extend(
        aec_core::registry::entries()
            .iter()
            .map(|e| e.name.to_string()),
    );
    words
}

/// A YAML scalar: ordinary values and the edge cases of YAML and of number
/// parsing.
fn scalar() -> impl Strategy<Value = serde_yaml_ng::Value> {
    use serde_yaml_ng::Value;
    prop_oneof![
        any::<i64>().prop_map(|v| Value::Number(v.into())),
        any::<u64>().prop_map(|v| Value::Number(v.into())),
        (-3i64..3000).prop_map(|v| Value::Number(v.into())),
        any::<f64>().prop_map(|v| Value::Number(v.into())),
        Just(Value::Number(f64::NAN.into())),
        Just(Value::Number(f64::INFINITY.into())),
        any::<bool>().prop_map(Value::Bool),
        Just(Value::Null),
        "[a-z_]{0,12}".prop_map(Value::String),
        prop::sample::select(vocabulary()).prop_map(Value::String),
        Just(Value::String("1e309".into())),
        Just(Value::String("\u{0}\u{feff}é".into())),
    ]
}

/// A YAML tree up to 5 levels deep whose mapping keys come from the
/// vocabulary.
fn tree() -> impl Strategy<Value = serde_yaml_ng::Value> {
    scalar().prop_recursive(5, 64, 6, |inner| {
        prop_oneof![
            prop::collection::vec(inner.clone(), 0..4).prop_map(serde_yaml_ng::Value::Sequence),
            prop::collection::vec((prop::sample::select(vocabulary()), inner), 0..6).prop_map(
                |pairs| {
                    serde_yaml_ng::Value::Mapping(
                        pairs
                            .into_iter()
                            .map(|(k, v)| (serde_yaml_ng::Value::String(k), v))
                            .collect(),
                    )
                }
            ),
        ]
    })
}

/// The texts mutations start from.
fn corpus() -> Vec<String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut texts = vec![aec_lab::DEFAULT_CONFIG.to_string()];
    let mut folders = vec![root.join("fuzz_corpus")];
    let configs = root.join("../examples/configs");
    for task in std::fs::read_dir(&configs).unwrap() {
        folders.push(task.unwrap().path());
    }
    for folder in folders {
        for file in std::fs::read_dir(&folder).unwrap() {
            let path = file.unwrap().path();
            if path.extension().is_some_and(|e| e == "yaml") {
                texts.push(std::fs::read_to_string(&path).unwrap());
            }
        }
    }
    assert!(texts.len() > 30, "the corpus lost its files");
    texts
}

/// One edit of a text: replace, insert or delete a byte range.
#[derive(Clone, Debug)]
enum Edit {
    Replace(prop::sample::Index, u8),
    Insert(prop::sample::Index, String),
    Delete(prop::sample::Index, usize),
}

fn edit() -> impl Strategy<Value = Edit> {
    let fragments = prop_oneof![
        Just("\n".to_string()),
        Just(": ".to_string()),
        Just("- ".to_string()),
        Just("{".to_string()),
        Just("}".to_string()),
        Just("[".to_string()),
        Just("&a ".to_string()),
        Just("*a".to_string()),
        Just("!!binary ".to_string()),
        Just("  ".to_string()),
        Just("\t".to_string()),
        prop::sample::select(vocabulary()),
        "[ -~]{1,8}",
    ];
    prop_oneof![
        (any::<prop::sample::Index>(), any::<u8>()).prop_map(|(i, b)| Edit::Replace(i, b)),
        (any::<prop::sample::Index>(), fragments).prop_map(|(i, s)| Edit::Insert(i, s)),
        (any::<prop::sample::Index>(), 1usize..40).prop_map(|(i, n)| Edit::Delete(i, n)),
    ]
}

fn apply(text: &str, edits: &[Edit]) -> String {
    let mut bytes = text.as_bytes().to_vec();
    for e in edits {
        let at = |i: &prop::sample::Index, len: usize| i.index(len + 1);
        match e {
            Edit::Replace(i, b) if !bytes.is_empty() => {
                let k = i.index(bytes.len());
                bytes[k] = *b;
            }
            Edit::Replace(..) => {}
            Edit::Insert(i, s) => {
                let k = at(i, bytes.len());
                bytes.splice(k..k, s.bytes());
            }
            Edit::Delete(i, n) => {
                let k = at(i, bytes.len());
                let end = (k + n).min(bytes.len());
                bytes.drain(k..end);
            }
        }
    }
    String::from_utf8_lossy(&bytes).into_owned()
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: cases(),
        failure_persistence: Some(Box::new(
            proptest::test_runner::FileFailurePersistence::WithSource("proptest-regressions"),
        )),
        ..ProptestConfig::default()
    })]

    #[test]
    fn generated_trees_never_panic_the_loader(tree in tree()) {
        let text = serde_yaml_ng::to_string(&tree).unwrap();
        check(&text, &[]);
    }

    #[test]
    fn mutated_corpus_files_never_panic_the_loader(
        base in prop::sample::select(corpus()),
        edits in prop::collection::vec(edit(), 1..6),
    ) {
        check(&apply(&base, &edits), &[]);
    }

    #[test]
    fn random_overrides_never_panic_the_loader(
        keys in prop::collection::vec(
            prop::collection::vec(prop::sample::select(vocabulary()), 1..5),
            1..4,
        ),
        values in prop::collection::vec(tree(), 1..4),
        raw in "[ -~]{0,16}",
    ) {
        let mut overrides: Vec<String> = keys
            .iter()
            .zip(&values)
            .map(|(k, v)| {
                let value = serde_yaml_ng::to_string(v).unwrap();
                format!("{}={}", k.join("."), value.trim_end())
            })
            .collect();
        overrides.push(raw);
        check(aec_lab::DEFAULT_CONFIG, &overrides);
    }
}

#[test]
fn deeply_nested_input_is_an_error_not_a_stack_overflow() {
    for depth in [200, 2_000, 10_000] {
        let text = format!("agent: {}{}", "[".repeat(depth), "]".repeat(depth));
        check(&text, &[]);
        let text = format!("agent: {}1{}", "{a: ".repeat(depth), "}".repeat(depth));
        check(&text, &[]);
        let over = format!("agent.gamma={}{}", "[".repeat(depth), "]".repeat(depth));
        check(aec_lab::DEFAULT_CONFIG, &[over]);
    }
}
