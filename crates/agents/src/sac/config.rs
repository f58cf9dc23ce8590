//! `agent: { type: sac, … }` and `agent: { type: tqc, … }`: every key and
//! its defaults. TQC is SAC with distributional critics, so both share one
//! config struct; a [`SacPreset`] supplies what differs (the reward critic
//! and the actor's value).

use std::fmt::Debug;
use std::marker::PhantomData;

use aec_core::{check, AgentConfig, Result};
use serde::{Deserialize, Deserializer, Serialize, Serializer};

pub use crate::actor::PolicyConfig;
use crate::constraint::ConstraintConfig;
use crate::critic::{ActorValue, CriticConfig, CriticSlots};

/// The defaults that set one member of the SAC family apart.
pub trait SacPreset: Clone + Debug + Default + Send + Sync + 'static {
    /// The default slots of the reward critic's plugins.
    const REWARD_CRITIC: CriticSlots;
    /// The actor's value when `actor_value` is left out.
    fn actor_value() -> ActorValue;
}

/// Plain SAC: two scalar critics and their min.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SacDefaults;

impl SacPreset for SacDefaults {
    const REWARD_CRITIC: CriticSlots = CriticSlots::REWARD;

    fn actor_value() -> ActorValue {
        ActorValue::Reduced
    }
}

/// `reward_critic` with the preset's defaults for what it leaves out.
fn reward_critic<'de, D: Deserializer<'de>, P: SacPreset>(
    deserializer: D,
) -> std::result::Result<CriticConfig, D::Error> {
    CriticConfig::deserialize_with_defaults(deserializer, P::REWARD_CRITIC)
}

/// `agent: { type: sac }`.
pub type SacConfig = SacFamilyConfig<SacDefaults>;

// ANCHOR: sac_config
/// The config of SAC and TQC. Defaults follow the SAC paper and
/// Stable-Baselines3; `P` supplies the reward critic and actor value.
#[derive(Clone, Debug, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default, bound = "")]
pub struct SacFamilyConfig<P: SacPreset> {
    /// Discount γ of returns and cost returns.
    pub gamma: f64,
    /// Polyak coefficient τ of the target critics.
    pub tau: f64,
    /// Transitions per gradient update.
    pub batch_size: usize,
    /// The policy network.
    pub actor: PolicyConfig,
    /// The entropy coefficient α.
    pub entropy: EntropyConfig,
    /// The reward critic: an ensemble and the reducer of its targets.
    /// SAC: `mlp` with 2 members and `min`, the clipped double Q.
    /// TQC: `quantile` 5 × 25 and `tqc_truncation`.
    #[serde(deserialize_with = "reward_critic::<_, P>")]
    pub reward_critic: CriticConfig,
    /// Which reward value the actor maximises: `reduced` (SAC), `mean`
    /// (TQC: all atoms, untruncated) or `first`.
    pub actor_value: ActorValue,
    /// The cost critic and multiplier (the constraint head). Absent: an
    /// unconstrained agent. Present: SACLag, AECSAC, AECTQC and their
    /// relatives, depending on its plugins.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cost_critic: Option<ConstraintConfig>,
    #[serde(skip)]
    /// Which preset (SAC or TQC) filled the defaults; not a key.
    pub preset: PhantomData<P>,
}

impl<P: SacPreset> Default for SacFamilyConfig<P> {
    fn default() -> Self {
        SacFamilyConfig {
            gamma: 0.99,
            tau: 0.005,
            batch_size: 256,
            actor: PolicyConfig::default(),
            entropy: EntropyConfig::default(),
            reward_critic: CriticConfig::defaults(P::REWARD_CRITIC),
            actor_value: P::actor_value(),
            cost_critic: None,
            preset: PhantomData,
        }
    }
}
// ANCHOR_END: sac_config

/// `agent.entropy`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EntropyConfig {
    /// Whether α is learned toward `target`; `false` keeps `initial_alpha`.
    pub learn: bool,
    /// Target entropy: `auto` (−act_dim) or a number.
    pub target: EntropyTarget,
    /// α at the start.
    pub initial_alpha: f64,
    /// Adam learning rate of log α.
    pub lr: f64,
}

impl Default for EntropyConfig {
    fn default() -> Self {
        EntropyConfig {
            learn: true,
            target: EntropyTarget::Auto,
            initial_alpha: 1.0,
            lr: 3e-4,
        }
    }
}

/// The entropy target: `auto` or a number (YAML `target: auto`, `target: -3`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum EntropyTarget {
    /// −act_dim, the SAC paper's heuristic.
    Auto,
    /// A fixed target entropy.
    Value(f64),
}

impl Serialize for EntropyTarget {
    fn serialize<S: Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        match self {
            EntropyTarget::Auto => s.serialize_str("auto"),
            EntropyTarget::Value(v) => s.serialize_f64(*v),
        }
    }
}

impl<'de> Deserialize<'de> for EntropyTarget {
    fn deserialize<D: Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        #[derive(Deserialize)]
        #[serde(untagged)]
        enum Raw {
            Number(f64),
            Word(String),
        }
        match Raw::deserialize(d)? {
            Raw::Number(v) => Ok(EntropyTarget::Value(v)),
            Raw::Word(w) if w == "auto" => Ok(EntropyTarget::Auto),
            Raw::Word(w) => Err(serde::de::Error::custom(format!(
                "entropy target `{w}`: expected `auto` or a number"
            ))),
        }
    }
}

impl<P: SacPreset> SacFamilyConfig<P> {
    /// Checks every range under `path` (`agent`).
    pub fn check(&self, path: &str) -> Result<()> {
        check::half_open(path, "gamma", self.gamma, 0.0, 1.0)?;
        check::closed(path, "tau", self.tau, 0.0, 1.0)?;
        check::at_least(path, "batch_size", self.batch_size, 1)?;
        self.actor.validate(&check::join(path, "actor"))?;
        let entropy = check::join(path, "entropy");
        check::positive(&entropy, "initial_alpha", self.entropy.initial_alpha)?;
        check::positive(&entropy, "lr", self.entropy.lr)?;
        self.reward_critic
            .validate(&check::join(path, "reward_critic"))?;
        if let Some(cost) = &self.cost_critic {
            cost.validate(&check::join(path, "cost_critic"))?;
        }
        Ok(())
    }
}

/// Registers a member of the SAC family (a [`SacFamilyConfig`] with its
/// preset) as an agent `type`, built on the [`Sac`] runtime.
macro_rules! sac_family_agent {
    ($config:ty, $name:literal, $summary:literal) => {
        aec_core::plugin! {
            name: $name,
            summary: $summary,
            impl AgentConfig for $config {
                fn build(
                    &self,
                    ctx: &aec_core::BuildContext,
                    spec: &aec_core::AgentSpec,
                ) -> aec_core::Result<Box<dyn aec_core::Agent>> {
                    Ok(Box::new($crate::sac::Sac::new(self, ctx, spec)?))
                }
            }
            impl PluginConfig {
                fn validate(&self, path: &str) -> aec_core::Result<()> {
                    self.check(path)
                }
            }
        }
    };
}
pub(crate) use sac_family_agent;

sac_family_agent!(
    SacConfig,
    "sac",
    "Soft Actor-Critic with automatic entropy tuning; with `cost_critic`, SACLag / AECSAC."
);
