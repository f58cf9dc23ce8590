"""Helpers the aec gymnasium bridge runs in its embedded interpreter.

Everything per step happens in Rust; these functions cover what is rare
(making an environment, reading its spaces, placing a robot at a reset) and
the two work-arounds safety-gymnasium 1.0.0 needs on Python 3.11.
"""

import dataclasses
import importlib
import json
import os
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


def make(kind, env_id, kwargs_json, max_episode_steps, imports, render):
    """A new environment: `gymnasium.make` or `safety_gymnasium.make`;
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

    return gymnasium.make(env_id, **kwargs)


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
