//! An env in a worker process of its own (`env.process: worker`, the
//! default): a Python interpreter running the shim's `serve` loop, talking
//! to the trainer through two pipes in the [`protocol`](crate::protocol)
//! layouts, one request and one reply per call.
//!
//! Whatever the environment does (a segfault in MuJoCo, an exception, a
//! `kill -9`) ends the worker, never the trainer: the trainer reads the end
//! of the pipe, collects the exit status and reports it with the last
//! lines the worker wrote to stderr. The interpreter is any Python with
//! gymnasium (the gym venv of `scripts/setup` by default), whatever Python
//! (if any) the trainer itself runs in.

use std::collections::VecDeque;
use std::io::{BufRead, BufReader, Read, Write};
use std::os::unix::process::{CommandExt as _, ExitStatusExt as _};
use std::path::{Path, PathBuf};
use std::process::{Child, ChildStdin, ChildStdout, Command, ExitStatus, Stdio};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

use crate::protocol::Description;

/// How many of the worker's last stderr lines a report quotes.
const TAIL_LINES: usize = 12;

/// The interpreter a worker runs, and where that choice came from (for
/// error messages: `env.python`, `AEC_GYM_PYTHON`, or the gym venv).
#[derive(Clone, Debug, PartialEq)]
pub struct Interpreter {
    /// The `python` executable.
    pub path: PathBuf,
    /// Where it was named.
    pub origin: String,
}

/// Why a call to the worker failed.
#[derive(Debug)]
pub enum Failure {
    /// Python raised; its traceback as text. The worker lives on.
    Raised(String),
    /// The worker is gone: how it ended and its last stderr lines.
    Died(String),
}

/// A running worker.
#[derive(Debug)]
pub struct Worker {
    child: Child,
    requests: Option<ChildStdin>,
    replies: BufReader<ChildStdout>,
    stderr_tail: Arc<Mutex<VecDeque<String>>>,
    /// The request buffer, kept between calls.
    message: Vec<u8>,
}

impl Worker {
    /// Starts `interpreter` on the shim's loop and makes the env of
    /// `spec_json` in it.
    pub fn start(
        interpreter: &Interpreter,
        spec_json: &str,
        label: &str,
    ) -> aec_core::Result<(Self, Description)> {
        let program = format!("{}\nserve()\n", crate::python::SHIM);
        let mut command = Command::new(&interpreter.path);
        command
            .arg("-c")
            .arg(program)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            // Its own process group: a Ctrl-C or a grid's SIGTERM reaches the
            // trainer, which stops between steps and then closes the worker,
            // never the worker in the middle of a step.
            .process_group(0);
        let mut child = command.spawn().map_err(|e| {
            aec_core::Error::Env(format!(
                "{label}: {} `{}` cannot be started: {e}; {}",
                interpreter.origin,
                interpreter.path.display(),
                Self::hint()
            ))
        })?;
        let stderr_tail = Arc::new(Mutex::new(VecDeque::new()));
        let stderr = child.stderr.take().expect("piped");
        let tail = Arc::clone(&stderr_tail);
        std::thread::Builder::new()
            .name("gym-worker-stderr".into())
            .spawn(move || forward_stderr(stderr, &tail))
            .map_err(|e| aec_core::Error::Env(format!("{label}: a stderr thread: {e}")))?;
        let mut worker = Worker {
            requests: child.stdin.take(),
            replies: BufReader::new(child.stdout.take().expect("piped")),
            child,
            stderr_tail,
            message: Vec::new(),
        };
        let described = worker.call(b'M', spec_json.as_bytes()).map_err(|failure| {
            let what = match failure {
                Failure::Raised(text) => format!("Python raised\n{text}"),
                Failure::Died(how) => how,
            };
            aec_core::Error::Env(format!(
                "making {label} in a worker ({} `{}`): {what}{}",
                interpreter.origin,
                interpreter.path.display(),
                if what.contains("ModuleNotFoundError") {
                    format!("\n{}", Self::hint())
                } else {
                    String::new()
                }
            ))
        })?;
        let description = serde_json::from_slice(&described)
            .map_err(|e| aec_core::Error::Env(format!("{label}: reading its description: {e}")))?;
        Ok((worker, description))
    }

