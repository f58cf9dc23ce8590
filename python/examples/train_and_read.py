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
    """Called after every evaluation, with the metrics.csv names."""
    print(f"step {step}: return {metrics['eval/return']:.1f}, cost {metrics['eval/discounted_cost']:.2f}")


seen = []


def stop_after_two(step, metrics):
    report(step, metrics)
    seen.append(step)
    return len(seen) < 2  # False stops the run with a checkpoint


stopped = aec.train("examples/configs/point_run/saclag.yaml", overrides, callback=stop_after_two, quiet=True)
print("stopped at step", stopped["stopped_at_step"], "in", stopped["run_dir"])

summary = aec.resume(stopped["run_dir"], callback=report, quiet=True)
print("final return", summary["eval"]["return_mean"], "cost limit met:", summary["cost_limit"]["met"])

metrics = aec.read_metrics(summary["run_dir"])  # a pandas DataFrame
evaluated = metrics.dropna(subset=["eval/return"])
print(evaluated[["step", "eval/return", "eval/discounted_cost", "constraint/beta"]].to_string(index=False))
