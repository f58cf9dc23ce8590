//! `aec-lab`: the library under every front-end of the toolkit. The `aec`
//! command line (`crates/cli`) parses arguments and prints; the Python
//! package (`crates/py`) converts to and from Python; both call the same
//! functions here, so a run, a grid or a table made from either is made by
//! the same code. A new front-end (a notebook kernel, a web UI, another
//! language's bindings) plugs in here too.
//!
//! | module | job |
//! |---|---|
//! | [`run`] | the run façade: config sources, train, resume, evaluate, the outcome |
//! | [`grid`] | grid files, plans, manifests, run states, the local pool, Slurm, status, export, the worker |
//! | [`results`] | runs found in folders, summaries, tables, statistics, plots |
//! | [`policy_export`] | a checkpoint's policy exported to ONNX and TorchScript, and its actions |
//! | [`plugins`] | the registered plugins as `aec plugins` lists them |
//! | [`theory`] | the checked set-up of Theorem 1's Monte-Carlo check |
//!
//! Nothing here parses a command line or prints to stdout: errors carry
//! what went wrong, naming config fields rather than flags, and long work
//! reports progress through traits ([`grid::local::PoolProgress`]) or
//! stderr lines that a front-end may show.
#![warn(missing_docs)]

pub mod grid;
pub mod plugins;
pub mod policy_export;
pub mod results;
pub mod run;
pub mod theory;

/// The embedded default run: AECSAC on the native `point_run` task.
pub const DEFAULT_CONFIG: &str = include_str!("../../../examples/configs/point_run/aecsac.yaml");

/// The preset name of [`DEFAULT_CONFIG`], which default run names start with.
pub const DEFAULT_CONFIG_NAME: &str = "aecsac";

/// References every built-in plugin crate, so the linker keeps their
/// registrations (a crate nothing references is dropped, and its plugins with
/// it): the default plugins ([`aec_plugins::link_all`]) and the gymnasium
/// bridge.
pub fn link_builtin_plugins() {
    aec_plugins::link_all();
    aec_gym::link();
}
