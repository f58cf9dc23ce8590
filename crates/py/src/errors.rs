//! An error chain raised as the `aec.errors` exception it belongs to, with
//! the text the CLI prints after `error: `.

use aec_core::Error;
use pyo3::prelude::*;

/// The exception classes of `python/aec/errors.py`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ErrorClass {
    /// A config, an override or an argument that cannot be used.
    Config,
    /// An environment that failed to build, reset or step.
    Env,
    /// A NaN or infinity in a loss, coefficient or controller output.
    Numerical,
    /// Run folders, checkpoints, files and libtorch.
    Run,
}

impl ErrorClass {
    fn python_name(self) -> &'static str {
        match self {
            ErrorClass::Config => "ConfigError",
            ErrorClass::Env => "EnvError",
            ErrorClass::Numerical => "NumericalFault",
            ErrorClass::Run => "RunError",
        }
    }

    /// The class of the first toolkit error in the chain; errors from the
    /// commands' own checks are about their arguments.
    pub(crate) fn of(e: &anyhow::Error) -> ErrorClass {
        let Some(error) = e.chain().find_map(|c| c.downcast_ref::<Error>()) else {
            return if e.chain().any(|c| c.is::<std::io::Error>()) {
                ErrorClass::Run
            } else {
                ErrorClass::Config
            };
        };
        match error {
            Error::ConfigNotFound { .. }
            | Error::MalformedYaml { .. }
            | Error::UnknownKey { .. }
            | Error::UnknownType { .. }
            | Error::InvalidValue { .. }
            | Error::OutOfRange { .. }
            | Error::BadOverride { .. }
            | Error::NotRegistered { .. }
            | Error::UnlinkedDefault { .. }
            | Error::ConfigChanged { .. }
            | Error::NoSuchBlock { .. }
            | Error::ConfigIsFolder { .. }
            | Error::BadMetricName { .. } => ErrorClass::Config,
            Error::Env(_) => ErrorClass::Env,
            Error::NonFinite { .. } => ErrorClass::Numerical,
            _ => ErrorClass::Run,
        }
    }
}

/// `e` as a Python exception: of `class`, or of the class its chain
/// belongs to. The message is the whole chain, as `aec` prints it.
pub(crate) fn raise(py: Python<'_>, e: &anyhow::Error, class: Option<ErrorClass>) -> PyErr {
    let class = class.unwrap_or_else(|| ErrorClass::of(e));
    let text = in_python_terms(&format!("{e:#}"));
    let exception = py
        .import("aec.errors")
        .and_then(|module| module.getattr(class.python_name()))
        .and_then(|class| class.call1((text.clone(),)));
    match exception {
        Ok(value) => PyErr::from_value(value),
        // Only a broken install lacks aec.errors; keep the message anyway.
        Err(_) => pyo3::exceptions::PyRuntimeError::new_err(text),
    }
}

/// The CLI's words in a message, and what a Python caller writes instead.
/// The library's errors speak the CLI's language, which the CLI prints as
/// is; a Python caller gets the arguments of the function it called.
const CLI_TO_PYTHON: &[(&str, &str)] = &[
    ("`--set train.steps=N`", "`overrides={'train.steps': N}`"),
    ("choose another --out", "choose another `out=`"),
    ("`--episodes`", "`episodes`"),
    ("--episodes", "episodes"),
    ("`aec train` instead", "`aec.train` instead"),
    (
        "with --policy deterministic",
        "with `policy=\"deterministic\"`",
    ),
    (
        "`aec grid GRID.yaml` writes one",
        "`aec.grid(\"GRID.yaml\")` writes one",
    ),
];

/// `text` with the CLI's flags and commands named as the Python package's
/// arguments and functions: `--set K=V` as `overrides={'K': V}`, `--out` as
/// `out=`, `aec resume DIR` as `aec.resume('DIR')`, `aec eval DIR` as
/// `aec.evaluate('DIR')`.
pub(crate) fn in_python_terms(text: &str) -> String {
    let mut text = text.to_string();
    for (cli, python) in CLI_TO_PYTHON {
        text = text.replace(cli, python);
    }
    for (command, function) in [("aec resume ", "aec.resume"), ("aec eval ", "aec.evaluate")] {
        let pattern = format!("`{command}");
        while let Some(start) = text.find(&pattern) {
            let rest = &text[start + pattern.len()..];
            let Some(end) = rest.find('`') else { break };
            let call = format!("`{function}({:?})`", &rest[..end]);
            text.replace_range(start..start + pattern.len() + end + 1, &call);
        }
    }
    // `--set 'block={}'` (the whole block with its defaults).
    while let Some(start) = text.find("`--set '") {
        let rest = &text[start + "`--set '".len()..];
        let Some(end) = rest.find("'`") else { break };
        let call = match rest[..end].split_once('=') {
            Some((key, value)) => format!("`overrides={{'{key}': {value}}}`"),
            None => break,
        };
        text.replace_range(start..start + "`--set '".len() + end + 2, &call);
    }
    text
}
