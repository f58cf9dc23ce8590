//! The two env types of the bridge: `gymnasium` (any gymnasium id, with a
//! cost wrapper) and `safety_gymnasium` (Safety-Gymnasium's own tasks and
//! costs).

use std::path::{Path, PathBuf};

use aec_core::plugin::BuildContext;
use aec_core::{check, CostLimit, CostWrapperConfig, Env, EnvConfig, Error, Result};
use serde::{Deserialize, Serialize};

use crate::bridge::{CostSource, GymEnv, MakeSpec, Process};

fn default_wrapper() -> Box<dyn CostWrapperConfig> {
    aec_core::defaults::plugin(aec_core::defaults::slots::GYMNASIUM_WRAPPER)
}

// ANCHOR: gymnasium
/// `type: gymnasium`: `gymnasium.make(id, **kwargs)` with a cost wrapper.
#[derive(Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GymnasiumConfig {
    /// A registered gymnasium id (`Walker2d-v4`), `module:Env-v0`, or
    /// `module:Name` for a `gymnasium.Env` class or a function that makes one.
    pub id: String,
    /// Keyword arguments of `gymnasium.make`.
    #[serde(default = "empty_mapping")]
    pub kwargs: serde_yaml_ng::Value,
    /// The time limit; `null` keeps the id's own.
    #[serde(default)]
    pub max_episode_steps: Option<usize>,
    /// Python modules to import before `make`, for ids that a package of
    /// your own registers.
    #[serde(default)]
    pub imports: Vec<String>,
    /// The cost wrapper: what a step costs (and, for Circle, what it earns).
    #[serde(default = "default_wrapper")]
    pub wrapper: Box<dyn CostWrapperConfig>,
    /// The cost limit, the same block as every env type's; `null` takes
    /// the wrapper's usual limit for its task (`aec plugins` lists them).
    #[serde(default)]
    pub cost: Option<CostLimit>,
    /// The observation length this config was written for; when set, an
    /// env of another size is an error before training. `null` accepts any.
    #[serde(default)]
    pub obs_dim: Option<usize>,
    /// The action length this config was written for, checked the same way.
    #[serde(default)]
    pub action_dim: Option<usize>,
    /// Where the env runs: `worker` (a process of its own) or `in_process`.
    #[serde(default)]
    pub process: ProcessKind,
    /// The Python a worker runs; `null` takes `$AEC_GYM_PYTHON`, else the
    /// gym venv's (`.venv-gym/bin/python`).
    #[serde(default)]
    pub python: Option<PathBuf>,
    /// How many times per env a worker that dies or raises is replaced;
    /// the episode in flight then ends as truncated. 0 stops the run.
    #[serde(default)]
    pub restart_on_crash: usize,
    /// A pickled Python function that makes the env, in place of
    /// `gymnasium.make(id)` (`id` then only names it): set by
    /// `aec.train(env_factory=…)`, not written by hand.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub factory: Option<String>,
}
// ANCHOR_END: gymnasium

impl Default for GymnasiumConfig {
    fn default() -> Self {
        GymnasiumConfig {
            id: "Walker2d-v4".into(),
            kwargs: empty_mapping(),
            max_episode_steps: None,
            imports: Vec::new(),
            wrapper: default_wrapper(),
            cost: None,
            obs_dim: None,
            action_dim: None,
            process: ProcessKind::default(),
            python: None,
            restart_on_crash: 0,
            factory: None,
        }
    }
}

/// `env.process`: where a gymnasium env runs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ProcessKind {
    /// A worker process of its own, running the gym stack's Python: a crash
    /// of the env cannot take the trainer down, and any process can train.
    #[default]
    Worker,
    /// The interpreter this process embeds (the CLI's; never the Python
    /// package's): no pipe between trainer and env, and no protection.
    InProcess,
}

/// The keys both env types share, checked and built the same way.
struct Shared<'a> {
    kind: &'static str,
    id: &'a str,
    kwargs: &'a serde_yaml_ng::Value,
    max_episode_steps: Option<usize>,
    obs_dim: Option<usize>,
    action_dim: Option<usize>,
    process: ProcessKind,
    python: Option<&'a Path>,
    restart_on_crash: usize,
}

