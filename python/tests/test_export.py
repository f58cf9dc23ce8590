"""Exported policies against the toolkit: onnxruntime and torch.jit.load
give the agent's own deterministic actions on observations from the task."""

from __future__ import annotations

import shutil

import numpy as np
import onnxruntime
import pytest
import torch

import aec
from conftest import ROOT, TINY

TOLERANCE = 1e-5


@pytest.mark.parametrize("preset", ["saclag", "td3lag", "cvpo"])
def test_onnx_and_torchscript_give_the_toolkits_actions(tmp_path, preset):
    run = tmp_path / preset
    aec.train(ROOT / f"examples/configs/point_run/{preset}.yaml", overrides=TINY, out=run, quiet=True)
    gaussian = preset != "td3lag"
    report = aec.export(
        run, onnx=tmp_path / "policy.onnx", torchscript=tmp_path / "policy.pt", gaussian=gaussian
    )
    assert [o["name"] for o in report["outputs"]] == (
        ["action", "mean", "log_std"] if gaussian else ["action"]
    )
    obs = np.asarray(aec.policy_observations(run, 1000), dtype=np.float32)
    assert obs.shape == (1000, report["inputs"][0]["shape"][1])
    expected = np.asarray(aec.policy_actions(run, obs.tolist()), dtype=np.float32)

    session = onnxruntime.InferenceSession(str(tmp_path / "policy.onnx"))
    assert [i.name for i in session.get_inputs()] == ["obs"]
    by_onnx = session.run(None, {"obs": obs})
    assert np.abs(by_onnx[0] - expected).max() < TOLERANCE

    module = torch.jit.load(str(tmp_path / "policy.pt"))
    with torch.no_grad():
        out = module(torch.from_numpy(obs))
    by_torch = out[0] if gaussian else out
    assert np.abs(by_torch.numpy() - expected).max() < TOLERANCE
    if gaussian:
        # The two formats agree on the stochastic head too.
        for k in (1, 2):
            assert np.abs(out[k].numpy() - by_onnx[k]).max() < TOLERANCE
        low, high = report["action_low"], report["action_high"]
        assert (by_onnx[0] >= np.asarray(low) - 1e-6).all() and (by_onnx[0] <= np.asarray(high) + 1e-6).all()


def test_bad_exports_are_refused_with_what_is_wrong(tmp_path):
    run = tmp_path / "run"
    aec.train(ROOT / "examples/configs/point_run/saclag.yaml", overrides=TINY, out=run, quiet=True)
    with pytest.raises(aec.ConfigError, match=r"unknown export format `\.tflite`.*\.onnx"):
        aec.export(run, to=tmp_path / "policy.tflite")
    with pytest.raises(aec.ConfigError, match="nothing to export"):
        aec.export(run)
    with pytest.raises(aec.ConfigError, match="observation has 1 numbers"):
        aec.policy_actions(run, [[0.5]])
    with pytest.raises(aec.ConfigError, match="observations"):
        aec.policy_actions(run, [])
    td3 = tmp_path / "td3"
    aec.train(ROOT / "examples/configs/point_run/td3lag.yaml", overrides=TINY, out=td3, quiet=True)
    with pytest.raises(aec.ConfigError, match="deterministic"):
        aec.export(td3, onnx=tmp_path / "td3.onnx", gaussian=True)
    shutil.rmtree(run / "checkpoints")
    with pytest.raises(aec.RunError, match="checkpoint"):
        aec.export(run, onnx=tmp_path / "policy.onnx")
