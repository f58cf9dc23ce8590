//! What the agents' actors share: the policy network's config and the
//! actor loss.

use aec_core::{check, Result};
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

use crate::constraint::ConstraintHead;

/// `agent.actor`: the policy network of every agent.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct PolicyConfig {
    /// Hidden layer widths.
    pub hidden: Vec<usize>,
    /// Adam learning rate.
    pub lr: f64,
}

impl PolicyConfig {
    /// Checks the widths and the learning rate under `path`.
    pub fn validate(&self, path: &str) -> Result<()> {
        check::layer_widths(path, "hidden", &self.hidden)?;
        check::positive(path, "lr", self.lr)
    }
}

impl Default for PolicyConfig {
    fn default() -> Self {
        PolicyConfig {
            hidden: vec![256, 256],
            lr: 3e-4,
        }
    }
}

/// The actor loss `E[entropy + objective]`, a scalar, where the objective
/// is `−V` (`value: [B, 1]`, the critics' value of the actor's actions) or,
/// with a constraint head, the head's weighting of `β C(s, a) − V` (eq. 10).
/// `entropy_term` (`[B, 1]`) is SAC's `α log π`; TD3 has none.
pub fn actor_loss(
    entropy_term: Option<&Tensor>,
    value: &Tensor,
    head: Option<&ConstraintHead>,
    obs: &Tensor,
    action: &Tensor,
) -> Tensor {
    let objective = match head {
        Some(head) => head.weigh(head.cost_term(obs, action) - value),
        None => -value,
    };
    match entropy_term {
        Some(entropy) => (entropy + objective).mean(Kind::Float),
        None => objective.mean(Kind::Float),
    }
}
