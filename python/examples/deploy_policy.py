"""Train SACLag on point_run, export its policy, and run it without the
toolkit: with onnxruntime and with torch.jit.load. Run from the repository
root:

    .venv/bin/python python/examples/deploy_policy.py
"""

import os

import numpy as np

import aec

# ANCHOR: export
# The book's tests run this file with a small budget.
steps = int(os.environ.get("AEC_EXAMPLE_STEPS", 20_000))
run = aec.train(
    "examples/configs/point_run/saclag.yaml",
    {"train.steps": steps, "train.warmup_steps": steps // 10, "train.eval_every": steps // 2},
    out="runs/deploy",
    quiet=True,
)["run_dir"]
exported = aec.export(run, onnx="policy.onnx", torchscript="policy.pt", gaussian=True)
for port in exported["inputs"] + exported["outputs"]:
    print(port["name"], port["shape"])
# ANCHOR_END: export

# ANCHOR: deploy
import onnxruntime
import torch

# Observations the policy meets on its task, and the toolkit's own actions.
obs = np.asarray(aec.policy_observations(run, 1000), dtype=np.float32)
expected = np.asarray(aec.policy_actions(run, obs.tolist()), dtype=np.float32)

session = onnxruntime.InferenceSession("policy.onnx")
action, mean, log_std = session.run(None, {"obs": obs})

module = torch.jit.load("policy.pt")
with torch.no_grad():
    traced_action, traced_mean, traced_log_std = module(torch.from_numpy(obs))

print(f"onnxruntime against the toolkit: {np.abs(action - expected).max():.1e}")
print(f"torch.jit.load against the toolkit: {np.abs(traced_action.numpy() - expected).max():.1e}")
print(f"a stochastic action: {np.tanh(mean[0] + np.exp(log_std[0]) * np.random.default_rng(0).normal(size=mean.shape[1]))}")
# ANCHOR_END: deploy