impl Shared<'_> {
    fn validate(&self, path: &str) -> Result<()> {
        if self.process == ProcessKind::InProcess {
            for (key, set) in [
                ("python", self.python.is_some()),
                ("restart_on_crash", self.restart_on_crash > 0),
            ] {
                if set {
                    return Err(Error::InvalidValue {
                        key: check::join(path, key),
                        message: "applies to env workers only, but `process` is in_process; \
                                  remove it or set `process: worker`"
                            .into(),
                    });
                }
            }
        }
        if let Some(python) = self.python {
            if python.as_os_str().is_empty() {
                return Err(Error::InvalidValue {
                    key: check::join(path, "python"),
                    message: "is empty; name a Python executable, or null for the gym venv's"
                        .into(),
                });
            }
        }
        if self.id.trim().is_empty() {
            return Err(Error::InvalidValue {
                key: check::join(path, "id"),
                message: "must name an environment id".into(),
            });
        }
        kwargs_json(path, self.kwargs)?;
        if let Some(steps) = self.max_episode_steps {
            check::at_least(path, "max_episode_steps", steps, 1)?;
        }
        for (key, stated) in [("obs_dim", self.obs_dim), ("action_dim", self.action_dim)] {
            if let Some(stated) = stated {
                check::at_least(path, key, stated, 1)?;
            }
        }
        Ok(())
    }

    fn build(
        &self,
        ctx: &BuildContext,
        imports: &[String],
        factory: Option<&str>,
        cost: CostSource,
        limit: Option<CostLimit>,
    ) -> Result<Box<dyn Env>> {
        let spec = MakeSpec {
            kind: self.kind,
            id: self.id.to_string(),
            kwargs_json: kwargs_json("env", self.kwargs)?,
            max_episode_steps: self.max_episode_steps,
            imports: imports.to_vec(),
            render: ctx.rendering(),
            factory: factory.map(str::to_string),
        };
        let process = match self.process {
            ProcessKind::Worker => Process::Worker {
                interpreter: crate::worker::interpreter(self.python)?,
                restart_on_crash: self.restart_on_crash,
            },
            ProcessKind::InProcess => Process::InProcess,
        };
        let env = GymEnv::make(&spec, cost, process)?.with_limit(limit);
        self.check_sizes(&env)?;
        Ok(Box::new(env))
    }

    /// Checks the sizes a config states against the env's, so that a config
    /// written for one version of a task (Ant-v4 with or without contact
    /// forces, say) fails when it is built, before any training, instead of
    /// training networks of another size. The error names the key, the
    /// stated value and the env's.
    fn check_sizes(&self, env: &dyn Env) -> Result<()> {
        let sizes = [
            (
                "obs_dim",
                self.obs_dim,
                env.observation_space().dim(),
                "observations",
            ),
            (
                "action_dim",
                self.action_dim,
                env.action_space().dim(),
                "actions",
            ),
        ];
        for (key, stated, actual, what) in sizes {
            match stated {
                Some(stated) if stated != actual => {
                    return Err(Error::InvalidValue {
                        key: format!("env.{key}"),
                        message: format!(
                            "is {stated}, but `{}` has {what} of length {actual}; set {actual} or remove the key",
                            self.id
                        ),
                    })
                }
                _ => {}
            }
        }
        Ok(())
    }
}

fn empty_mapping() -> serde_yaml_ng::Value {
    serde_yaml_ng::Value::Mapping(Default::default())
}

fn kwargs_json(path: &str, kwargs: &serde_yaml_ng::Value) -> Result<String> {
    if !matches!(kwargs, serde_yaml_ng::Value::Mapping(_)) {
        return Err(Error::InvalidValue {
            key: check::join(path, "kwargs"),
            message: "must be a mapping of keyword arguments".into(),
        });
    }
    serde_json::to_string(kwargs).map_err(|e| Error::InvalidValue {
        key: check::join(path, "kwargs"),
        message: e.to_string(),
    })
}

