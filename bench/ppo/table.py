"""The table of bench/ppo/run: each side's steps/s per task and N (the
median over repetitions of each repetition's median), and the toolkit's
over SB3's.

    python bench/ppo/table.py FIGURES.json
"""

import json
import re
import statistics
import sys

figures = json.load(open(sys.argv[1]))
sides = {}
for f in figures:
    m = re.match(r"(toolkit PPO-Lagrangian|SB3 PPO) (\S+), N = (\d+)$", f["name"])
    sides.setdefault((m.group(2), int(m.group(3))), {}).setdefault(m.group(1), []).append(f["median"])

print("| task | N | toolkit PPO-Lagrangian steps/s | SB3 PPO steps/s | toolkit / SB3 |")
print("|---|---|---|---|---|")
for (task, n) in sorted(sides, key=lambda k: (k[0] != "point_goal", k[1])):
    ours = sides[(task, n)]["toolkit PPO-Lagrangian"]
    theirs = sides[(task, n)]["SB3 PPO"]
    a, b = statistics.median(ours), statistics.median(theirs)
    spread = lambda xs: f"{statistics.median(xs):.0f} ({min(xs):.0f}–{max(xs):.0f})"
    print(f"| {task} | {n} | {spread(ours)} | {spread(theirs)} | {a / b:.2f} |")
