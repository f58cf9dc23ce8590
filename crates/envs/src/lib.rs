//! Native constrained tasks on a 2-D point mass, seeded and deterministic.
//!
//! | `type` | reward | cost | default limit |
//! |---|---|---|---|
//! | `point_run` | velocity along x − 0.5‖a‖² | speed ‖v‖ | 10, discounted, 1000 steps |
//! | `point_circle` | (−y·vx + x·vy)/(1 + \|‖p‖ − r\|) | 1{\|x\| > x_lim} | 50 per 500-step episode |
//! | `point_goal` | progress to the goal, +1 on reaching it | 1 inside a hazard | 25 per 1000-step episode |
//!
//! All three share [`point_mass::PointMass`]: action = force in [−1, 1]²,
//! linear damping, `dt = 0.1`, terminal speed 2 per axis.

pub mod point_circle;
pub mod point_goal;
pub mod point_mass;
pub mod point_run;

pub use point_circle::{PointCircle, PointCircleConfig};
pub use point_goal::{PointGoal, PointGoalConfig};
pub use point_run::{PointRun, PointRunConfig};

/// Call from a binary to make sure the linker keeps this crate's env
/// registrations.
pub fn link() {}