    fn hint() -> String {
        format!(
            "env.python (or {}) names a Python with gymnasium, numpy and MuJoCo; \
             `scripts/setup` makes one in .venv-gym/",
            crate::python::PYTHON_VARIABLE
        )
    }

    /// The worker's process id.
    pub fn pid(&self) -> u32 {
        self.child.id()
    }

    /// One request (`op`, `payload`) and its reply.
    pub fn call(&mut self, op: u8, payload: &[u8]) -> Result<Vec<u8>, Failure> {
        self.send(op, payload);
        self.receive()
    }

    /// Writes one request (`op`, `payload`) without waiting for its reply,
    /// so that several workers step at once; a pipe that is closed shows in
    /// [`Worker::receive`].
    pub fn send(&mut self, op: u8, payload: &[u8]) {
        self.message.clear();
        self.message.push(op);
        self.message
            .extend_from_slice(&(payload.len() as u32).to_le_bytes());
        self.message.extend_from_slice(payload);
        let sent = match self.requests.as_mut() {
            Some(pipe) => pipe.write_all(&self.message).and_then(|()| pipe.flush()),
            None => Err(std::io::ErrorKind::BrokenPipe.into()),
        };
        if sent.is_err() {
            self.requests = None;
        }
    }

    /// The reply to the request [`Worker::send`] wrote.
    pub fn receive(&mut self) -> Result<Vec<u8>, Failure> {
        let mut header = [0u8; 5];
        if self.requests.is_none() || self.replies.read_exact(&mut header).is_err() {
            return Err(Failure::Died(self.death()));
        }
        if !matches!(header[0], b'O' | b'E') {
            return Err(Failure::Died(format!(
                "it replied with an unknown status byte {:#04x}, so the pipe is out of step; {}",
                header[0],
                self.death()
            )));
        }
        let length = u32::from_le_bytes(header[1..5].try_into().expect("4 bytes")) as usize;
        let mut reply = vec![0u8; length];
        if self.replies.read_exact(&mut reply).is_err() {
            return Err(Failure::Died(self.death()));
        }
        if header[0] == b'O' {
            Ok(reply)
        } else {
            Err(Failure::Raised(
                String::from_utf8_lossy(&reply).into_owned(),
            ))
        }
    }

    /// How the worker ended, once its pipe has closed: its exit status (it
    /// is killed if it has not exited within a few seconds) and the last
    /// lines of its stderr.
    fn death(&mut self) -> String {
        self.requests = None;
        let status = wait_for(&mut self.child, Duration::from_secs(3));
        // The stderr thread reads until the pipe closes, just after exit.
        std::thread::sleep(Duration::from_millis(50));
        let tail = self
            .stderr_tail
            .lock()
            .unwrap_or_else(PoisonError::into_inner);
        let lines: Vec<&str> = tail.iter().map(String::as_str).collect();
        let said = if lines.is_empty() {
            "it wrote nothing to stderr".to_string()
        } else {
            format!("its last lines on stderr:\n  {}", lines.join("\n  "))
        };
        format!(
            "its worker process (pid {}) {}; {said}",
            self.child.id(),
            describe_status(status)
        )
    }
}

