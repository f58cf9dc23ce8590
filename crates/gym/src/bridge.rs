//! A gymnasium environment behind the toolkit's [`Env`] trait.
//!
//! Each `step` holds the GIL once: it builds the action array from the
//! action's bytes (`numpy.frombuffer`), calls `env.step`, copies the
//! observation out through the buffer protocol, and reads what the cost
//! wrapper asked for (a few `info` entries, `qpos[0:2]`).

use std::collections::BTreeMap;

use aec_core::{BoxSpace, CostLimit, CostWrapper, Env, Error, Needs, Readings, Result, Step};
use pyo3::buffer::PyBuffer;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyTuple};
use rand::{Rng as _, SeedableRng};

use crate::python::{env_error, shim};

/// Where the cost comes from.
#[derive(Debug)]
pub enum CostSource {
    /// A cost wrapper over a plain gymnasium environment.
    Wrapper(Box<dyn CostWrapper>),
    /// Safety-Gymnasium's own cost, the third of its six step values.
    SafetyGymnasium(CostLimit),
}

/// What to make: `gymnasium.make` or `safety_gymnasium.make` arguments.
#[derive(Clone, Debug)]
pub struct MakeSpec {
    /// `gymnasium` or `safety_gymnasium`.
    pub kind: &'static str,
    /// The environment id (`Hopper-v4`).
    pub id: String,
    /// Keyword arguments of `make`, as JSON.
    pub kwargs_json: String,
    /// The time limit, if the task sets one.
    pub max_episode_steps: Option<usize>,
    /// Python modules to import first (they register custom ids).
    pub imports: Vec<String>,
    /// Make it with `render_mode="rgb_array"`, for videos.
    pub render: bool,
}

impl MakeSpec {
    /// The plain Python environment, with no cost and no conversion: what
    /// the bridge wraps, and what tests compare the bridge against.
    pub fn make_python<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let shim =
            shim(py).map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
        shim.call_method1(
            "make",
            (
                self.kind,
                self.id.as_str(),
                self.kwargs_json.as_str(),
                self.max_episode_steps,
                self.imports.clone(),
                self.render,
            ),
        )
    }
}

/// A Python environment with a cost.
#[derive(Debug)]
pub struct PyEnv {
    label: String,
    env: Py<PyAny>,
    /// `numpy.frombuffer` and the `float32` dtype, looked up once.
    frombuffer: Py<PyAny>,
    float32: Py<PyAny>,
    /// `numpy.ascontiguousarray`, for observations that are not float64.
    as_float64: Py<PyAny>,
    observation_space: BoxSpace,
    action_space: BoxSpace,
    max_episode_steps: Option<usize>,
    cost: CostSource,
    needs: Needs,
    dt: f64,
    /// `qpos[0:2]` after the last step or reset, when the wrapper reads it.
    position: Option<[f64; 2]>,
    /// Draws for the wrapper's start positions; reseeded by seeded resets.
    start_rng: aec_core::rng::Rng,
    /// The env's `cost` block, when it states a limit (a wrapper's own
    /// default otherwise).
    limit: Option<CostLimit>,
    /// Made to render RGB frames.
    renders: bool,
}

impl PyEnv {
    /// The same environment with the limit the env's `cost` block states.
    pub fn with_limit(mut self, limit: Option<CostLimit>) -> Self {
        self.limit = limit;
        self
    }

