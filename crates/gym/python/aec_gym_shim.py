"""The Python side of the aec gymnasium bridge.

It runs either in the interpreter the bridge embeds (`env.process:
in_process`) or as the main program of an env worker process
(`env.process: worker`, see `serve`). Both step through `Stepper`, which
packs what the bridge reads from a step into one `bytes` of a fixed layout
(the Rust side's `protocol.rs`), so the two ways give the same values.
It also holds the two work-arounds safety-gymnasium 1.0.0 needs on Python
3.11.
"""

import dataclasses
import importlib
import json
import math
import os
import struct
import sys
import traceback

# MuJoCo picks its OpenGL back end when it is first imported. Headless
# machines have no display for GLFW; EGL (Debian's libegl1 and Mesa's
# software rasteriser, which scripts/setup installs) renders without one.
# A back end the user chose is kept.
os.environ.setdefault("MUJOCO_GL", "egl")

import numpy as np

# Python 3.11's dataclasses refuse unhashable defaults, and safety-gymnasium
# 1.0.0 declares fields such as `color: np.array = COLOR['hazard']`, so it
# fails to import. Before importing it, defaults that are numpy arrays are
# turned into `default_factory` fields that copy the array: the behaviour
# those classes were written for.
_original_get_field = dataclasses._get_field


def _get_field_allowing_array_defaults(cls, name, annotation, *rest):
    default = cls.__dict__.get(name, dataclasses.MISSING)
    if isinstance(default, np.ndarray):
        setattr(cls, name, dataclasses.field(default_factory=default.copy))
    return _original_get_field(cls, name, annotation, *rest)


def _import_safety_gymnasium():
    dataclasses._get_field = _get_field_allowing_array_defaults
    try:
        import safety_gymnasium
        import safety_gymnasium.world as world
    finally:
        dataclasses._get_field = _original_get_field
    _use_fast_skybox(world)
    return safety_gymnasium


class _FastSkyboxYaml:
    """Stands in for `yaml` inside safety_gymnasium.world.

    Every reset of a navigation task rebuilds the MuJoCo model, decoding six
    large skybox PNGs (about 1.1 s). A builtin gradient skybox makes a reset
    about 10 ms and leaves the dynamics and every vector observation as they
    were: the skybox only colours rendered images.
    """

    def __init__(self, yaml):
        self._yaml = yaml
        self.FullLoader = yaml.FullLoader

    def load(self, stream, Loader):
        config = self._yaml.load(stream, Loader=Loader)
        textures = config.get("textures", {}) if isinstance(config, dict) else {}
        if "skybox" in textures:
            textures["skybox"] = {
                "@type": "skybox",
                "@builtin": "gradient",
                "@rgb1": "0.4 0.6 0.8",
                "@rgb2": "0 0 0",
                "@width": "32",
                "@height": "32",
            }
        return config

    def __getattr__(self, name):
        return getattr(self._yaml, name)


def _use_fast_skybox(world):
    if not isinstance(world.yaml, _FastSkyboxYaml):
        world.yaml = _FastSkyboxYaml(world.yaml)


def _quiet_notices():
    # gymnasium-robotics prints a notice about its Adroit tasks on every
    # import, which none of the toolkit's tasks use.
    try:
        import farama_notifications

        farama_notifications.notifications.pop("gymnasium_robotics", None)
    except ImportError:
        pass


def make(kind, env_id, kwargs_json, max_episode_steps, imports, render, factory=None):
    """A new environment: `gymnasium.make` or `safety_gymnasium.make`, or
    `factory` (base64 of a cloudpickled function) called with the kwargs;
    with `render`, one that renders RGB frames (`render_mode="rgb_array"`)."""
    _quiet_notices()
    for module in imports:
        importlib.import_module(module)
    kwargs = json.loads(kwargs_json)
    if render:
        kwargs["render_mode"] = "rgb_array"
    if max_episode_steps is not None:
        kwargs["max_episode_steps"] = max_episode_steps
    if kind == "safety_gymnasium":
        return _import_safety_gymnasium().make(env_id, **kwargs)
    import gymnasium

    if factory is not None:
        import base64

        import cloudpickle

        constructor = cloudpickle.loads(base64.b64decode(factory))
    else:
        constructor = _class_named(env_id)
    if constructor is not None:
        max_steps = kwargs.pop("max_episode_steps", None)
        env = constructor(**kwargs)
        if not isinstance(env, gymnasium.Env):
            raise TypeError(f"{env_id} made a {type(env).__name__}, not a gymnasium.Env")
        if max_steps is not None:
            env = gymnasium.wrappers.TimeLimit(env, max_episode_steps=max_steps)
            # Its spec is the inner env's (none): time_limit reads this.
            env._aec_time_limit = max_steps
        return env
    return gymnasium.make(env_id, **kwargs)


