//! The roles a plugin can fill, and the registries that follow the same
//! pattern (`env`, `agent`, the cost wrappers).

use std::fmt;

use serde::{Deserialize, Serialize};

/// The roles (and the two non-role registries) a plugin can fill.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub enum Role {
    CriticEnsemble,
    TargetReducer,
    MultiplierController,
    StartStateBuffer,
    Env,
    Agent,
    /// The gymnasium bridge's cost wrappers (`env.cost`).
    CostWrapper,
}

impl Role {
    /// Every role, in display order.
    pub const ALL: [Role; 7] = [
        Role::CriticEnsemble,
        Role::TargetReducer,
        Role::MultiplierController,
        Role::StartStateBuffer,
        Role::Env,
        Role::Agent,
        Role::CostWrapper,
    ];
}

impl fmt::Display for Role {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(self, f)
    }
}