    /// Makes the environment and reads its spaces; non-Box spaces and
    /// unbounded actions are errors naming the space.
    pub fn make(spec: &MakeSpec, cost: CostSource) -> Result<Self> {
        crate::python::exclusive(|py| {
            let shim = shim(py)?;
            let label = format!("{} `{}`", spec.kind, spec.id);
            let env = spec
                .make_python(py)
                .map_err(|e| env_error(py, &format!("making {label}"), &e))?;
            let space = |name: &str| -> Result<BoxSpace> {
                let described = env
                    .getattr(name)
                    .and_then(|s| shim.call_method1("describe_box", (s,)))
                    .map_err(|e| {
                        Error::Env(format!(
                            "{label}: its {name} is not supported: only continuous Box spaces are ({})",
                            e.value(py)
                        ))
                    })?;
                let (shape, low, high): (Vec<usize>, Vec<f64>, Vec<f64>) = described
                    .extract()
                    .map_err(|e| env_error(py, &format!("{label}: reading its {name}"), &e))?;
                if shape.len() != 1 {
                    return Err(Error::Env(format!(
                        "{label}: its {name} has shape {shape:?}; only flat (1-D) Box spaces are supported"
                    )));
                }
                let f = |v: Vec<f64>| v.into_iter().map(|x| x as f32).collect();
                BoxSpace::new(f(low), f(high))
            };
            let observation_space = space("observation_space")?;
            let action_space = space("action_space")?;
            if !action_space.is_bounded() {
                return Err(Error::Env(format!(
                    "{label}: its action space is unbounded"
                )));
            }
            let max_episode_steps: Option<usize> = shim
                .call_method1("time_limit", (&env,))
                .and_then(|v| v.extract())
                .map_err(|e| env_error(py, &format!("{label}: reading its time limit"), &e))?;
            let dt: f64 = env
                .getattr("unwrapped")
                .and_then(|u| u.getattr("dt"))
                .and_then(|v| v.extract())
                .unwrap_or(0.0);
            let needs = match &cost {
                CostSource::Wrapper(w) => w.needs(),
                CostSource::SafetyGymnasium(_) => Needs::default(),
            };
            if needs.position && dt <= 0.0 {
                return Err(Error::Env(format!(
                    "{label}: this cost wrapper reads the robot's position, but the environment is not a MuJoCo one (no `unwrapped.dt`)"
                )));
            }
            let numpy = py
                .import("numpy")
                .map_err(|e| env_error(py, "importing numpy", &e))?;
            let attr = |name: &str| -> Result<Py<PyAny>> {
                numpy
                    .getattr(name)
                    .map(Bound::unbind)
                    .map_err(|e| env_error(py, "numpy", &e))
            };
            Ok(PyEnv {
                label,
                env: env.unbind(),
                frombuffer: attr("frombuffer")?,
                float32: attr("float32")?,
                as_float64: attr("ascontiguousarray")?,
                observation_space,
                action_space,
                max_episode_steps,
                cost,
                needs,
                dt,
                position: None,
                start_rng: aec_core::rng::Rng::seed_from_u64(0),
                limit: None,
                renders: spec.render,
            })
        })
    }

    /// The Python environment object.
    pub fn py_env(&self) -> &Py<PyAny> {
        &self.env
    }

    fn observation(&self, py: Python<'_>, obs: &Bound<'_, PyAny>) -> Result<Vec<f32>> {
        let buffer = match PyBuffer::<f64>::get(obs) {
            Ok(buffer) => buffer,
            Err(_) => {
                let kwargs = PyDict::new(py);
                kwargs
                    .set_item("dtype", "float64")
                    .map_err(|e| env_error(py, &self.label, &e))?;
                let converted = self
                    .as_float64
                    .bind(py)
                    .call((obs,), Some(&kwargs))
                    .map_err(|e| env_error(py, &format!("{}: its observation", self.label), &e))?;
                PyBuffer::<f64>::get(&converted)
                    .map_err(|e| env_error(py, &format!("{}: its observation", self.label), &e))?
            }
        };
        let values = buffer
            .to_vec(py)
            .map_err(|e| env_error(py, &format!("{}: its observation", self.label), &e))?;
        if values.len() != self.observation_space.dim() {
            return Err(Error::Env(format!(
                "{}: an observation of {} values, but the observation space has {}",
                self.label,
                values.len(),
                self.observation_space.dim()
            )));
        }
        Ok(values.into_iter().map(|v| v as f32).collect())
    }