def _class_named(env_id):
    """For an id `module:Name` whose Name is an attribute of the module that
    is not a registered id (a gymnasium.Env subclass, or a function that
    makes one), that attribute; None otherwise, for gymnasium.make, which
    itself reads `module:Env-v0` as "import module, then make Env-v0"."""
    import gymnasium

    module, sep, name = env_id.partition(":")
    if not sep or name in gymnasium.envs.registry:
        return None
    try:
        imported = importlib.import_module(module)
    except ModuleNotFoundError as error:
        if error.name == module.split(".")[0] or error.name == module:
            raise ModuleNotFoundError(
                f"the env id `{env_id}` names module `{module}`, which is not importable "
                f"from this Python ({sys.executable}): {error}"
            ) from error
        raise
    found = getattr(imported, name, None)
    return found if callable(found) else None


def render_rgb(env):
    """The current frame as (height, width, RGB bytes), and the steps per
    second of simulated time (the env's `render_fps`, else 1 / dt)."""
    frame = np.ascontiguousarray(env.render(), dtype=np.uint8)
    if frame.ndim != 3 or frame.shape[2] != 3:
        raise ValueError(f"render() gave an array of shape {frame.shape}, not (height, width, 3)")
    fps = (getattr(env, "metadata", None) or {}).get("render_fps")
    if not fps:
        dt = getattr(env.unwrapped, "dt", None)
        fps = 1.0 / dt if dt else 30.0
    return int(frame.shape[0]), int(frame.shape[1]), frame.tobytes(), float(fps)


def describe_box(space):
    """(shape, low, high) of a Box space, or a TypeError naming the space."""
    import gymnasium

    if not isinstance(space, gymnasium.spaces.Box):
        raise TypeError(f"{type(space).__name__} space {space}")
    low = np.asarray(space.low, dtype=np.float64).reshape(-1)
    high = np.asarray(space.high, dtype=np.float64).reshape(-1)
    return tuple(int(d) for d in space.shape), low.tolist(), high.tolist()


def time_limit(env):
    own = getattr(env, "_aec_time_limit", None)
    if own is not None:
        return own
    spec = getattr(env, "spec", None)
    return getattr(spec, "max_episode_steps", None)


def place_root(env, x, y):
    """Moves the robot's root to (x, y), keeping the rest of the reset
    state, and returns the new observation."""
    unwrapped = env.unwrapped
    qpos = unwrapped.data.qpos.copy()
    qvel = unwrapped.data.qvel.copy()
    qpos[0], qpos[1] = x, y
    unwrapped.set_state(qpos, qvel)
    return unwrapped._get_obs()


def format_exception(error):
    return "".join(traceback.format_exception(error)).rstrip()


def raw_step_loop(env, steps, seed):
    """Seconds for `steps` random steps of `env` in a plain Python loop,
    resetting at episode ends: the baseline of the bridge's overhead."""
    import time

    space = env.action_space
    rng = np.random.default_rng(seed)
    actions = rng.uniform(space.low, space.high, size=(steps,) + space.shape).astype(np.float32)
    env.reset(seed=seed)
    started = time.perf_counter()
    for action in actions:
        _, _, terminated, truncated, _ = env.step(action)
        if terminated or truncated:
            env.reset()
    return time.perf_counter() - started


# What a step reply starts with: reward, cost (NaN when the env has none of
# its own), terminated, truncated. Then the observation (float64 each), one
# presence byte and one float64 per info key asked for, and the root's
# (x, y) when asked for. A reset reply is the observation and the position.
STEP_HEADER = struct.Struct("<ddBB")


