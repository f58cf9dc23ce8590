"""Steps/s of one run trained from Python against the same run from the
CLI, alternating, in one benchmark run: the binding should cost nothing per
step. From the repository root, after scripts/setup:

    .venv/bin/python python/bench/binding_overhead.py [--rounds 5] [--aec target/debug/aec]

prints a report in the format of `aec bench --json` (figures: each side's
steps/s and the per-round ratio, median, min and max over the rounds).

Compare only builds of one profile: the wheel of `scripts/setup` is a dev
build, as every build here (`--python-profile release` makes a release one,
to compare with a `cargo build --release` CLI).
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import tempfile
from pathlib import Path

import aec

ROOT = Path(__file__).resolve().parents[2]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--aec", default=str(ROOT / "target/debug/aec"), help="the CLI binary")
    parser.add_argument("--config", default=str(ROOT / "examples/configs/point_run/sac.yaml"))
    parser.add_argument("--steps", type=int, default=4000)
    args = parser.parse_args()
    overrides = {"train.steps": args.steps, "train.warmup_steps": args.steps // 4, "train.eval_every": 0}
    sets = [a for k, v in overrides.items() for a in ("--set", f"{k}={json.dumps(v)}")]

    speeds: dict[str, list[float]] = {"cli": [], "python": []}
    with tempfile.TemporaryDirectory() as scratch:
        for i in range(args.rounds):
            out = Path(scratch) / f"cli-{i}"
            done = subprocess.run(
                [args.aec, "train", args.config, *sets, "--out", str(out), "--quiet"],
                capture_output=True, text=True, check=True,
            )
            speeds["cli"].append(json.loads(done.stdout)["steps_per_s"])
            summary = aec.train(args.config, overrides, out=Path(scratch) / f"py-{i}", quiet=True)
            speeds["python"].append(summary["steps_per_s"])
    ratios = [p / c for p, c in zip(speeds["python"], speeds["cli"])]
    run = f"SAC on point_run, {args.steps} steps"

    def figure(name: str, unit: str, values: list[float]) -> dict:
        return {"name": name, "unit": unit, "threads": 1, "median": statistics.median(values),
                "min": min(values), "max": max(values), "repetitions": len(values)}

    # The format of `aec bench --json`, so that `aec quote` reads its figures.
    print(json.dumps({"figures": [
        figure(f"{run}: CLI", "steps/s", speeds["cli"]),
        figure(f"{run}: Python", "steps/s", speeds["python"]),
        figure(f"{run}: Python / CLI steps/s, per round", "ratio", ratios),
    ]}, indent=1))

if __name__ == "__main__":
    main()
