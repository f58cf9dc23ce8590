//! Core of the constrained-RL toolkit.
//!
//! This crate holds everything the learners and the plugins agree on:
//! spaces ([`BoxSpace`]), transitions and batches, the CMDP [`Env`] trait, the
//! contiguous [`ReplayBuffer`], the four plugin roles of the paper's agents
//! (see [`roles`]), the [`Agent`] trait, the plugin [`registry`], and YAML
//! config loading with errors that name the offending key ([`config`]).
//!
//! Each role is a pair: a runtime trait and a `#[typetag::serde(tag = "type")]`
//! config trait whose `build` makes the runtime object. A plugin crate
//! implements the pair and declares itself once with [`plugin!`]: its name,
//! summary, metrics and config. The defaults of the slots an agent leaves
//! empty are declared by whichever crate links the plugins ([`defaults`]).
#![warn(missing_docs)]

pub mod agent;
pub mod check;
pub mod config;
pub mod cost_wrapper;
pub mod defaults;
pub mod env;
pub mod error;
pub mod memory;
pub mod metrics;
pub mod plugin;
pub mod policy_graph;
pub mod precision;
pub mod profile;
pub mod registry;
pub mod replay;
pub mod rng;
pub mod roles;
pub mod space;
pub mod state;
pub mod stats;
pub mod transition;
pub mod vector_env;
pub mod view;

pub use agent::{
    ActMode, Agent, AgentConfig, AgentSpec, ConstraintInfo, CriticValues, EpisodeCost,
    EstimatedPolicy, Learning, ProbeReport, ProbeSettings,
};
pub use cost_wrapper::{CostWrapper, CostWrapperConfig, Needs, Readings, Shaped};
pub use env::{CostLimit, Env, EnvConfig, LimitKind, Step};
pub use error::{Error, Result};
pub use metrics::Metrics;
pub use plugin::{BuildContext, PluginConfig};
pub use policy_graph::{DenseLayer, GaussianHead, PolicyGraph};
pub use precision::{CpuBf16Support, Precision};
pub use registry::{PluginEntry, Role};
pub use replay::ReplayBuffer;
pub use roles::{
    BiasFeedback, CriticEnsemble, CriticEnsembleConfig, CriticSpec, MultiplierController,
    MultiplierControllerConfig, ReducerSpec, StartStateBuffer, StartStateBufferConfig,
    TargetReducer, TargetReducerConfig,
};
pub use space::BoxSpace;
pub use state::{PluginState, Stateful};
pub use transition::{Batch, Transition};
pub use vector_env::VectorEnv;
pub use view::{Pixels, Scene, SceneItem, View};

// Re-exported so that `plugin!` and `default_plugin!` work in crates that
// do not name these.
#[doc(hidden)]
pub use inventory;
#[doc(hidden)]
pub use serde_yaml_ng;
