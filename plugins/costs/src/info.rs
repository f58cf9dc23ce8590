//! `type: info`: a cost the environment reports in its step info.

use aec_core::plugin::BuildContext;
use aec_core::{CostLimit, CostWrapper, CostWrapperConfig, Needs, Readings, Result, Shaped};
use serde::{Deserialize, Serialize};

use aec_core::check;

/// `type: info`: the cost an environment already reports in its step info.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InfoConfig {
    /// The `info` entry holding the cost.
    pub key: String,
}

impl Default for InfoConfig {
    fn default() -> Self {
        InfoConfig { key: "cost".into() }
    }
}

/// The runtime of [`InfoConfig`].
#[derive(Debug)]
pub struct Info {
    key: String,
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

    fn default_limit(&self) -> Option<CostLimit> {
        Some(CostLimit::per_episode(25.0))
    }
}

aec_core::plugin! {
    name: "info",
    summary: "Cost = info[key], a cost the environment reports itself.",
    impl CostWrapperConfig for InfoConfig {
        fn build(&self, _: &BuildContext) -> Result<Box<dyn CostWrapper>> {
            Ok(Box::new(Info {
                key: self.key.clone(),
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
            Ok(())
        }
    }
}
