//! A gymnasium environment behind the toolkit's [`Env`] trait, in a worker
//! process ([`crate::worker`]) or in this process's interpreter
//! ([`crate::in_process`]).
//!
//! Either way the Python side packs each step into bytes of one layout
//! ([`crate::protocol`]); here they become a [`Step`], through the cost
//! wrapper when the task has one. A worker that crashes can be replaced
//! ([`Process::Worker::restart_on_crash`]): the episode in flight then ends
//! with [`Error::EpisodeInterrupted`], and the next reset is seeded.

use aec_core::{CostLimit, CostWrapper, Env, Error, Needs, Readings, Result, Step};
use rand::{Rng as _, SeedableRng};
use serde::Serialize;

use crate::in_process::InProcess;
use crate::protocol::{Description, Layout};
use crate::worker::{Failure, Interpreter, Worker};

/// Where the cost comes from.
#[derive(Debug)]
pub enum CostSource {
    /// A cost wrapper over a plain gymnasium environment.
    Wrapper(Box<dyn CostWrapper>),
    /// Safety-Gymnasium's own cost, the third of its six step values.
    SafetyGymnasium(CostLimit),
}

impl CostSource {
    fn needs(&self) -> Needs {
        match self {
            CostSource::Wrapper(w) => w.needs(),
            CostSource::SafetyGymnasium(_) => Needs::default(),
        }
    }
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
    /// A pickled function that makes the env instead of `make` (base64 of
    /// cloudpickle's bytes; `aec.train(env_factory=…)` sets it).
    pub factory: Option<String>,
}

/// The JSON the shim's `Stepper` is made from.
#[derive(Serialize)]
struct StepperSpec<'a> {
    kind: &'a str,
    id: &'a str,
    kwargs_json: &'a str,
    max_episode_steps: Option<usize>,
    imports: &'a [String],
    render: bool,
    factory: Option<&'a str>,
    info_keys: &'a [String],
    optional_info_keys: &'a [String],
    position: bool,
}

impl MakeSpec {
    fn stepper_json(&self, needs: &Needs) -> String {
        serde_json::to_string(&StepperSpec {
            kind: self.kind,
            id: &self.id,
            kwargs_json: &self.kwargs_json,
            max_episode_steps: self.max_episode_steps,
            imports: &self.imports,
            render: self.render,
            factory: self.factory.as_deref(),
            info_keys: &needs.info_keys,
            optional_info_keys: &needs.optional_info_keys,
            position: needs.position,
        })
        .expect("the spec serialises")
    }

    /// The plain Python environment in this process's interpreter, with no
    /// cost and no conversion: what tests compare the bridge against.
    pub fn make_python<'py>(
        &self,
        py: pyo3::Python<'py>,
    ) -> pyo3::PyResult<pyo3::Bound<'py, pyo3::PyAny>> {
        use pyo3::prelude::*;
        let shim = crate::python::shim(py)
            .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))?;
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

/// Where the env runs: `env.process` and the keys that go with it.
#[derive(Clone, Debug, PartialEq)]
pub enum Process {
    /// In a worker process running `interpreter`.
    Worker {
        /// The Python it runs.
        interpreter: Interpreter,
        /// How many times per env a worker that dies or raises is replaced
        /// before the error stops the run.
        restart_on_crash: usize,
    },
    /// In this process's embedded interpreter.
    InProcess,
}

#[derive(Debug)]
enum Backend {
    Worker(Worker),
    InProcess(InProcess),
}

/// A Python environment with a cost.
#[derive(Debug)]
pub struct GymEnv {
    label: String,
    backend: Backend,
    spec: MakeSpec,
    stepper_json: String,
    process: Process,
    restarts_left: usize,
    /// Workers replaced so far.
    restarts: u64,
    layout: Layout,
    observation_space: aec_core::BoxSpace,
    action_space: aec_core::BoxSpace,
    max_episode_steps: Option<usize>,
    cost: CostSource,
    dt: f64,
    /// `qpos[0:2]` after the last step or reset, when the wrapper reads it.
    position: Option<[f64; 2]>,
    /// Draws for the wrapper's start positions; reseeded by seeded resets.
    start_rng: aec_core::rng::Rng,
    /// The seed of the next reset after a restarted worker, so that a run
    /// that lost an episode still continues deterministically.
    reseed: Option<u64>,
    /// Steps since the env was made, for error messages.
    steps: u64,
    /// The env's `cost` block, when it states a limit (a wrapper's own
    /// default otherwise).
    limit: Option<CostLimit>,
    /// The action as bytes, kept between steps.
    action_bytes: Vec<u8>,
    /// A step was sent to the worker and its reply not read yet.
    step_in_flight: bool,
    /// A reset was sent to the worker (with the seed it resolved to) and
    /// its reply not read yet.
    reset_in_flight: Option<Option<u64>>,
}

