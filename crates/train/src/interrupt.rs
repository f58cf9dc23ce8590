//! Ctrl-C, SIGTERM and SIGQUIT as a clean stop: the first signal asks the
//! run to write a checkpoint and return [`crate::Outcome::Stopped`]; a
//! second ends the process at once.

use std::sync::atomic::AtomicBool;
use std::sync::{Arc, OnceLock};

/// The exit status after a second interrupt, as shells report SIGINT.
pub const EXIT_ON_SECOND_SIGNAL: i32 = 130;

/// A flag that the first SIGINT, SIGTERM or SIGQUIT sets; give it to
/// [`crate::TrainOptions::stop`] and the run writes a checkpoint and stops
/// after the current step, so `aec resume` continues it. A second signal
/// ends the process at once, from the signal handler and without running
/// exit handlers (libtorch's would race the training thread): checkpoints
/// are written atomically, so the newest complete one survives. The
/// handlers are installed once per process; later calls return the same
/// flag.
pub fn stop_on_signals() -> Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        for &signal in signal_hook::consts::TERM_SIGNALS {
            // The shutdown hook first: it sees the flag as it was before
            // this signal set it, so only a second signal ends the process.
            let installed = signal_hook::flag::register_conditional_shutdown(
                signal,
                EXIT_ON_SECOND_SIGNAL,
                Arc::clone(&flag),
            )
            .and_then(|_| signal_hook::flag::register(signal, Arc::clone(&flag)));
            if let Err(e) = installed {
                eprintln!("warning: signal {signal} will not write a checkpoint: {e}");
            }
        }
        flag
    })
    .clone()
}