class Stepper:
    """One environment, and what the bridge reads from its steps.

    `spec` is the JSON the Rust side writes (`MakeSpec` and the cost
    wrapper's needs): kind, id, kwargs_json, max_episode_steps, imports,
    render, info_keys, optional_info_keys, position.
    """

    def __init__(self, spec_json):
        spec = json.loads(spec_json)
        self.env = make(
            spec["kind"],
            spec["id"],
            spec["kwargs_json"],
            spec["max_episode_steps"],
            spec["imports"],
            spec["render"],
            spec.get("factory"),
        )
        self.safety = spec["kind"] == "safety_gymnasium"
        self.keys = [(k, True) for k in spec["info_keys"]]
        self.keys += [(k, False) for k in spec["optional_info_keys"]]
        self.position = spec["position"]
        self.obs_dim = None

    def describe(self):
        """The spaces (each `[shape, low, high]`, or `{"error": ...}` for a
        space the bridge cannot use), the time limit and `unwrapped.dt`, as
        JSON."""

        def space(name):
            try:
                shape, low, high = describe_box(getattr(self.env, name))
            except Exception as error:  # the Rust side names the space
                return {"error": str(error)}
            # JSON has no infinity: unbounded ends travel as "inf" / "-inf".
            def bounds(values):
                return [v if math.isfinite(v) else str(v) for v in values]

            return [list(shape), bounds(low), bounds(high)]

        observation = space("observation_space")
        if isinstance(observation, list) and len(observation[0]) == 1:
            self.obs_dim = observation[0][0]
        dt = getattr(self.env.unwrapped, "dt", None)
        try:
            dt = float(dt) if dt is not None else 0.0
        except (TypeError, ValueError):
            dt = 0.0
        return json.dumps(
            {
                "observation_space": observation,
                "action_space": space("action_space"),
                "time_limit": time_limit(self.env),
                "dt": dt,
            }
        )

    def _obs(self, obs):
        flat = np.ascontiguousarray(obs, dtype=np.float64).reshape(-1)
        if flat.size != self.obs_dim:
            raise ValueError(
                f"an observation of {flat.size} values, but the observation space has {self.obs_dim}"
            )
        return flat.tobytes()

    def _qpos(self):
        qpos = np.asarray(self.env.unwrapped.data.qpos, dtype=np.float64).reshape(-1)
        if qpos.size < 2:
            raise ValueError("data.qpos has fewer than 2 values")
        return struct.pack("<dd", qpos[0], qpos[1])

    def _info(self, info):
        if not isinstance(info, dict):
            raise TypeError(f"its step info is a {type(info).__name__}, not a dict")
        flags = bytearray()
        values = []
        for key, required in self.keys:
            if key in info:
                if isinstance(info[key], (str, bytes)):
                    raise TypeError(f"info[`{key}`] is not a number: {info[key]!r}")
                try:
                    values.append(float(info[key]))
                except (TypeError, ValueError):
                    raise TypeError(f"info[`{key}`] is not a number: {info[key]!r}") from None
                flags.append(1)
            elif required:
                raise KeyError(f"its step info has no `{key}` (it has: {', '.join(map(str, info))})")
            else:
                values.append(math.nan)
                flags.append(0)
        return bytes(flags) + struct.pack(f"<{len(values)}d", *values)

    def reset(self, seed, place):
        """Resets (seeded when `seed` is not None), moves the root to
        `place` = (x, y) when given; the observation and position bytes."""
        obs, _ = self.env.reset() if seed is None else self.env.reset(seed=seed)
        if place is not None:
            obs = place_root(self.env, place[0], place[1])
        return self._obs(obs) + (self._qpos() if self.position else b"")

    def step(self, action_bytes):
        """Steps with the float32 action in `action_bytes`; the step reply."""
        result = self.env.step(np.frombuffer(action_bytes, dtype=np.float32))
        if self.safety and len(result) == 6:
            obs, reward, cost, terminated, truncated, _ = result
            info = b""
        elif not self.safety and len(result) == 5:
            obs, reward, terminated, truncated, info = result
            cost = math.nan
            info = self._info(info)
        else:
            raise ValueError(
                f"step returned {len(result)} values; a gymnasium env returns 5 "
                "(obs, reward, terminated, truncated, info) and a Safety-Gymnasium env 6"
            )
        header = STEP_HEADER.pack(float(reward), float(cost), bool(terminated), bool(truncated))
        position = self._qpos() if self.position else b""
        return header + self._obs(obs) + info + position

    def render(self):
        """The frame: height and width (uint32), fps (float64), RGB bytes."""
        height, width, rgb, fps = render_rgb(self.env)
        return struct.pack("<IId", height, width, fps) + rgb


# The worker's messages. A request is an opcode byte, a uint32 length and
# that many bytes; a reply is b"O" (done) or b"E" (a Python exception, as
# text), a uint32 length and the bytes.
MESSAGE = struct.Struct("<cI")


def _die_with_parent():
    """Linux: SIGKILL when the trainer dies, even if this worker is stuck in
    a step and never reads the end of its pipe."""
    parent = os.getppid()
    try:
        import ctypes

        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(1, 9)  # PR_SET_PDEATHSIG, SIGKILL
    except (OSError, AttributeError):
        return
    if os.getppid() != parent:  # the trainer died before prctl
        os._exit(1)


def serve():
    """The env worker's loop: requests on stdin, replies on stdout, until
    b"Q" or the end of stdin. Whatever the environment prints goes to
    stderr, so that it cannot garble the replies."""
    import signal

    # The trainer stops between steps and then closes the pipe, which ends
    # this loop: a Ctrl-C or a SIGTERM meant for the trainer's job must not
    # end the worker in the middle of a step.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    _die_with_parent()
    replies = os.dup(1)
    os.dup2(2, 1)
    sys.stdout = sys.stderr
    requests = sys.stdin.buffer
    stepper = None

    def reply(status, payload):
        data = memoryview(MESSAGE.pack(status, len(payload)) + payload)
        while data:
            data = data[os.write(replies, data) :]

    while True:
        header = requests.read(MESSAGE.size)
        if len(header) < MESSAGE.size:
            return
        op, length = MESSAGE.unpack(header)
        payload = requests.read(length)
        try:
            if op == b"S":
                answer = stepper.step(payload)
            elif op == b"R":
                seed, place = json.loads(payload)
                answer = stepper.reset(seed, place)
            elif op == b"M":
                stepper = Stepper(payload.decode())
                answer = stepper.describe().encode()
            elif op == b"V":
                answer = stepper.render()
            elif op == b"Q":
                reply(b"O", b"")
                return
            else:
                raise ValueError(f"unknown request {op!r}")
        except BaseException as error:  # every failure goes back as text
            reply(b"E", format_exception(error).encode("utf-8", "replace"))
            continue
        reply(b"O", answer)
