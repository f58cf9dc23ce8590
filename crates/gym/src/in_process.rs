//! The env in the interpreter this process embeds (`env.process:
//! in_process`): each call holds the GIL once and hands bytes of the
//! [`protocol`](crate::protocol) layouts across.
//!
//! A crash of the environment is a crash of this process, and its Python
//! is the one pyo3 was built against: use it only where the toolkit's own
//! binaries train, never from the `aec` Python package (see
//! [`crate::python::forbid_in_process`]).

use aec_core::Result;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyTuple};

use crate::protocol::Description;
use crate::python::{describe, env_error, shim};
use crate::worker::Failure;

/// A `Stepper` object of the shim, in this process's interpreter.
#[derive(Debug)]
pub struct InProcess {
    stepper: Py<PyAny>,
}

impl InProcess {
    /// Makes the env from the spec's JSON and describes it.
    pub fn make(spec_json: &str, label: &str) -> Result<(Self, Description)> {
        crate::python::forbid_in_process_here()?;
        crate::python::exclusive(|py| {
            let stepper = shim(py)?
                .getattr("Stepper")
                .and_then(|class| class.call1((spec_json,)))
                .map_err(|e| env_error(py, &format!("making {label}"), &e))?;
            let described: String = stepper
                .call_method0("describe")
                .and_then(|d| d.extract())
                .map_err(|e| env_error(py, &format!("{label}: reading its spaces"), &e))?;
            let description = serde_json::from_str(&described).map_err(|e| {
                aec_core::Error::Env(format!("{label}: reading its description: {e}"))
            })?;
            Ok((
                InProcess {
                    stepper: stepper.unbind(),
                },
                description,
            ))
        })
    }

    /// The Python environment object (`Stepper.env`), for tests that step a
    /// twin beside it.
    pub fn py_env(&self) -> Py<PyAny> {
        crate::python::exclusive(|py| {
            self.stepper
                .bind(py)
                .getattr("env")
                .expect("a Stepper has an env")
                .unbind()
        })
    }

    /// Calls the Stepper's `method`; a Python exception comes back as its
    /// traceback, as a worker's would.
    fn call(
        &self,
        method: &str,
        args: impl for<'py> FnOnce(Python<'py>) -> PyResult<Bound<'py, PyTuple>>,
    ) -> Result<Vec<u8>, Failure> {
        crate::python::exclusive(|py| {
            let result = args(py)
                .and_then(|args| self.stepper.bind(py).call_method1(method, args))
                .map_err(|e| Failure::Raised(describe(py, &e)))?;
            let bytes = result
                .cast::<PyBytes>()
                .map_err(|_| Failure::Raised(format!("Stepper.{method} did not give bytes")))?;
            Ok(bytes.as_bytes().to_vec())
        })
    }

    /// A reset reply.
    pub fn reset(&self, seed: Option<u64>, place: Option<[f64; 2]>) -> Result<Vec<u8>, Failure> {
        self.call("reset", |py| {
            PyTuple::new(
                py,
                [
                    seed.into_pyobject(py)?.into_any(),
                    place.into_pyobject(py)?.into_any(),
                ],
            )
        })
    }

    /// A step reply for the action's bytes (`f32`, little-endian).
    pub fn step(&self, action: &[u8]) -> Result<Vec<u8>, Failure> {
        self.call("step", |py| PyTuple::new(py, [PyBytes::new(py, action)]))
    }

    /// A render reply.
    pub fn render(&self) -> Result<Vec<u8>, Failure> {
        self.call("render", |py| Ok(PyTuple::empty(py)))
    }
}
