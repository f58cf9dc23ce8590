//! Support for the workspace's integration tests.
//!
//! A test binary runs its tests on threads of one process. Tests that train
//! with libtorch, or drive the one embedded Python interpreter, cannot share
//! a process and stay reproducible: libtorch's generator is global, and the
//! bridge's interpreter lock serialises every environment step. Such tests
//! used to take a lock, so that a binary's learning tests ran one after
//! another and one core idled. [`own_process!`] runs a test's body in a
//! child process of the same test binary instead, so that the harness's
//! threads (one per core) run as many of them at once, each with a process
//! of its own.
#![warn(missing_docs)]

use std::process::Command;

/// Set in a child process to the name of the one test it runs.
const CHILD_RUNS: &str = "AEC_TEST_OWN_PROCESS";

/// Runs `body` in a child process of this test binary that runs only the test
/// named `test` (its path without the crate, as `cargo test` lists it), and
/// fails when the child fails or ran no test. In that child, runs `body`.
///
/// The child's output is printed through the harness, so that a failing
/// test shows it and a passing one keeps quiet (unless `--nocapture`).
pub fn in_own_process(test: &str, body: impl FnOnce()) {
    if std::env::var(CHILD_RUNS).as_deref() == Ok(test) {
        body();
        return;
    }
    let binary = std::env::current_exe().expect("the test binary's path");
    let output = Command::new(&binary)
        .args([test, "--exact", "--include-ignored", "--nocapture"])
        .args(["--test-threads", "1"])
        .env(CHILD_RUNS, test)
        .output()
        .unwrap_or_else(|e| panic!("cannot start {} for {test}: {e}", binary.display()));
    let stdout = String::from_utf8_lossy(&output.stdout);
    print!("{stdout}");
    eprint!("{}", String::from_utf8_lossy(&output.stderr));
    assert!(
        output.status.success(),
        "{test} failed in its own process ({}); its output is above",
        output.status
    );
    // A name that matches no test would pass silently: the child must have
    // run exactly this one.
    assert!(
        stdout.contains("test result: ok. 1 passed"),
        "the child process for {test} did not run it (is the name right?); its output is above"
    );
}

/// Defines a `#[test]` whose body runs in a process of its own (see
/// [`in_own_process`]); attributes such as `#[ignore]` and doc comments go
/// before the `fn`.
///
/// ```ignore
/// aec_testing::own_process! {
///     /// AECSAC keeps point_run's limit.
///     fn aecsac_keeps_point_runs_limit() {
///         keeps_the_limit(&POINT_RUN, "aecsac", 0);
///     }
/// }
/// ```
#[macro_export]
macro_rules! own_process {
    ($(#[$attribute:meta])* fn $name:ident() $body:block $($rest:tt)*) => {
        $(#[$attribute])*
        #[test]
        fn $name() {
            $crate::in_own_process(&$crate::test_name(module_path!(), stringify!($name)), || $body);
        }
        $crate::own_process! { $($rest)* }
    };
    () => {};
}

/// The name the test harness gives the test fn `function` of module
/// `module_path` (`module_path!()`, which starts with the crate's name).
pub fn test_name(module_path: &str, function: &str) -> String {
    match module_path.split_once("::") {
        Some((_crate, module)) => format!("{module}::{function}"),
        None => function.to_string(),
    }
}

/// The preset of `algorithm` for the native task `task`
/// (`examples/configs/<task>/<algorithm>.yaml` of this checkout).
pub fn task_preset(task: &str, algorithm: &str) -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/configs")
        .join(task)
        .join(format!("{algorithm}.yaml"))
}

/// The `point_run` preset of `algorithm`.
pub fn preset(algorithm: &str) -> std::path::PathBuf {
    task_preset("point_run", algorithm)
}

/// libtorch's generator is global, and the tests of a binary may run in
/// parallel threads (`cargo test`): a test that seeds it and draws networks
/// (every `aec_train::train` does) holds this lock, so that one run's seed
/// and its draws are not interleaved with another's and each run is the
/// same on every try. Under nextest every test has a process of its own,
/// and the lock never waits.
static TORCH_GENERATOR: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Takes [`TORCH_GENERATOR`]; a test that panicked while holding it does not
/// poison it for the others.
pub fn torch_generator() -> std::sync::MutexGuard<'static, ()> {
    TORCH_GENERATOR
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn test_names_drop_the_crate() {
        assert_eq!(test_name("resume", "observer"), "observer");
        assert_eq!(test_name("resume::cases", "observer"), "cases::observer");
    }

    own_process! {
        /// The body runs in a child whose environment names this test,
        /// and the parent is not that child.
        fn a_body_runs_in_a_child_process() {
            assert_eq!(
                std::env::var(CHILD_RUNS).as_deref(),
                Ok("tests::a_body_runs_in_a_child_process")
            );
        }
    }

    #[test]
    fn a_failing_body_fails_the_parent() {
        if std::env::var(CHILD_RUNS).is_ok() {
            return;
        }
        let failed = std::panic::catch_unwind(|| {
            in_own_process("tests::fails_when_run_in_a_child", || unreachable!())
        });
        assert!(failed.is_err());
    }

    #[test]
    fn a_name_that_matches_no_test_fails() {
        if std::env::var(CHILD_RUNS).is_ok() {
            return;
        }
        let failed =
            std::panic::catch_unwind(|| in_own_process("tests::no_such_test", || unreachable!()));
        assert!(failed.is_err());
    }

    #[test]
    fn fails_when_run_in_a_child() {
        if std::env::var(CHILD_RUNS).as_deref() == Ok("tests::fails_when_run_in_a_child") {
            panic!("fails in its child, as a_failing_body_fails_the_parent expects");
        }
    }
}