impl Drop for Worker {
    fn drop(&mut self) {
        // The end of its stdin ends the worker's loop.
        self.requests = None;
        if wait_for(&mut self.child, Duration::from_secs(2)).is_none() {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
        // Whatever the env started (a simulator's helper, a renderer) is in
        // the worker's process group, and ends with it.
        kill_group(&self.child);
    }
}

/// SIGKILL to every process left in the worker's process group (the worker
/// leads it: `process_group(0)`).
fn kill_group(child: &Child) {
    let group = nix::unistd::Pid::from_raw(child.id() as i32);
    let _ = nix::sys::signal::killpg(group, nix::sys::signal::Signal::SIGKILL);
}

/// The child's status once it exits, or `None` after `limit`, when it is
/// killed (and its status then returned).
fn wait_for(child: &mut Child, limit: Duration) -> Option<ExitStatus> {
    let started = Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(status)) => return Some(status),
            Ok(None) if started.elapsed() < limit => std::thread::sleep(Duration::from_millis(10)),
            Ok(None) => {
                kill_group(child);
                let _ = child.kill();
                return child.wait().ok();
            }
            Err(_) => return None,
        }
    }
}

/// `exited with status 1`, `was killed by signal 9 (SIGKILL)`.
pub fn describe_status(status: Option<ExitStatus>) -> String {
    let Some(status) = status else {
        return "ended, with a status that could not be read".into();
    };
    if let Some(code) = status.code() {
        return format!("exited with status {code}");
    }
    match status.signal() {
        Some(signal) => {
            let name = match signal {
                4 => " (SIGILL)",
                6 => " (SIGABRT)",
                7 => " (SIGBUS)",
                8 => " (SIGFPE)",
                9 => " (SIGKILL)",
                11 => " (SIGSEGV)",
                15 => " (SIGTERM)",
                _ => "",
            };
            format!("was killed by signal {signal}{name}")
        }
        None => format!("ended with {status}"),
    }
}

/// Copies the worker's stderr to this process's, line by line, keeping the
/// last [`TAIL_LINES`] for a report. It reads until the pipe closes, whatever
/// the bytes (C libraries write there too) and whether or not this
/// process's stderr can be written: a reader that stopped would leave the
/// worker's writes failing.
fn forward_stderr(stderr: impl Read, tail: &Mutex<VecDeque<String>>) {
    let mut reader = BufReader::new(stderr);
    let mut bytes = Vec::new();
    loop {
        bytes.clear();
        match reader.read_until(b'\n', &mut bytes) {
            Ok(0) | Err(_) => break,
            Ok(_) => {}
        }
        let line = String::from_utf8_lossy(&bytes)
            .trim_end_matches('\n')
            .to_string();
        let _ = writeln!(std::io::stderr(), "{line}");
        let mut tail = tail.lock().unwrap_or_else(PoisonError::into_inner);
        if tail.len() == TAIL_LINES {
            tail.pop_front();
        }
        tail.push_back(line);
    }
}

/// The interpreter for a worker: `configured` (`env.python`), else
/// `$AEC_GYM_PYTHON`, else the gym venv's `bin/python`.
pub fn interpreter(configured: Option<&Path>) -> aec_core::Result<Interpreter> {
    if let Some(path) = configured {
        return Ok(Interpreter {
            path: path.to_path_buf(),
            origin: "env.python".into(),
        });
    }
    if let Some(path) = std::env::var_os(crate::python::PYTHON_VARIABLE) {
        return Ok(Interpreter {
            path: PathBuf::from(path),
            origin: crate::python::PYTHON_VARIABLE.into(),
        });
    }
    let venv = crate::python::find_venv().ok_or_else(|| {
        aec_core::Error::Env(format!(
            "no Python for gymnasium's env workers: env.python is null, {} is not set, and there \
             is no {}/ above the executable or the working directory (nor {} set); run \
             `scripts/setup` from the repository root, which makes .venv-gym/",
            crate::python::PYTHON_VARIABLE,
            crate::python::VENV_FOLDER,
            crate::python::VENV_VARIABLE
        ))
    })?;
    Ok(Interpreter {
        path: venv.join("bin/python"),
        origin: format!("the gym venv's Python ({})", venv.display()),
    })
}