impl GymEnv {
    /// The same environment with the limit the env's `cost` block states.
    pub fn with_limit(mut self, limit: Option<CostLimit>) -> Self {
        self.limit = limit;
        self
    }

    /// Makes the environment where `process` says and reads its spaces;
    /// non-Box spaces and unbounded actions are errors naming the space.
    pub fn make(spec: &MakeSpec, cost: CostSource, process: Process) -> Result<Self> {
        let label = format!("{} `{}`", spec.kind, spec.id);
        let needs = cost.needs();
        let stepper_json = spec.stepper_json(&needs);
        let (backend, description) = start(&process, &stepper_json, &label)?;
        let observation_space = description
            .observation_space
            .to_box(&label, "observation_space")?;
        let action_space = description.action_space.to_box(&label, "action_space")?;
        if !action_space.is_bounded() {
            return Err(Error::Env(format!(
                "{label}: its action space is unbounded"
            )));
        }
        if needs.position && description.dt <= 0.0 {
            return Err(Error::Env(format!(
                "{label}: this cost wrapper reads the robot's position, but the environment is not a MuJoCo one (no `unwrapped.dt`)"
            )));
        }
        let own_cost = matches!(cost, CostSource::SafetyGymnasium(_));
        let restarts_left = match &process {
            Process::Worker {
                restart_on_crash, ..
            } => *restart_on_crash,
            Process::InProcess => 0,
        };
        Ok(GymEnv {
            layout: Layout::new(observation_space.dim(), own_cost, &needs),
            label,
            backend,
            spec: spec.clone(),
            stepper_json,
            process,
            restarts_left,
            restarts: 0,
            observation_space,
            action_space,
            max_episode_steps: description.time_limit,
            cost,
            dt: description.dt,
            position: None,
            start_rng: aec_core::rng::Rng::seed_from_u64(0),
            reseed: None,
            steps: 0,
            limit: None,
            action_bytes: Vec::new(),
            step_in_flight: false,
            reset_in_flight: None,
        })
    }

    /// The Python environment object, when it lives in this process.
    pub fn py_env(&self) -> Option<pyo3::Py<pyo3::PyAny>> {
        match &self.backend {
            Backend::InProcess(stepper) => Some(stepper.py_env()),
            Backend::Worker(_) => None,
        }
    }

    /// The worker's process id, when the env runs in one.
    pub fn worker_pid(&self) -> Option<u32> {
        match &self.backend {
            Backend::Worker(worker) => Some(worker.pid()),
            Backend::InProcess(_) => None,
        }
    }

    /// One call to the backend, its failure handled by
    /// [`GymEnv::recover`].
    fn call(&mut self, request: Request<'_>) -> Result<Vec<u8>, Lost> {
        let what = request.what();
        let called = match &mut self.backend {
            Backend::InProcess(stepper) => match request {
                Request::Step(action) => stepper.step(action),
                Request::Reset { seed, place } => stepper.reset(seed, place),
                Request::Render => stepper.render(),
            },
            Backend::Worker(worker) => {
                let (op, payload) = request.encoded();
                worker.call(op, &payload)
            }
        };
        self.recover(what, called)
    }

    /// A backend call's reply, or its failure reported with what was being
    /// done (`what`) and how far the env had got; when restarts are left,
    /// the worker is replaced first.
    fn recover(&mut self, what: &str, called: Result<Vec<u8>, Failure>) -> Result<Vec<u8>, Lost> {
        let failure = match called {
            Ok(reply) => return Ok(reply),
            Err(failure) => failure,
        };
        let message = match failure {
            Failure::Raised(text) => format!(
                "{}: {what} (after {} steps of this env): Python raised\n{text}",
                self.label, self.steps
            ),
            Failure::Died(how) => format!(
                "{}: {what} (after {} steps of this env): {how}",
                self.label, self.steps
            ),
        };
        if self.restarts_left == 0 {
            return Err(Lost::Fatal(Error::Env(message)));
        }
        self.restarts_left -= 1;
        self.restarts += 1;
        let (backend, _) = start(&self.process, &self.stepper_json, &self.label).map_err(|e| {
            Lost::Fatal(Error::Env(format!("{message}\nrestarting it failed: {e}")))
        })?;
        self.backend = backend;
        self.reseed = Some(self.start_rng.random());
        Err(Lost::Restarted(message))
    }

