"""Run the book's grid from Python, tabulate it and draw its curves: the
same library code as `aec grid`, `aec table` and `aec plot`. Run from the
repository root after `cargo build -p aec-cli` (the grid's
workers are the `aec` binary):

    .venv/bin/python python/examples/grid_table_plot.py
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
if "AEC_EXAMPLE_EVAL_EPISODES" in os.environ:
    overrides["train.eval_episodes"] = int(os.environ["AEC_EXAMPLE_EVAL_EPISODES"])
binary = os.environ.get("AEC_BIN", "target/debug/aec")

grid = aec.grid(
    "examples/grids/book.yaml",
    overrides,
    out=os.environ.get("AEC_EXAMPLE_GRID", "grids/book-python"),
    workers=2,
    aec_binary=binary,
)
print(f"{grid['done']} of {grid['total']} runs done in {grid['dir']} ({grid['ran']} ran now)")

# Again: every run is done, so nothing runs.
again = aec.grid("examples/grids/book.yaml", overrides, out=grid["dir"], aec_binary=binary)
assert again["ran"] == 0

table = aec.table(grid["dir"], policy="stochastic")
print(table[["algorithm", "task", "seeds", "reward_mean", "cost_mean", "exceeds"]].to_string(index=False))

data = aec.plot(grid["dir"], os.path.join(grid["dir"], "curves.png"), tasks=["point_run"])
print(f"curves.png drawn (data {data})")
