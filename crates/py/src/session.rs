//! A run from Python: the work goes to a thread of its own, which needs no
//! GIL, while the calling thread waits with the GIL released and looks for
//! signals between waits.
//!
//! Python runs signal handlers only on its main thread, between bytecodes,
//! so a run that blocked the calling thread would never see Ctrl-C. The
//! calling thread instead wakes every [`POLL`] to run
//! `PyErr_CheckSignals`: when the handler raises (`KeyboardInterrupt` for
//! SIGINT), the run is asked to stop, writes its checkpoint at the end of
//! the step, and the exception is raised once the run has returned.
//! Python's own handler decides, so Jupyter's interrupt button and a
//! handler the user installed act as they would on Python code.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::Duration;

use aec_train::{EvaluationObserver, Outcome, TrainOptions, Verdict};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict};

use crate::errors::raise;

/// How often the waiting thread looks for signals.
const POLL: Duration = Duration::from_millis(20);

/// The Python side of a run: its callback and whether to show progress.
pub(crate) struct Work {
    callback: Option<Py<PyAny>>,
    quiet: bool,
}

impl Work {
    pub(crate) fn new(callback: Option<Py<PyAny>>, quiet: bool) -> Self {
        Work { callback, quiet }
    }
}

/// Makes the [`TrainOptions`] of the run, once its folder is known.
pub(crate) struct OptionsMaker {
    stop: Arc<AtomicBool>,
    observer: Option<EvaluationObserver>,
    quiet: bool,
}

impl OptionsMaker {
    pub(crate) fn for_dir(&self, run_dir: &Path) -> TrainOptions {
        TrainOptions {
            run_dir: run_dir.to_path_buf(),
            progress: !self.quiet,
            stop: Some(self.stop.clone()),
            pause_at: None,
            observer: self.observer.clone(),
            profile: None,
            tracking: aec_train::TrackingDefaults::default(),
        }
    }
}

/// Runs `job` on a thread of its own; returns the run folder and the
/// outcome as `aec train` prints it, or raises what the run, the callback
/// or a signal handler raised.
pub(crate) fn run<F>(py: Python<'_>, work: Work, job: F) -> PyResult<(String, String)>
where
    F: FnOnce(OptionsMaker) -> anyhow::Result<(PathBuf, Outcome)> + Send + 'static,
{
    let stop = Arc::new(AtomicBool::new(false));
    let callback_error: Arc<Mutex<Option<PyErr>>> = Arc::default();
    let observer = work
        .callback
        .map(|callback| observer(callback, callback_error.clone()));
    let maker = OptionsMaker {
        stop: stop.clone(),
        observer,
        quiet: work.quiet,
    };
    let worker = std::thread::Builder::new()
        .name("aec-run".into())
        .spawn(move || job(maker))
        .map_err(|e| {
            pyo3::exceptions::PyRuntimeError::new_err(format!("starting the run's thread: {e}"))
        })?;

    let mut interrupt: Option<PyErr> = None;
    loop {
        let finished = py.detach(|| {
            std::thread::sleep(POLL);
            worker.is_finished()
        });
        if finished {
            break;
        }
        if interrupt.is_none() {
            if let Err(e) = py.check_signals() {
                stop.store(true, Ordering::SeqCst);
                interrupt = Some(e);
            }
        }
    }
    let result = match worker.join() {
        Ok(result) => result,
        Err(panic) => {
            let what = panic
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| panic.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic".into());
            return Err(pyo3::exceptions::PyRuntimeError::new_err(format!(
                "the run panicked: {what}"
            )));
        }
    };
    let (run_dir, outcome) = result.map_err(|e| raise(py, &e, None))?;
    let raised = interrupt.or_else(|| {
        callback_error
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .take()
    });
    if let Some(e) = raised {
        let note = match &outcome {
            Outcome::Stopped { step, checkpoint } => format!(
                "the run stopped at step {step} with checkpoint {}; aec.resume({:?}) continues it",
                checkpoint.display(),
                run_dir.display().to_string()
            ),
            Outcome::Finished(_) => format!("the run in {} had finished", run_dir.display()),
        };
        // PEP 678 notes print under the traceback; a failure to add one
        // must not hide the exception.
        let _ = e.value(py).call_method1("add_note", (note,));
        return Err(e);
    }
    let outcome = aec_lab::run::outcome_json(&outcome);
    Ok((run_dir.display().to_string(), outcome.to_string()))
}

/// Calls `callback(step, metrics)` at each evaluation row; `False` stops
/// the run, and so does an exception, which is kept to be raised when the
/// run has written its checkpoint.
fn observer(callback: Py<PyAny>, error: Arc<Mutex<Option<PyErr>>>) -> EvaluationObserver {
    EvaluationObserver::new(move |step, row: &HashMap<String, f64>| {
        Python::attach(|py| {
            let metrics = PyDict::new(py);
            let mut names: Vec<&String> = row.keys().collect();
            names.sort();
            let answer = names
                .into_iter()
                .try_for_each(|name| metrics.set_item(name, row[name]))
                .and_then(|()| callback.call1(py, (step, metrics)));
            match answer {
                Ok(value) if value.bind(py).is(PyBool::new(py, false)) => Verdict::Stop,
                Ok(_) => Verdict::Continue,
                Err(e) => {
                    *error.lock().unwrap_or_else(PoisonError::into_inner) = Some(e);
                    Verdict::Stop
                }
            }
        })
    })
}
