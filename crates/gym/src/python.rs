//! The embedded interpreter: finding the project's Python packages, loading
//! the bridge's helpers, and turning Python exceptions into errors that say
//! what to do.
//!
//! pyo3 embeds the CPython it was built against (`PYO3_PYTHON` in
//! `.cargo/config.toml`: Debian's `/usr/bin/python3.11`). That interpreter's
//! `sys.path` does not include any venv, so the bridge adds the site-packages
//! of `.venv-gym/`, which `scripts/setup` makes from the same interpreter.

use std::cell::Cell;
use std::ffi::CString;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, PoisonError};

use aec_core::{Error, Result};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;

/// The folder `scripts/setup` installs the Python stack into.
pub const VENV_FOLDER: &str = ".venv-gym";
/// Overrides where the venv is looked for.
pub const VENV_VARIABLE: &str = "AEC_GYM_VENV";
/// Names the Python that env workers run, when `env.python` does not.
pub const PYTHON_VARIABLE: &str = "AEC_GYM_PYTHON";

/// Why this process must not embed the gym stack, when it must not.
static IN_PROCESS_FORBIDDEN: std::sync::OnceLock<String> = std::sync::OnceLock::new();

/// Marks this process as one whose interpreter is not the bridge's to
/// embed into (the `aec` Python package: its numpy 2 and the gym stack's
/// numpy 1.23 crash together), with the reason; `env.process: in_process`
/// is then an error before any env is made.
pub fn forbid_in_process(reason: &str) {
    let _ = IN_PROCESS_FORBIDDEN.set(reason.to_string());
}

/// The error of [`forbid_in_process`], if this process was marked.
pub fn forbid_in_process_here() -> Result<()> {
    match IN_PROCESS_FORBIDDEN.get() {
        Some(reason) => Err(Error::InvalidValue {
            key: "env.process".into(),
            message: format!(
                "is in_process, which embeds the gym stack's Python into this process, but {reason}; \
                 use `env.process: worker` (the default), which runs the env in a process of its own"
            ),
        }),
        None => Ok(()),
    }
}

/// The bridge's Python side, loaded into the embedded interpreter or run
/// as an env worker's program.
pub(crate) const SHIM: &str = include_str!("../python/aec_gym_shim.py");

/// The helpers module, loaded once per process. pyo3's cell detaches from
/// the interpreter while another thread initialises it; a plain `OnceLock`
/// would wait while holding the GIL that the initialising thread needs.
static SHIM_MODULE: PyOnceLock<std::result::Result<Py<PyModule>, String>> = PyOnceLock::new();

/// Serialises the bridge's Python work across threads; see [`exclusive`].
static BRIDGE_LOCK: Mutex<()> = Mutex::new(());

thread_local! {
    /// Whether this thread is inside [`exclusive`], so that nested calls
    /// (a test holding the interpreter while it steps an env) go straight in.
    static INSIDE_BRIDGE: Cell<bool> = const { Cell::new(false) };
}

/// Runs `f` attached to the interpreter, with no other thread of the process
/// inside the bridge.
///
/// The GIL alone is not enough: MuJoCo's bindings release it while they
/// compile a model and step it, and two threads making MuJoCo environments
/// at once crashed the process (mujoco 2.3.3, in `PyEval_AcquireThread`).
/// The lock is taken before the GIL, never while holding it, so a thread
/// waiting for the lock never holds the GIL that the lock's holder needs.
/// Calls nest: inside `f`, bridge calls of the same thread go straight in.
/// Threads gain nothing from running Python at once, so serialising costs
/// nothing but an uncontended lock per step.
pub fn exclusive<R>(f: impl for<'py> FnOnce(Python<'py>) -> R) -> R {
    if INSIDE_BRIDGE.get() {
        return Python::attach(f);
    }
    struct Leave;
    impl Drop for Leave {
        fn drop(&mut self) {
            INSIDE_BRIDGE.set(false);
        }
    }
    // A panic inside `f` poisons nothing that the lock guards: it guards no data.
    let _guard = BRIDGE_LOCK.lock().unwrap_or_else(PoisonError::into_inner);
    INSIDE_BRIDGE.set(true);
    let _leave = Leave;
    Python::attach(f)
}

/// A folder to look for the venv above, before the executable's: the
/// `aec` Python package sets its interpreter's `sys.prefix` (the venv it
/// is installed in), since its executable is the Python binary, which
/// lives wherever that Python was installed.
static SEARCH_START: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();

