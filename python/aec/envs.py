"""The toolkit's native tasks as gymnasium environments.

After ``import aec`` (which registers them when gymnasium is installed)::

    import gymnasium
    env = gymnasium.make("aec/PointRun-v0")
    obs, info = env.reset(seed=0)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
    info["cost"]                                   # the step's cost
    gymnasium.spec("aec/PointRun-v0").kwargs["cost_limit"]   # the task's limit

or, without importing it first, ``gymnasium.make("aec:aec/PointRun-v0")``.
Each step runs the Rust env (the same code ``aec train`` trains on) through
the extension module; the task's cost is ``info["cost"]``, and its limit
``{"limit", "kind", "gamma"}`` is in the spec's kwargs as ``cost_limit``
(informational: the env ignores it). ``env=`` takes any other ``env:`` block
(a dict, as in a run config) of a native task.

Seeding follows gymnasium: ``reset(seed=s)`` reseeds the task's generator
with ``s``; a first reset without a seed draws one from ``np_random``; later
resets without one continue the task's own stream.
"""

from __future__ import annotations

import json
from typing import Any, Dict, Mapping, Optional, Tuple

import gymnasium
import numpy as np

from aec import _aec

#: The ids, their task types and their presets' limits.
TASKS: Dict[str, str] = {
    "aec/PointRun-v0": "point_run",
    "aec/PointCircle-v0": "point_circle",
    "aec/PointGoal-v0": "point_goal",
}


def _box(bounds: Tuple[list, list]) -> gymnasium.spaces.Box:
    low, high = (np.asarray(b, dtype=np.float32) for b in bounds)
    return gymnasium.spaces.Box(low, high, dtype=np.float32)


class NativeEnv(gymnasium.Env):
    """A native task of the toolkit: ``task`` names its type (with its
    defaults), or ``env`` gives a whole ``env:`` block."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        task: str = "point_run",
        env: Optional[Mapping[str, Any]] = None,
        cost_limit: Optional[Mapping[str, Any]] = None,
        render_mode: Optional[str] = None,
    ):
        if render_mode is not None:
            raise ValueError(
                f"render_mode={render_mode!r}: the native tasks draw their videos in Rust "
                "(aec eval --video, train.video_every), not through gymnasium's render"
            )
        block = dict(env) if env is not None else {"type": task}
        self._env = _aec.NativeEnv(json.dumps(block))
        observation, action = self._env.spaces()
        self.observation_space = _box(observation)
        self.action_space = _box(action)
        self._seeded = False

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        if seed is None and not self._seeded:
            seed = int(self.np_random.integers(0, 2**63 - 1))
        if seed is not None:
            self._seeded = True
        obs = self._env.reset(None if seed is None else int(seed) % 2**64)
        return np.asarray(obs, dtype=np.float32), {}

    def step(self, action):
        action = np.asarray(action, dtype=np.float32).reshape(-1)
        obs, reward, cost, terminated, truncated = self._env.step(action.tolist())
        return np.asarray(obs, dtype=np.float32), float(reward), terminated, truncated, {"cost": cost}

    def rollout(self, seed: int, actions) -> list:
        """The episode from ``reset(seed=seed)`` under ``actions``, stepped
        wholly in Rust: ``(obs, reward, cost, terminated, truncated)`` per
        step, the reset first. A check on this wrapper's own loop."""
        return self._env.rollout(int(seed), [list(map(float, a)) for a in actions])


def _limit(task: str) -> Optional[Dict[str, Any]]:
    limit = _aec.NativeEnv(json.dumps({"type": task})).cost_limit()
    if limit is None:
        return None
    value, kind, gamma = limit
    return {"limit": value, "kind": kind, "gamma": gamma}


def register() -> None:
    """Registers the ids of :data:`TASKS` with gymnasium (again is a no-op)."""
    for env_id, task in TASKS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(
                env_id,
                entry_point="aec.envs:NativeEnv",
                kwargs={"task": task, "cost_limit": _limit(task)},
            )


register()
