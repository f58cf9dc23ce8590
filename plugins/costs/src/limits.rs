//! What the wrappers share: how a `limit` is read, and the speed a velocity
//! cost measures.

use aec_core::{check, CostLimit, LimitKind, Needs, Readings, Result};

const X_VELOCITY: &str = "x_velocity";
const Y_VELOCITY: &str = "y_velocity";

/// The speed a velocity cost measures: |vx|, or the planar norm when the
/// robot reports `y_velocity` (Ant, Humanoid, Swimmer in gymnasium's v4).
pub(crate) fn speed(readings: &Readings) -> Result<f64> {
    let vx = readings.info(X_VELOCITY)?;
    Ok(match readings.info.get(Y_VELOCITY) {
        Some(vy) => vx.hypot(*vy),
        None => vx.abs(),
    })
}

pub(crate) fn velocity_needs() -> Needs {
    Needs {
        info_keys: vec![X_VELOCITY.into()],
        optional_info_keys: vec![Y_VELOCITY.into()],
        position: false,
    }
}

/// A `limit` that may be a bare number, then a bound on the discounted cost
/// return (the velocity and circle tasks' convention).
pub(crate) fn discounted_unless_stated<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> std::result::Result<CostLimit, D::Error> {
    CostLimit::deserialize_or_number(deserializer, LimitKind::Discounted)
}

/// A `limit` that may be a bare number, then a budget per episode
/// (Safety-Gymnasium's convention).
pub(crate) fn per_episode_unless_stated<'de, D: serde::Deserializer<'de>>(
    deserializer: D,
) -> std::result::Result<CostLimit, D::Error> {
    CostLimit::deserialize_or_number(deserializer, LimitKind::PerEpisode)
}

pub(crate) fn check_limit(path: &str, limit: &CostLimit) -> Result<()> {
    check::non_negative(&check::join(path, "limit"), "limit", limit.limit)
}
