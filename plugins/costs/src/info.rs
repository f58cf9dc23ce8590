//! `type: info`: a cost the environment reports in its step info.

use aec_core::plugin::BuildContext;
use aec_core::{
    CostLimit, CostWrapper, CostWrapperConfig, LimitKind, Needs, Readings, Result, Shaped,
};
use serde::{Deserialize, Serialize};

use crate::limits::{check_limit, per_episode_unless_stated};
use aec_core::check;

/// `type: info`: the cost an environment already reports in its step info.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InfoConfig {
    /// The `info` entry holding the cost.
    pub key: String,
    /// The budget; a bare number is per episode.
    #[serde(deserialize_with = "per_episode_unless_stated")]
    pub limit: CostLimit,
}

impl Default for InfoConfig {
    fn default() -> Self {
        InfoConfig {
            key: "cost".into(),
            limit: CostLimit {
                limit: 25.0,
                kind: LimitKind::PerEpisode,
            },
        }
    }
}

/// The runtime of [`InfoConfig`].
#[derive(Debug)]
pub struct Info {
    key: String,
    limit: CostLimit,
}

impl CostWrapper for Info {
    fn needs(&self) -> Needs {
        Needs {
            info_keys: vec![self.key.clone()],
            ..Needs::default()
        }
    }

    fn apply(&mut self, readings: &Readings) -> Result<Shaped> {
        Ok(Shaped {
            reward: readings.reward,
            cost: readings.info(&self.key)?,
        })
    }

    fn cost_limit(&self) -> Option<CostLimit> {
        Some(self.limit)
    }
}

aec_core::plugin! {
    name: "info",
    summary: "Cost = info[key], a cost the environment reports itself.",
    impl CostWrapperConfig for InfoConfig {
        fn build(&self, _: &BuildContext) -> Result<Box<dyn CostWrapper>> {
            Ok(Box::new(Info {
                key: self.key.clone(),
                limit: self.limit,
            }))
        }
    }
    impl PluginConfig {
        fn validate(&self, path: &str) -> Result<()> {
            if self.key.is_empty() {
                return Err(aec_core::Error::InvalidValue {
                    key: check::join(path, "key"),
                    message: "must name an info entry".into(),
                });
            }
            check_limit(path, &self.limit)
        }
    }
}
