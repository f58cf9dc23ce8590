"""The toolkit's figure of one bench/ppo/run measurement: the median over
log rows after the first of `perf/steps_per_s` (a row per rollout: its env
steps and its update), from a run's metrics.csv.

    python bench/ppo/ours.py RUN_DIR TASK N
"""

import csv
import json
import statistics
import sys

run, task, n = sys.argv[1], sys.argv[2], int(sys.argv[3])
rows = list(csv.DictReader(open(f"{run}/metrics.csv")))
rates = [float(r["perf/steps_per_s"]) for r in rows if r.get("perf/steps_per_s")][1:]
# The final row repeats the last step for the final evaluation: no rate.
figure = {
    "name": f"toolkit PPO-Lagrangian {task}, N = {n}",
    "unit": "steps/s",
    "median": statistics.median(rates),
    "min": min(rates),
    "max": max(rates),
    "repetitions": len(rates),
}
print(f"{figure['name']}: {figure['median']:.0f} steps/s", file=sys.stderr)
json.dump(figure, sys.stdout)