impl GymnasiumConfig {
    fn shared(&self) -> Shared<'_> {
        Shared {
            kind: "gymnasium",
            id: &self.id,
            kwargs: &self.kwargs,
            max_episode_steps: self.max_episode_steps,
            obs_dim: self.obs_dim,
            action_dim: self.action_dim,
            process: self.process,
            python: self.python.as_deref(),
            restart_on_crash: self.restart_on_crash,
        }
    }
}

aec_core::plugin! {
    name: "gymnasium",
    summary: "Any gymnasium task (MuJoCo, classic control) in an env worker, with a cost wrapper.",
    impl EnvConfig for GymnasiumConfig {
        fn build(&self, ctx: &BuildContext) -> Result<Box<dyn Env>> {
            let wrapper = self.wrapper.build(&ctx.child("wrapper"))?;
            self.shared()
                .build(ctx, &self.imports, self.factory.as_deref(), CostSource::Wrapper(wrapper), self.cost)
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            self.shared().validate(path)?;
            if let Some(factory) = &self.factory {
                let base64 = |c: char| c.is_ascii_alphanumeric() || "+/=".contains(c);
                if factory.is_empty() || !factory.chars().all(base64) {
                    return Err(Error::InvalidValue {
                        key: check::join(path, "factory"),
                        message: "is not a pickled function (base64 text), as `aec.train(env_factory=…)` writes; remove it to make `id` with gymnasium".into(),
                    });
                }
            }
            self.wrapper.validate(&check::join(path, "wrapper"))?;
            match &self.cost {
                Some(limit) => limit.validate(&check::join(path, "cost")),
                None => Ok(()),
            }
        }
    }
}

// ANCHOR: safety_gymnasium
/// `type: safety_gymnasium`: a Safety-Gymnasium task, whose step returns its
/// own cost (`obs, reward, cost, terminated, truncated, info`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SafetyGymnasiumConfig {
    /// A Safety-Gymnasium id, e.g. `SafetyPointGoal1-v0`.
    pub id: String,
    /// Keyword arguments of `safety_gymnasium.make`.
    pub kwargs: serde_yaml_ng::Value,
    /// The time limit; `null` keeps the id's own (1000 for Goal tasks).
    pub max_episode_steps: Option<usize>,
    /// The budget on the task's cost.
    pub cost: CostLimit,
    /// The observation length this config was written for; `null` accepts any.
    pub obs_dim: Option<usize>,
    /// The action length this config was written for; `null` accepts any.
    pub action_dim: Option<usize>,
    /// Where the env runs: `worker` (a process of its own) or `in_process`.
    pub process: ProcessKind,
    /// The Python a worker runs; `null` takes `$AEC_GYM_PYTHON`, else the
    /// gym venv's.
    pub python: Option<PathBuf>,
    /// How many times per env a worker that dies or raises is replaced.
    pub restart_on_crash: usize,
}
// ANCHOR_END: safety_gymnasium

impl Default for SafetyGymnasiumConfig {
    fn default() -> Self {
        SafetyGymnasiumConfig {
            id: "SafetyPointGoal1-v0".into(),
            kwargs: empty_mapping(),
            max_episode_steps: None,
            cost: CostLimit::per_episode(25.0),
            obs_dim: None,
            action_dim: None,
            process: ProcessKind::default(),
            python: None,
            restart_on_crash: 0,
        }
    }
}

impl SafetyGymnasiumConfig {
    fn shared(&self) -> Shared<'_> {
        Shared {
            kind: "safety_gymnasium",
            id: &self.id,
            kwargs: &self.kwargs,
            max_episode_steps: self.max_episode_steps,
            obs_dim: self.obs_dim,
            action_dim: self.action_dim,
            process: self.process,
            python: self.python.as_deref(),
            restart_on_crash: self.restart_on_crash,
        }
    }
}

aec_core::plugin! {
    name: "safety_gymnasium",
    summary: "A Safety-Gymnasium task (PointGoal1, CarGoal1, …) with its own cost, in an env worker.",
    impl EnvConfig for SafetyGymnasiumConfig {
        fn build(&self, ctx: &BuildContext) -> Result<Box<dyn Env>> {
            self.shared()
                .build(ctx, &[], None, CostSource::SafetyGymnasium(self.cost), None)
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            self.shared().validate(path)?;
            self.cost.validate(&check::join(path, "cost"))
        }
    }
}
