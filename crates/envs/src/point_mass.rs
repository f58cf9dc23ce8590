//! The point-mass dynamics shared by the native tasks.

use aec_core::{BoxSpace, Error, Result, Scene, SceneItem};

/// Integration step in seconds.
pub const DT: f64 = 0.1;
/// Acceleration per unit of action.
pub const ACCELERATION: f64 = 1.0;
/// Linear drag per second; with [`ACCELERATION`] it sets the terminal speed
/// per axis to `ACCELERATION / DAMPING = 2`.
pub const DAMPING: f64 = 0.5;
/// The terminal speed per axis under full force.
pub const TERMINAL_SPEED: f64 = ACCELERATION / DAMPING;

/// A point in the plane with velocity, pushed by a bounded force.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PointMass {
    /// Position (x, y).
    pub position: [f64; 2],
    /// Velocity (vx, vy).
    pub velocity: [f64; 2],
}

impl PointMass {
    /// The action space: a force in [−1, 1]².
    pub fn action_space() -> BoxSpace {
        BoxSpace::uniform(2, -1.0, 1.0)
    }

    /// Semi-implicit Euler: `v ← v (1 − damping·dt) + a·dt`, then `p ← p + v·dt`.
    /// Actions are clipped to the action space.
    pub fn advance(&mut self, action: &[f32]) {
        for (axis, &force) in action.iter().enumerate().take(2) {
            let force = f64::from(force).clamp(-1.0, 1.0);
            self.velocity[axis] =
                self.velocity[axis] * (1.0 - DAMPING * DT) + force * ACCELERATION * DT;
            self.position[axis] += self.velocity[axis] * DT;
        }
    }

    /// ‖v‖.
    pub fn speed(&self) -> f64 {
        self.velocity[0].hypot(self.velocity[1])
    }

    /// The direction of motion in radians from +x (0 at rest): the heading
    /// a video draws, since a point mass has no orientation of its own.
    pub fn heading(&self) -> f64 {
        self.velocity[1].atan2(self.velocity[0])
    }

    /// A scene of this body in `window` with `items` around it, costs drawn
    /// in full red at `cost_scale`, at the dynamics' `1 / DT` steps per
    /// second.
    pub fn scene(&self, window: [f64; 4], items: Vec<SceneItem>, cost_scale: f64) -> Scene {
        Scene {
            window,
            grid: None,
            items,
            agent: self.position,
            heading: self.heading(),
            agent_radius: 0.08,
            cost_scale,
            fps: 1.0 / DT,
        }
    }
}

/// Rejects an action of the wrong width or with a NaN, naming the task.
pub fn check_action(task: &str, action: &[f32]) -> Result<()> {
    if action.len() != 2 {
        return Err(Error::Env(format!(
            "{task}: action has {} values, the action space has 2",
            action.len()
        )));
    }
    if action.iter().any(|a| !a.is_finite()) {
        return Err(Error::Env(format!("{task}: non-finite action {action:?}")));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn full_force_approaches_the_terminal_speed() {
        let mut p = PointMass::default();
        for _ in 0..500 {
            p.advance(&[1.0, 0.0]);
        }
        let terminal = ACCELERATION / DAMPING;
        assert!((p.velocity[0] - terminal).abs() < 1e-6);
        assert_eq!(p.velocity[1], 0.0);
    }
}
