"""Search the PID-Lagrangian and AEC gains of AECSAC on point_run with Ray
Tune and ASHA, and print the best configuration. Start a Ray cluster first
(`ray start --head --node-ip-address=127.0.0.1`), then from the repository
root:

    .venv/bin/python python/examples/tune_search.py
"""

import os

import ray
from ray import tune
from ray.tune.schedulers import ASHAScheduler

import aec.tune

# The book's tests run this file with a small budget and two trials.
steps = int(os.environ.get("AEC_EXAMPLE_STEPS", 30_000))
trials = int(os.environ.get("AEC_EXAMPLE_TRIALS", 16))
storage = os.path.abspath(os.environ.get("AEC_EXAMPLE_STORAGE", "runs/tune"))

ray.init(address=os.environ.get("RAY_ADDRESS", "auto"))

trainable = aec.tune.trainable(
    "examples/configs/point_run/aecsac.yaml",
    overrides={"train.steps": steps, "train.eval_every": steps // 6, "train.warmup_steps": steps // 15},
)
search_space = {
    # The PID-Lagrangian multiplier on the FCB estimate of J_c.
    "agent.cost_critic.multiplier.kp": tune.loguniform(0.01, 1.0),
    "agent.cost_critic.multiplier.ki": tune.loguniform(0.001, 0.1),
    # AEC's controller of K, on the probe's cost-critic bias.
    "agent.cost_critic.reducer.pid.kp": tune.uniform(0.5, 4.0),
    "agent.cost_critic.reducer.pid.ki": tune.uniform(0.0, 1.0),
}


def safe_return(result):
    """The return, less a penalty where the discounted cost exceeds its limit."""
    excess = max(0.0, result["eval/stochastic_discounted_cost"] - result["constraint/limit"])
    return result["eval/stochastic_return"] - 100.0 * excess


tuner = tune.Tuner(
    trainable,
    param_space=search_space,
    tune_config=tune.TuneConfig(
        metric="eval/stochastic_return",
        mode="max",
        num_samples=trials,
        scheduler=ASHAScheduler(grace_period=2, reduction_factor=2),
    ),
    run_config=tune.RunConfig(storage_path=storage, name="aecsac_point_run_gains", verbose=1),
)
results = tuner.fit()

# Rank the trials that kept the limit by return (ASHA ranked by return alone).
finished = [r for r in results if r.error is None and "eval/stochastic_return" in r.metrics]
best = max(finished, key=lambda r: safe_return(r.metrics))
print("best configuration:", best.config)
print(
    f"return {best.metrics['eval/stochastic_return']:.1f}, discounted cost "
    f"{best.metrics['eval/stochastic_discounted_cost']:.2f} (limit {best.metrics['constraint/limit']:g}), "
    f"run folder {best.path}/{aec.tune.RUN_FOLDER}"
)
