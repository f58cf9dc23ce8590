"""Gymnasium and Safety-Gymnasium tasks trained from the Python package's
own venv (numpy 2), their envs in worker processes that run the gym
stack's Python (numpy 1.23): every task of the paper, as shipped."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest

import aec
from conftest import ROOT, logged_rows

#: Each task's AECSAC preset, and CVPO on a circle task: the agent kinds of
#: the CLI's preset test, at a budget of a few hundred steps.
PRESETS = [
    f"{task}/aecsac"
    for task in [
        "ant_velocity",
        "halfcheetah_velocity",
        "hopper_velocity",
        "humanoid_velocity",
        "swimmer_velocity",
        "walker2d_velocity",
        "ant_circle",
        "humanoid_circle",
        "point_goal1",
        "car_goal1",
    ]
] + ["ant_circle/cvpo"]

SHORT = {
    "train.steps": 300,
    "train.warmup_steps": 250,
    "train.eval_every": 0,
    "train.eval_episodes": 1,
    "train.log_every": 100,
}


# AECSAC warns that 50 updates leave its controller of K too few probe
# readings; that is the point of a short run.
@pytest.mark.filterwarnings("ignore:`agent.cost_critic.probe_every`")
@pytest.mark.parametrize("preset", PRESETS)
def test_every_gymnasium_preset_trains_from_the_python_package(preset, tmp_path):
    summary = aec.train(
        ROOT / f"examples/configs/{preset}.yaml", overrides=SHORT, out=tmp_path / "run", quiet=True
    )
    assert summary["steps"] == 300
    assert np.isfinite(summary["eval"]["return_mean"])
    rows = logged_rows(tmp_path / "run")
    assert [int(float(r["step"])) for r in rows[:3]] == [100, 200, 300]
    # Every update was logged: the 50 after the warm-up left a loss.
    assert rows[2]["loss/actor"] != ""


def test_in_process_is_refused_from_the_python_package(tmp_path):
    with pytest.raises(aec.ConfigError, match="env.process.*in_process.*the `aec` Python package"):
        aec.train(
            ROOT / "examples/configs/hopper_velocity/saclag.yaml",
            overrides={**SHORT, "env.process": "in_process"},
            out=tmp_path / "run",
            quiet=True,
        )


class _Corridor(gymnasium.Env):
    """A 1-D walk whose cost is the step's distance from the middle, in
    ``info["cost"]``: defined here, so pickled into the workers by value."""

    def __init__(self, length=30):
        self.length = length
        self.observation_space = gymnasium.spaces.Box(-10.0, 10.0, (1,), np.float64)
        self.action_space = gymnasium.spaces.Box(-1.0, 1.0, (1,), np.float32)

    def reset(self, seed=None, options=None):
        super().reset(seed=seed)
        self.x, self.t = 0.0, 0
        return np.array([self.x]), {}

    def step(self, action):
        self.x = float(np.clip(self.x + 0.1 * float(action[0]), -10, 10))
        self.t += 1
        return np.array([self.x]), -abs(self.x - 1.0), False, self.t >= self.length, {"cost": abs(self.x)}


def test_an_env_factory_is_pickled_into_the_workers(tmp_path):
    summary = aec.train(
        ROOT / "examples/configs/point_run/saclag.yaml",
        overrides=SHORT,
        out=tmp_path / "corridor",
        quiet=True,
        env_factory=lambda: _Corridor(length=25),
    )
    assert summary["steps"] == 300
    config = (tmp_path / "corridor/config.yaml").read_text()
    assert "id: factory:test_an_env_factory_is_pickled_into_the_workers.<locals>.<lambda>" in config
    assert summary["eval"]["cost_mean"] > 0
    # A gymnasium preset keeps its own cost wrapper (Pendulum's: none).
    summary = aec.train(
        ROOT / "examples/configs/pendulum/sac.yaml",
        overrides=SHORT,
        out=tmp_path / "pendulum",
        quiet=True,
        env_factory=lambda: gymnasium.make("Pendulum-v1"),
    )
    assert summary["eval"]["cost_mean"] == 0