    /// The reset of `seed`, or of the seed a restarted worker left
    /// (`reseed`): the seed it resolves to, and the request, with the start
    /// position the wrapper draws from the reseeded generator.
    fn reset_request(&mut self, seed: Option<u64>) -> (Option<u64>, Request<'static>) {
        let seed = seed.or(self.reseed.take());
        if let Some(seed) = seed {
            self.start_rng = aec_core::rng::Rng::seed_from_u64(seed);
        }
        // Safety-Gymnasium (numpy's RandomState) takes seeds below 2^32
        // only; both halves of the seed are folded into one.
        let folded = seed.map(|seed| (seed ^ (seed >> 32)) & 0xFFFF_FFFF);
        let place = match &self.cost {
            CostSource::Wrapper(wrapper) => wrapper.start_position(self.start_rng.random()),
            CostSource::SafetyGymnasium(_) => None,
        };
        (
            seed,
            Request::Reset {
                seed: folded,
                place,
            },
        )
    }

    /// The first observation a reset's reply holds.
    fn finish_reset(&mut self, reply: &[u8]) -> Result<Vec<f32>> {
        let (obs, position) = self.layout.reset(reply)?;
        self.position = position;
        Ok(obs)
    }

    /// A reset whose worker failed: the error, or, with the worker
    /// replaced, the same reset once more (with the same seed, or for an
    /// unseeded reset, the seed drawn when the replacement was started).
    fn reset_lost(&mut self, seed: Option<u64>, lost: Lost) -> Result<Vec<f32>> {
        match lost {
            Lost::Fatal(e) => Err(e),
            Lost::Restarted(message) => {
                eprintln!("warning: {message}\nthe worker was restarted");
                self.reset(seed)
            }
        }
    }

    /// Checks `action`'s width and writes its `f32` bytes into
    /// `action_bytes`, kept between steps.
    fn encode_action(&mut self, action: &[f32]) -> Result<()> {
        if action.len() != self.action_space.dim() {
            return Err(Error::Env(format!(
                "{}: an action of {} values, but the action space has {}",
                self.label,
                action.len(),
                self.action_space.dim()
            )));
        }
        self.action_bytes.clear();
        self.action_bytes
            .extend(action.iter().flat_map(|a| a.to_le_bytes()));
        Ok(())
    }

    /// The step a reply describes: its observation, the reward and cost
    /// after the cost wrapper, and the done flags.
    fn finish_step(&mut self, reply: Result<Vec<u8>, Lost>) -> Result<Step> {
        let raw = match reply {
            Ok(reply) => self.layout.step(&reply)?,
            Err(Lost::Fatal(e)) => return Err(e),
            Err(Lost::Restarted(message)) => return Err(Error::EpisodeInterrupted(message)),
        };
        self.steps += 1;
        let (reward, cost) = match &mut self.cost {
            CostSource::SafetyGymnasium(_) => (raw.reward, raw.cost.unwrap_or(f64::NAN)),
            CostSource::Wrapper(wrapper) => {
                let readings = Readings {
                    reward: raw.reward,
                    info: raw.info,
                    position_before: self.position,
                    position_after: raw.position,
                    dt: self.dt,
                };
                let shaped = wrapper.apply(&readings)?;
                (shaped.reward, shaped.cost)
            }
        };
        self.position = raw.position;
        Ok(Step {
            obs: raw.obs,
            reward,
            cost,
            terminated: raw.terminated,
            truncated: raw.truncated,
        })
    }
}

/// What a call asks of the Python side.
#[derive(Clone, Copy)]
enum Request<'a> {
    /// A step with the action's `f32` bytes.
    Step(&'a [u8]),
    /// A reset, seeded or not, with the robot's root placed or not.
    Reset {
        seed: Option<u64>,
        place: Option<[f64; 2]>,
    },
    /// The current frame.
    Render,
}

impl Request<'_> {
    /// The call's name in messages.
    fn what(&self) -> &'static str {
        match self {
            Request::Step(_) => "step",
            Request::Reset { .. } => "reset",
            Request::Render => "render",
        }
    }

    /// The worker's opcode and payload (the shim's `serve`).
    fn encoded(&self) -> (u8, Vec<u8>) {
        match self {
            Request::Step(action) => (b'S', action.to_vec()),
            Request::Reset { seed, place } => (
                b'R',
                serde_json::to_vec(&(seed, place)).expect("numbers serialise"),
            ),
            Request::Render => (b'V', Vec::new()),
        }
    }
}

