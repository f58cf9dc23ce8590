//! Declaring a plugin once.
//!
//! Every role's config trait (and the `env`, `agent` and cost-wrapper
//! registries) has [`PluginConfig`] as its supertrait, which carries the
//! range check `validate` with a default that accepts everything. A plugin
//! is then declared by one [`plugin!`](crate::plugin!) invocation that
//! writes its YAML `type` name once: the macro emits the typetag impl of
//! the role's config trait, the `PluginConfig` impl and the registry entry.
//!
//! `build` receives a [`BuildContext`] that knows the key path of the block
//! being built, so an error raised while building names the full key
//! (`agent.cost_critic.reducer.trim`), as a config error does.

use std::fmt::Debug;

use crate::error::{Error, Result};
use crate::registry::Role;

/// The supertrait of every plugin config trait: what all of them share.
pub trait PluginConfig: Debug + Send + Sync {
    /// Checks value ranges; `path` is this block's key path
    /// (`agent.cost_critic.reducer`). The default accepts every value.
    fn validate(&self, _path: &str) -> Result<()> {
        Ok(())
    }
}

/// Ties a role's config trait object (`dyn TargetReducerConfig`) to its
/// [`Role`], so that [`plugin!`](crate::plugin!) finds the role from the
/// trait it implements, and a default for a slot can say which role it
/// lacks.
pub trait RoleConfig {
    /// The role whose configs this trait object holds.
    const ROLE: Role;

    /// A stand-in config for a slot whose default plugin is not linked into
    /// the binary: it fails validation and building with an error naming the
    /// slot's key path (see [`crate::defaults`]).
    fn unlinked(slot: &str) -> Box<Self>;
}

/// Where a plugin is being built: the key path of its block, and whether
/// what is built will be asked to render. Errors made through it carry the
/// full path.
///
/// ```
/// use aec_core::plugin::BuildContext;
///
/// let ctx = BuildContext::new("agent").child("cost_critic").child("reducer");
/// assert_eq!(ctx.path(), "agent.cost_critic.reducer");
/// let err = ctx.invalid("trim", "must leave at least one member");
/// assert_eq!(
///     err.to_string(),
///     "`agent.cost_critic.reducer.trim`: must leave at least one member"
/// );
/// ```
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BuildContext {
    path: String,
    rendering: bool,
    evaluating: bool,
}

impl BuildContext {
    /// The context of the block at `path` (`""` for the root).
    pub fn new(path: impl Into<String>) -> Self {
        BuildContext {
            path: path.into(),
            rendering: false,
            evaluating: false,
        }
    }

    /// The same context, for an environment that will be asked for its
    /// [`crate::View`] every step (a video): gymnasium's environments are
    /// then made with `render_mode="rgb_array"`.
    pub fn with_rendering(mut self) -> Self {
        self.rendering = true;
        self
    }

    /// Whether what is built will be asked to render.
    pub fn rendering(&self) -> bool {
        self.rendering
    }

    /// The same context, for an environment that runs evaluation episodes
    /// (the trainer's evaluation and video envs): a wrapper that shapes
    /// the reward for learning, such as `saute`, then reports the task's.
    pub fn evaluating_episodes(mut self) -> Self {
        self.evaluating = true;
        self
    }

    /// Whether what is built runs evaluation episodes.
    pub fn evaluating(&self) -> bool {
        self.evaluating
    }

    /// This block's key path.
    pub fn path(&self) -> &str {
        &self.path
    }

    /// The context of the sub-block `key`.
    pub fn child(&self, key: &str) -> Self {
        BuildContext {
            path: self.key(key),
            rendering: self.rendering,
            evaluating: self.evaluating,
        }
    }

    /// The full key path of this block's field `field`.
    pub fn key(&self, field: &str) -> String {
        crate::check::join(&self.path, field)
    }

    /// An invalid-value error at this block's field `field`.
    pub fn invalid(&self, field: &str, message: impl Into<String>) -> Error {
        Error::InvalidValue {
            key: self.key(field),
            message: message.into(),
        }
    }
}

