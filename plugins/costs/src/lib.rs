//! The cost wrappers of the paper's tasks, each a registered `env.cost`
//! plugin (role `CostWrapper`). They turn a robot's step (reward, info
//! entries, root position) into a CMDP step, and know nothing of Python:
//! the gymnasium bridge reads what they ask for ([`Needs`]) and hands it
//! over as [`Readings`].
//!
//! | `type` | cost per step | reward | default limit |
//! |---|---|---|---|
//! | `velocity` | `\|vx\|`, or `‖(vx, vy)‖` for robots that report `y_velocity` (FOCOPS) | the env's | discounted, per task |
//! | `velocity_indicator` | `1{speed > v_max}` (Safety-Gymnasium's velocity tasks) | the env's | 25 per episode |
//! | `circle` | `1{\|x\| > x_limit}` | `(−y·vx + x·vy)/(1 + \|‖p‖ − r\|)` | 50, discounted |
//! | `info` | `info[key]` | the env's | 25 per episode |
//! | `none` | 0 | the env's | none: an unconstrained task |
//!
//! [`Needs`]: aec_core::Needs
//! [`Readings`]: aec_core::Readings
#![warn(missing_docs)]

pub mod circle;
pub mod info;
pub mod none;
pub mod velocity;
pub mod velocity_indicator;

mod limits;

pub use aec_envs::circle_reward;
pub use circle::{Circle, CircleConfig};
pub use info::{Info, InfoConfig};
pub use none::{NoCost, NoCostConfig};
pub use velocity::{Velocity, VelocityConfig};
pub use velocity_indicator::{VelocityIndicator, VelocityIndicatorConfig};

/// Call from a binary to make sure the linker keeps this crate's plugin
/// registrations.
pub fn link() {}

#[cfg(test)]
mod tests {
    #[test]
    fn every_wrapper_is_registered_with_a_round_tripping_default() {
        for name in ["velocity", "velocity_indicator", "circle", "info", "none"] {
            aec_core::registry::check_default_round_trip(aec_core::Role::CostWrapper, name)
                .unwrap();
        }
    }
}