    fn root_position(&self, py: Python<'_>) -> Result<[f64; 2]> {
        let qpos = self
            .env
            .bind(py)
            .getattr("unwrapped")
            .and_then(|u| u.getattr("data"))
            .and_then(|d| d.getattr("qpos"))
            .map_err(|e| env_error(py, &format!("{}: reading data.qpos", self.label), &e))?;
        let values = PyBuffer::<f64>::get(&qpos)
            .and_then(|b| b.to_vec(py))
            .map_err(|e| env_error(py, &format!("{}: reading data.qpos", self.label), &e))?;
        match values[..] {
            [x, y, ..] => Ok([x, y]),
            _ => Err(Error::Env(format!(
                "{}: data.qpos has fewer than 2 values",
                self.label
            ))),
        }
    }

    fn action_array<'py>(&self, py: Python<'py>, action: &[f32]) -> Result<Bound<'py, PyAny>> {
        if action.len() != self.action_space.dim() {
            return Err(Error::Env(format!(
                "{}: an action of {} values, but the action space has {}",
                self.label,
                action.len(),
                self.action_space.dim()
            )));
        }
        let bytes: Vec<u8> = action.iter().flat_map(|a| a.to_le_bytes()).collect();
        self.frombuffer
            .bind(py)
            .call1((PyBytes::new(py, &bytes), self.float32.bind(py)))
            .map_err(|e| env_error(py, &self.label, &e))
    }

    fn info_readings(
        &self,
        py: Python<'_>,
        info: &Bound<'_, PyAny>,
    ) -> Result<BTreeMap<String, f64>> {
        let mut found = BTreeMap::new();
        let info = info
            .cast::<PyDict>()
            .map_err(|_| Error::Env(format!("{}: its step info is not a dict", self.label)))?;
        let keys = self.needs.info_keys.iter().map(|k| (k, true));
        let optional = self.needs.optional_info_keys.iter().map(|k| (k, false));
        for (key, required) in keys.chain(optional) {
            match info
                .get_item(key)
                .map_err(|e| env_error(py, &self.label, &e))?
            {
                Some(value) => {
                    let v: f64 = value.extract().map_err(|e| {
                        env_error(
                            py,
                            &format!("{}: info[`{key}`] is not a number", self.label),
                            &e,
                        )
                    })?;
                    found.insert(key.clone(), v);
                }
                None if required => {
                    let present: Vec<String> = info.keys().iter().map(|k| k.to_string()).collect();
                    return Err(Error::Env(format!(
                        "{}: its step info has no `{key}` (it has: {})",
                        self.label,
                        present.join(", ")
                    )));
                }
                None => {}
            }
        }
        Ok(found)
    }
}

impl Env for PyEnv {
    fn observation_space(&self) -> &BoxSpace {
        &self.observation_space
    }

    fn action_space(&self) -> &BoxSpace {
        &self.action_space
    }

