//! A run's YAML config: its typed schema, loading with `--set` overrides,
//! the differences between two configs, and error text that names the key.
//!
//! - [`schema`]: [`RunConfig`] and [`TrainConfig`], every key and default.
//! - [`load`](mod@load): the source file parsed by `serde_yaml_ng`, the
//!   overrides layered by the `config` crate, defaults filled in by serde,
//!   ranges validated.
//! - [`diff`]: [`differences`] between two config trees.
//! - [`errors`]: serde's messages turned into errors naming the full key.
//!
//! ```
//! use aec_core::config::{load, Source};
//!
//! // With no plugin crates linked, `env.type` cannot resolve; the error says
//! // which key and which names exist.
//! let err = load(Source::Text { name: "inline", text: "env: { type: nowhere }" }, &[]).unwrap_err();
//! assert!(err.to_string().contains("`env.type`"), "{err}");
//! ```

pub mod diff;
pub mod errors;
pub mod load;
pub mod schema;

pub use diff::{differences, is_at_or_under};
pub use errors::deserialize_at_path;
pub use load::{clone_via_yaml, load, load_tree, Source};
pub use schema::{MlflowConfig, RunConfig, Tracker, TrainConfig};
