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
//!
//! [`saute`] (`type: saute`) wraps any task with a cost limit in Sauté RL's
//! state augmentation.
#![warn(missing_docs)]

pub mod point_circle;
pub mod point_goal;
pub mod point_mass;
pub mod point_run;
pub mod saute;

pub use point_circle::{circle_reward, PointCircle, PointCircleConfig};
pub use point_goal::{PointGoal, PointGoalConfig};
pub use point_run::{PointRun, PointRunConfig};
pub use saute::{Saute, SauteConfig};

/// Call from a binary to make sure the linker keeps this crate's env
/// registrations.
pub fn link() {}

#[cfg(test)]
mod tests {
    use aec_core::EnvConfig;

    /// An environment restored from a mid-episode snapshot continues
    /// exactly as the original, across resets that draw from its generator.
    #[test]
    fn every_native_task_continues_identically_after_a_state_round_trip() {
        let configs: Vec<Box<dyn EnvConfig>> = vec![
            Box::new(crate::PointRunConfig::default()),
            Box::new(crate::PointCircleConfig::default()),
            Box::new(crate::PointGoalConfig::default()),
        ];
        for config in configs {
            let mut original = config.build(&aec_core::BuildContext::default()).unwrap();
            original.reset(Some(7)).unwrap();
            let actions = |t: usize| vec![((t as f32) * 0.37).sin(), ((t as f32) * 0.11).cos()];
            for t in 0..30 {
                original.step(&actions(t)).unwrap();
            }
            let snapshot = original
                .save_state()
                .expect("native tasks save their state");
            let mut restored = config.build(&aec_core::BuildContext::default()).unwrap();
            restored.reset(Some(99)).unwrap();
            restored.load_state(&snapshot).unwrap();
            for t in 30..3000 {
                let (a, b) = (
                    original.step(&actions(t)).unwrap(),
                    restored.step(&actions(t)).unwrap(),
                );
                assert_eq!(a, b, "{config:?} at step {t}");
                if a.terminated || a.truncated {
                    assert_eq!(original.reset(None).unwrap(), restored.reset(None).unwrap());
                }
            }
            let err = restored.load_state(&serde_json::json!({})).unwrap_err();
            assert!(err.to_string().contains("lacks `body`"), "{err}");
        }
    }
}
