"""Merges the JSON figures of several bench runs into one file: figures of
the same name become one, whose median, min and max are over every run's
median (each run measures a figure once).

    python bench/vector/merge.py OUT.json IN.json ...
"""

import json
import statistics
import sys

samples = {}
for path in sys.argv[2:]:
    for figure in json.load(open(path))["figures"]:
        samples.setdefault(figure["name"], []).append(figure["median"])
figures = [
    {
        "name": name,
        "unit": "steps/s",
        "median": statistics.median(values),
        "min": min(values),
        "max": max(values),
        "repetitions": len(values),
        "samples": values,
    }
    for name, values in samples.items()
]
with open(sys.argv[1], "w") as out:
    json.dump({"figures": figures}, out, indent=1)