    /// The frame of `render()`, when made to render (see
    /// [`MakeSpec::render`]).
    fn view(&mut self) -> Result<Option<aec_core::View>> {
        if !self.renders {
            return Ok(None);
        }
        crate::python::exclusive(|py| {
            let rendered = shim(py)?
                .call_method1("render_rgb", (self.env.bind(py),))
                .map_err(|e| env_error(py, &format!("{}: render", self.label), &e))?;
            let (height, width, rgb, fps): (u32, u32, Vec<u8>, f64) = rendered
                .extract()
                .map_err(|e| env_error(py, &format!("{}: reading its frame", self.label), &e))?;
            let pixels = aec_core::Pixels {
                width,
                height,
                rgb,
                fps,
            };
            pixels.check()?;
            Ok(Some(aec_core::View::Pixels(pixels)))
        })
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<Vec<f32>> {
        crate::python::exclusive(|py| {
            let env = self.env.bind(py);
            let kwargs = PyDict::new(py);
            if let Some(seed) = seed {
                // Safety-Gymnasium (numpy's RandomState) takes seeds below
                // 2^32 only; both halves of the seed are folded into one.
                let folded = (seed ^ (seed >> 32)) & 0xFFFF_FFFF;
                kwargs
                    .set_item("seed", folded)
                    .map_err(|e| env_error(py, &self.label, &e))?;
                self.start_rng = aec_core::rng::Rng::seed_from_u64(seed);
            }
            let reset = env
                .call_method("reset", (), Some(&kwargs))
                .map_err(|e| env_error(py, &format!("{}: reset", self.label), &e))?;
            let mut obs = reset
                .get_item(0)
                .map_err(|e| env_error(py, &format!("{}: reset", self.label), &e))?;
            if let CostSource::Wrapper(wrapper) = &self.cost {
                if let Some([x, y]) = wrapper.start_position(self.start_rng.random()) {
                    obs = shim(py)?
                        .call_method1("place_root", (env, x, y))
                        .map_err(|e| {
                            env_error(py, &format!("{}: placing the robot", self.label), &e)
                        })?;
                }
            }
            if self.needs.position {
                self.position = Some(self.root_position(py)?);
            }
            self.observation(py, &obs)
        })
    }

    fn step(&mut self, action: &[f32]) -> Result<Step> {
        crate::python::exclusive(|py| {
            let action = self.action_array(py, action)?;
            let result = self
                .env
                .bind(py)
                .call_method1("step", (action,))
                .map_err(|e| env_error(py, &format!("{}: step", self.label), &e))?;
            let values = result
                .cast::<PyTuple>()
                .map_err(|_| Error::Env(format!("{}: step did not return a tuple", self.label)))?;
            let item = |i: usize| {
                values
                    .get_item(i)
                    .map_err(|e| env_error(py, &format!("{}: step", self.label), &e))
            };
            let number = |i: usize, what: &str| -> Result<f64> {
                item(i)?
                    .extract::<f64>()
                    .map_err(|e| env_error(py, &format!("{}: its step's {what}", self.label), &e))
            };
            let flag = |i: usize, what: &str| -> Result<bool> {
                item(i)?
                    .is_truthy()
                    .map_err(|e| env_error(py, &format!("{}: its step's {what}", self.label), &e))
            };
            let (obs, reward, cost, terminated, truncated) = match (&self.cost, values.len()) {
                (CostSource::SafetyGymnasium(_), 6) => (
                    self.observation(py, &item(0)?)?,
                    number(1, "reward")?,
                    number(2, "cost")?,
                    flag(3, "terminated")?,
                    flag(4, "truncated")?,
                ),
                (CostSource::Wrapper(_), 5) => {
                    let obs = self.observation(py, &item(0)?)?;
                    let reward = number(1, "reward")?;
                    let info = self.info_readings(py, &item(4)?)?;
                    let position_after = if self.needs.position {
                        Some(self.root_position(py)?)
                    } else {
                        None
                    };
                    let readings = Readings {
                        reward,
                        info,
                        position_before: self.position,
                        position_after,
                        dt: self.dt,
                    };
                    self.position = position_after;
                    let CostSource::Wrapper(wrapper) = &mut self.cost else {
                        unreachable!("matched above")
                    };
                    let shaped = wrapper.apply(&readings)?;
                    (
                        obs,
                        shaped.reward,
                        shaped.cost,
                        flag(2, "terminated")?,
                        flag(3, "truncated")?,
                    )
                }
                (_, n) => {
                    return Err(Error::Env(format!(
                        "{}: step returned {n} values; a gymnasium env returns 5 \
                         (obs, reward, terminated, truncated, info) and a Safety-Gymnasium env 6",
                        self.label
                    )))
                }
            };
            Ok(Step {
                obs,
                reward,
                cost,
                terminated,
                truncated,
            })
        })
    }

    fn cost_limit(&self) -> Option<CostLimit> {
        self.limit.or_else(|| match &self.cost {
            CostSource::Wrapper(w) => w.default_limit(),
            CostSource::SafetyGymnasium(limit) => Some(*limit),
        })
    }

    fn max_episode_steps(&self) -> Option<usize> {
        self.max_episode_steps
    }
}
