"""The table of bench/vector/run: steps/s of each vector env at each N, and
the toolkit's over each peer's, from `aec bench --vector-envs --json` and
peers.py's JSON.

    python bench/vector/table.py OURS.json THEIRS.json
"""

import json
import re
import sys

ours = json.load(open(sys.argv[1]))["figures"]
theirs = json.load(open(sys.argv[2]))["figures"]


def by_task_and_n(figures, prefix):
    found = {}
    for f in figures:
        m = re.match(rf"{re.escape(prefix)} (.+), N = (\d+)$", f["name"])
        if m:
            task = "Hopper-v4" if "Hopper" in m.group(1) else "point_goal"
            found[(task, int(m.group(2)))] = f
    return found


def rate(f):
    """A median with its repetitions' range, in steps/s."""
    return f"{f['median']:.0f} ({f['min']:.0f}–{f['max']:.0f})"


toolkit = by_task_and_n(ours, "vector env")
peers = {
    "AsyncVectorEnv": by_task_and_n(theirs, "gymnasium AsyncVectorEnv"),
    "SubprocVecEnv": by_task_and_n(theirs, "SB3 SubprocVecEnv"),
}
print(
    "| task | N | toolkit steps/s | AsyncVectorEnv steps/s | SubprocVecEnv steps/s "
    "| toolkit / Async | toolkit / Subproc |"
)
print("|---|---|---|---|---|---|---|")
for task, n in sorted(toolkit, key=lambda k: (k[0] != "Hopper-v4", k[1])):
    a = toolkit[(task, n)]
    b = peers["AsyncVectorEnv"][(task, n)]
    c = peers["SubprocVecEnv"][(task, n)]
    ratio_b = a["median"] / b["median"]
    ratio_c = a["median"] / c["median"]
    print(f"| {task} | {n} | {rate(a)} | {rate(b)} | {rate(c)} | {ratio_b:.2f} | {ratio_c:.2f} |")