/// Declares a plugin: its YAML `type` name (written once), a one-line
/// summary, the metrics it reports, the impl of its role's config trait and,
/// optionally, its range checks.
///
/// The macro emits `#[typetag::serde(name = …)]` on the role impl (so the
/// crate depends on `typetag`), the [`PluginConfig`] impl, and the
/// registry entry whose default config is the config type's `Default`.
///
/// ```
/// use aec_core::plugin::BuildContext;
/// use aec_core::{registry, ReducerSpec, Role, Stateful, TargetReducer, TargetReducerConfig};
/// use serde::{Deserialize, Serialize};
/// use tch::Tensor;
///
/// /// Keeps member `member`.
/// #[derive(Debug)]
/// struct OneMember(i64);
/// impl Stateful for OneMember {}
/// impl TargetReducer for OneMember {
///     fn reduce(&self, values: &Tensor) -> Tensor { values.get(self.0) }
/// }
///
/// #[derive(Debug, Default, Serialize, Deserialize)]
/// #[serde(deny_unknown_fields, default)]
/// struct OneMemberConfig { member: usize }
///
/// aec_core::plugin! {
///     name: "one_member",
///     summary: "One member's values.",
///     impl TargetReducerConfig for OneMemberConfig {
///         fn build(&self, ctx: &BuildContext, spec: &ReducerSpec) -> aec_core::Result<Box<dyn TargetReducer>> {
///             if self.member >= spec.members {
///                 return Err(ctx.invalid("member", format!("the ensemble has {} members", spec.members)));
///             }
///             Ok(Box::new(OneMember(self.member as i64)))
///         }
///     }
/// }
///
/// assert!(registry::names(Role::TargetReducer).contains(&"one_member"));
/// let config = OneMemberConfig { member: 3 };
/// let ctx = BuildContext::new("agent.reward_critic.reducer");
/// let err = config.build(&ctx, &ReducerSpec { members: 2, atoms: 1 }).unwrap_err();
/// assert!(err.to_string().contains("`agent.reward_critic.reducer.member`"), "{err}");
/// ```
#[macro_export]
macro_rules! plugin {
    (
        name: $name:literal,
        summary: $summary:literal,
        $(metrics: [$($metric:literal => $about:literal),* $(,)?],)?
        impl $role:ident for $config:ty { $($build:tt)* }
        $(impl PluginConfig { $($validate:tt)* })?
    ) => {
        #[typetag::serde(name = $name)]
        impl $role for $config {
            $($build)*
        }

        impl $crate::plugin::PluginConfig for $config {
            $($($validate)*)?
        }

        $crate::inventory::submit! {
            $crate::registry::PluginEntry {
                role: <dyn $role as $crate::plugin::RoleConfig>::ROLE,
                name: $name,
                summary: $summary,
                metrics: &[$($(($metric, $about)),*)?],
                default_config: || $crate::registry::tagged_default::<$config>($name),
            }
        }
    };
}

/// The stand-in config of a slot whose default plugin is not linked (see
/// [`RoleConfig::unlinked`]). It is never registered, so it appears in no
/// list of plugins.
#[derive(Clone, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Unlinked {
    /// The slot whose default is missing.
    pub slot: String,
}

/// The typetag name of [`Unlinked`]; filtered out of the names that errors
/// list.
pub const UNLINKED: &str = "unlinked_default";

impl Unlinked {
    /// The error it reports, at the block's key path.
    pub fn error(&self, path: &str) -> Error {
        Error::UnlinkedDefault {
            key: path.to_string(),
            slot: self.slot.clone(),
        }
    }
}

impl PluginConfig for Unlinked {
    fn validate(&self, path: &str) -> Result<()> {
        Err(self.error(path))
    }
}

/// Ties a role's config trait to its [`Role`] and gives it the
/// [`Unlinked`] stand-in: `role_config!(TargetReducerConfig, TargetReducer,
/// (&ReducerSpec) -> dyn TargetReducer)` lists the arguments of `build`
/// after the context.
macro_rules! role_config {
    ($config:ident, $role:ident, ($($arg:ty),*) -> $runtime:ty) => {
        impl $crate::plugin::RoleConfig for dyn $config {
            const ROLE: $crate::registry::Role = $crate::registry::Role::$role;
            fn unlinked(slot: &str) -> Box<Self> {
                Box::new($crate::plugin::Unlinked { slot: slot.into() })
            }
        }

        #[typetag::serde(name = "unlinked_default")]
        impl $config for $crate::plugin::Unlinked {
            fn build(
                &self,
                ctx: &$crate::plugin::BuildContext,
                $(_: $arg),*
            ) -> $crate::Result<Box<$runtime>> {
                Err(self.error(ctx.path()))
            }
        }
    };
}
pub(crate) use role_config;
