//! What the velocity wrappers share: the speed a velocity cost measures.

use aec_core::{Needs, Readings, Result};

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