/// Sets [`SEARCH_START`]; the first call wins.
pub fn search_venv_above(dir: PathBuf) {
    let _ = SEARCH_START.set(dir);
}

/// The venv: `$AEC_GYM_VENV`, else the nearest `.venv-gym/` above the
/// folder set by [`search_venv_above`], the running executable or the
/// working directory.
pub fn find_venv() -> Option<PathBuf> {
    if let Some(dir) = std::env::var_os(VENV_VARIABLE) {
        return Some(PathBuf::from(dir));
    }
    let starts = [
        SEARCH_START.get().cloned(),
        std::env::current_exe()
            .ok()
            .and_then(|p| p.parent().map(Path::to_path_buf)),
        std::env::current_dir().ok(),
    ];
    starts.into_iter().flatten().find_map(|start| {
        start
            .ancestors()
            .map(|dir| dir.join(VENV_FOLDER))
            .find(|venv| venv.is_dir())
    })
}

/// The helpers module, initialising the interpreter's paths on first use.
pub fn shim(py: Python<'_>) -> Result<Bound<'_, PyModule>> {
    let loaded = SHIM_MODULE.get_or_init(py, || load_shim(py));
    match loaded {
        Ok(module) => Ok(module.bind(py).clone()),
        Err(message) => Err(Error::Env(message.clone())),
    }
}

fn load_shim(py: Python<'_>) -> std::result::Result<Py<PyModule>, String> {
    let setup_hint = "run `scripts/setup` from the repository root, which installs the \
                      pinned gymnasium, MuJoCo and Safety-Gymnasium into .venv-gym/";
    let venv = find_venv().ok_or_else(|| {
        format!("no Python environment for gymnasium: no {VENV_FOLDER}/ above the executable or the working directory, and {VENV_VARIABLE} is not set; {setup_hint}")
    })?;
    let version = py.version_info();
    if (version.major, version.minor) != (3, 11) {
        return Err(format!(
            "the embedded Python is {}.{}, but {} was made for 3.11; rebuild with PYO3_PYTHON=/usr/bin/python3.11",
            version.major,
            version.minor,
            venv.display()
        ));
    }
    let site_packages = venv.join("lib/python3.11/site-packages");
    if !site_packages.is_dir() {
        return Err(format!(
            "{} does not exist; {setup_hint}",
            site_packages.display()
        ));
    }
    let add = py.import("site").and_then(|site| {
        site.call_method1("addsitedir", (site_packages.to_string_lossy().as_ref(),))
    });
    if let Err(e) = add {
        return Err(format!(
            "adding {} to sys.path: {}",
            site_packages.display(),
            describe(py, &e)
        ));
    }
    let missing = |package: &str, e: &PyErr| {
        format!(
            "Python package `{package}` is missing or broken in {} ({}); {setup_hint}",
            venv.display(),
            exception_line(&describe(py, e))
        )
    };
    py.import("numpy").map_err(|e| missing("numpy", &e))?;
    let code = CString::new(SHIM).expect("the shim has no NUL byte");
    let module = PyModule::from_code(py, &code, c"aec_gym_shim.py", c"aec_gym_shim")
        .map_err(|e| format!("loading the bridge's helpers: {}", describe(py, &e)))?;
    // Before gymnasium's first import, which loads its plugins.
    module
        .call_method0("_quiet_notices")
        .map_err(|e| format!("loading the bridge's helpers: {}", describe(py, &e)))?;
    for package in ["gymnasium", "mujoco"] {
        py.import(package).map_err(|e| missing(package, &e))?;
    }
    Ok(module.unbind())
}

/// A Python exception with its traceback, as text.
pub fn describe(py: Python<'_>, error: &PyErr) -> String {
    let formatted = py
        .import("traceback")
        .and_then(|tb| {
            tb.call_method1(
                "format_exception",
                (error.get_type(py), error.value(py), error.traceback(py)),
            )
        })
        .and_then(|lines| {
            let text: Vec<String> = lines.extract()?;
            Ok(text.concat())
        });
    match formatted {
        Ok(text) => text.trim_end().to_string(),
        Err(_) => error.to_string(),
    }
}

fn exception_line(text: &str) -> &str {
    text.lines().last().unwrap_or(text)
}

/// An environment error from a Python exception: `context`, then the
/// exception and its traceback.
pub fn env_error(py: Python<'_>, context: &str, error: &PyErr) -> Error {
    Error::Env(format!("{context}: Python raised\n{}", describe(py, error)))
}
