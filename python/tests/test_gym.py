"""Gymnasium and Safety-Gymnasium tasks trained from the Python package's
own venv (numpy 2), their envs in worker processes that run the gym
stack's Python (numpy 1.23): every task of the paper, as shipped."""

from __future__ import annotations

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
