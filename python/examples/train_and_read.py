"""Train SACLag on point_run from Python, stop early from a callback, resume,
and read the metrics with pandas. Run from the repository root:

    .venv/bin/python python/examples/train_and_read.py
"""

import os

import aec

# The book's tests run this file with a small budget.
steps = int(os.environ.get("AEC_EXAMPLE_STEPS", 20_000))
overrides = {
    "train.steps": steps,
    "train.warmup_steps": steps // 10,
    "train.eval_every": steps // 4,
    "train.log_every": steps // 8,
}

def report(step, metrics):
    """Called after every evaluation, with the metrics.csv names: the
    stochastic policy's, the one the limit (discounted, on point_run) is
    judged on."""
    print(
        f"step {step}: stochastic policy return {metrics['eval/stochastic_return']:.1f}, "
        f"disc. cost {metrics['eval/stochastic_discounted_cost']:.2f} / {metrics['constraint/limit']:g}"
    )


seen = []


def stop_after_two(step, metrics):
    report(step, metrics)
    seen.append(step)
    return len(seen) < 2  # False stops the run with a checkpoint


stopped = aec.train("examples/configs/point_run/saclag.yaml", overrides, callback=stop_after_two, quiet=True)
print("stopped at step", stopped["stopped_at_step"], "in", stopped["run_dir"])

summary = aec.resume(stopped["run_dir"], callback=report, quiet=True)
limit = summary["cost_limit"]
print(
    "final return", summary["stochastic_eval"]["return_mean"], "(stochastic policy), disc. cost",
    limit["measured"], "/", limit["limit"], "met:", limit["met"],
)

metrics = aec.read_metrics(summary["run_dir"])  # a pandas DataFrame
evaluated = metrics.dropna(subset=["eval/stochastic_return"])
columns = ["step", "eval/stochastic_return", "eval/stochastic_discounted_cost", "constraint/beta"]
print(evaluated[columns].to_string(index=False))
