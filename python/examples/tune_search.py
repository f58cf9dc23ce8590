"""Search the PID-Lagrangian and AEC gains of AECSAC on point_run with Ray
Tune and ASHA, and print the best configuration. Start a Ray cluster on
loopback first, then run this from the repository root with the same
environment (the book's "From Python" chapter gives the commands):

    export RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER=0 RAY_AUTH_MODE=disabled
    .venv/bin/ray start --head --node-ip-address=127.0.0.1 --port=6379 --include-dashboard=false
    RAY_ADDRESS=127.0.0.1:6379 .venv/bin/python python/examples/tune_search.py
"""

import os

# Read when ray is imported: without it, Ray turns a loopback address into
# the machine's outward one (and connects there).
os.environ.setdefault("RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER", "0")

import ray  # noqa: E402
from ray import tune  # noqa: E402
from ray.tune.schedulers import ASHAScheduler  # noqa: E402

import aec.tune  # noqa: E402

# The book's tests run this file with a small budget and two trials.
steps = int(os.environ.get("AEC_EXAMPLE_STEPS", 30_000))
trials = int(os.environ.get("AEC_EXAMPLE_TRIALS", 16))
storage = os.path.abspath(os.environ.get("AEC_EXAMPLE_STORAGE", "runs/tune"))

# Workers' output stays in Ray's session logs: a worker that Tune retires
# when it removes a finished trial's resources is sent SIGTERM, and its
# interpreter may print the resulting SystemExit as "Exception ignored".
ray.init(address=os.environ.get("RAY_ADDRESS", "auto"), log_to_driver=False)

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
ray.shutdown()
