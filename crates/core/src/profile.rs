//! Where a training step's time goes, phase by phase, when asked.
//!
//! The training loop and the agents' updates mark the end of each phase
//! (`env`, `replay sample`, `update: critic`, …) with [`lap`]. Nothing is
//! recorded unless this thread is [`recording`]; then each lap adds the time
//! since the previous lap (or since [`start_step`]) to its phase. A lap that
//! is not recorded costs one thread-local check, so the marks stay in the
//! code that runs every step. libtorch runs CPU ops synchronously, so wall
//! time between marks is the phase's time.
//!
//! `aec bench` profiles a preset's steps with it.

use std::cell::RefCell;
use std::time::{Duration, Instant};

/// Time per phase, in the order the phases first ended.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StepProfile {
    /// `(phase, total time)`.
    pub phases: Vec<(&'static str, Duration)>,
    /// Steps recorded.
    pub steps: u64,
}

impl StepProfile {
    /// All recorded time.
    pub fn total(&self) -> Duration {
        self.phases.iter().map(|(_, d)| *d).sum()
    }

    /// Adds `elapsed` to `phase`.
    fn add(&mut self, phase: &'static str, elapsed: Duration) {
        match self.phases.iter_mut().find(|(name, _)| *name == phase) {
            Some((_, total)) => *total += elapsed,
            None => self.phases.push((phase, elapsed)),
        }
    }
}

struct Recorder {
    profile: StepProfile,
    last: Instant,
}

thread_local! {
    static RECORDER: RefCell<Option<Recorder>> = const { RefCell::new(None) };
}

/// Starts recording on this thread, from an empty profile.
pub fn start_recording() {
    RECORDER.with(|r| {
        *r.borrow_mut() = Some(Recorder {
            profile: StepProfile::default(),
            last: Instant::now(),
        })
    });
}

/// Stops recording on this thread and returns what was recorded.
pub fn stop_recording() -> StepProfile {
    RECORDER
        .with(|r| r.borrow_mut().take())
        .map(|r| r.profile)
        .unwrap_or_default()
}

/// Whether this thread records.
pub fn recording() -> bool {
    RECORDER.with(|r| r.borrow().is_some())
}

/// Begins a step: counts it, and times the next phase from now.
pub fn start_step() {
    RECORDER.with(|r| {
        if let Some(r) = r.borrow_mut().as_mut() {
            r.profile.steps += 1;
            r.last = Instant::now();
        }
    });
}

/// Ends `phase`: adds the time since the previous mark to it.
pub fn lap(phase: &'static str) {
    RECORDER.with(|r| {
        if let Some(r) = r.borrow_mut().as_mut() {
            let now = Instant::now();
            r.profile.add(phase, now - r.last);
            r.last = now;
        }
    });
}

/// Restarts the clock without charging any phase: for time that belongs to
/// none (a step that is not profiled).
pub fn skip() {
    RECORDER.with(|r| {
        if let Some(r) = r.borrow_mut().as_mut() {
            r.last = Instant::now();
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    fn busy(ms: u64) {
        let until = Instant::now() + Duration::from_millis(ms);
        while Instant::now() < until {}
    }

    #[test]
    fn laps_charge_the_time_since_the_previous_mark() {
        let started = Instant::now();
        start_recording();
        for _ in 0..3 {
            start_step();
            busy(2);
            lap("a");
            busy(6);
            lap("b");
            busy(4);
            skip();
            lap("a");
        }
        let profile = stop_recording();
        let wall = started.elapsed();
        assert_eq!(profile.steps, 3);
        let names: Vec<_> = profile.phases.iter().map(|(n, _)| *n).collect();
        assert_eq!(names, ["a", "b"]);
        let (a, b) = (profile.phases[0].1, profile.phases[1].1);
        // a: at least 3 × 2 ms, b: at least 3 × 6 ms, and the skipped
        // 3 × 4 ms is charged to nothing.
        assert!(a >= Duration::from_millis(6), "{a:?}");
        assert!(b >= Duration::from_millis(18), "{b:?}");
        assert_eq!(profile.total(), a + b);
        assert!(profile.total() + Duration::from_millis(12) <= wall);
        assert!(!recording());
    }

    #[test]
    fn nothing_is_recorded_unless_asked() {
        assert!(!recording());
        lap("a");
        start_step();
        assert_eq!(stop_recording(), StepProfile::default());
    }
}