/// A backend call that failed: for good, or with its worker replaced.
enum Lost {
    Fatal(Error),
    Restarted(String),
}

fn start(process: &Process, stepper_json: &str, label: &str) -> Result<(Backend, Description)> {
    Ok(match process {
        Process::Worker { interpreter, .. } => {
            let (worker, description) = Worker::start(interpreter, stepper_json, label)?;
            (Backend::Worker(worker), description)
        }
        Process::InProcess => {
            let (stepper, description) = InProcess::make(stepper_json, label)?;
            (Backend::InProcess(stepper), description)
        }
    })
}

impl Env for GymEnv {
    fn observation_space(&self) -> &aec_core::BoxSpace {
        &self.observation_space
    }

    fn action_space(&self) -> &aec_core::BoxSpace {
        &self.action_space
    }

    /// The frame of `render()`, when made to render (see
    /// [`MakeSpec::render`]).
    fn view(&mut self) -> Result<Option<aec_core::View>> {
        if !self.spec.render {
            return Ok(None);
        }
        let reply = self.call(Request::Render).map_err(|lost| match lost {
            Lost::Fatal(e) => e,
            Lost::Restarted(message) => Error::EpisodeInterrupted(message),
        })?;
        Ok(Some(aec_core::View::Pixels(crate::protocol::pixels(
            &reply,
        )?)))
    }

    fn reset(&mut self, seed: Option<u64>) -> Result<Vec<f32>> {
        let (seed, request) = self.reset_request(seed);
        match self.call(request) {
            Ok(reply) => self.finish_reset(&reply),
            Err(lost) => self.reset_lost(seed, lost),
        }
    }

    /// A worker's reset is sent here and read in [`Env::end_reset`], so that
    /// the workers of a vector env reset in parallel.
    fn begin_reset(&mut self, seed: Option<u64>) -> Option<Result<Vec<f32>>> {
        if !matches!(self.backend, Backend::Worker(_)) {
            return Some(self.reset(seed));
        }
        let (seed, request) = self.reset_request(seed);
        let (op, payload) = request.encoded();
        if let Backend::Worker(worker) = &mut self.backend {
            worker.send(op, &payload);
        }
        self.reset_in_flight = Some(seed);
        None
    }

    fn end_reset(&mut self) -> Result<Vec<f32>> {
        let received = match (&mut self.backend, self.reset_in_flight.take()) {
            (Backend::Worker(worker), Some(seed)) => (worker.receive(), seed),
            _ => {
                return Err(Error::Env(format!(
                    "{}: end_reset with no reset begun",
                    self.label
                )))
            }
        };
        let (reply, seed) = received;
        match self.recover("reset", reply) {
            Ok(reply) => self.finish_reset(&reply),
            Err(lost) => self.reset_lost(seed, lost),
        }
    }

    fn step(&mut self, action: &[f32]) -> Result<Step> {
        self.encode_action(action)?;
        let bytes = std::mem::take(&mut self.action_bytes);
        let reply = self.call(Request::Step(&bytes));
        self.action_bytes = bytes;
        self.finish_step(reply)
    }

    /// A worker's step is sent here and read in [`Env::end_step`], so that
    /// the workers of a vector env step in parallel.
    fn begin_step(&mut self, action: &[f32]) -> Option<Result<Step>> {
        if !matches!(self.backend, Backend::Worker(_)) {
            return Some(self.step(action));
        }
        if let Err(e) = self.encode_action(action) {
            return Some(Err(e));
        }
        if let Backend::Worker(worker) = &mut self.backend {
            worker.send(b'S', &self.action_bytes);
        }
        self.step_in_flight = true;
        None
    }

    fn end_step(&mut self) -> Result<Step> {
        let in_flight = std::mem::take(&mut self.step_in_flight);
        let received = match &mut self.backend {
            Backend::Worker(worker) if in_flight => worker.receive(),
            _ => {
                return Err(Error::Env(format!(
                    "{}: end_step with no step begun",
                    self.label
                )))
            }
        };
        let reply = self.recover("step", received);
        self.finish_step(reply)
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

    fn restarts(&self) -> Option<u64> {
        matches!(
            self.process,
            Process::Worker {
                restart_on_crash: 1..,
                ..
            }
        )
        .then_some(self.restarts)
    }
}
