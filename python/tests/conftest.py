"""Shared fixtures: the repository, the `aec` binary, tiny run budgets."""

from __future__ import annotations

import csv
import os
import shutil
import socket
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Dict, List

import pytest

ROOT = Path(__file__).resolve().parents[2]
PRESET = ROOT / "examples/configs/point_run/saclag.yaml"

#: A run that updates, evaluates three times and checkpoints, in seconds.
TINY: Dict[str, object] = {
    "train.steps": 900,
    "train.warmup_steps": 300,
    "train.eval_every": 300,
    "train.eval_episodes": 1,
    "train.log_every": 100,
    "train.checkpoint_every": 300,
    "env.max_episode_steps": 200,
}


def as_set_args(overrides: Dict[str, object]) -> List[str]:
    """The same overrides as `aec train --set` arguments."""
    import json

    args: List[str] = []
    for key, value in overrides.items():
        args += ["--set", f"{key}={json.dumps(value)}"]
    return args


@pytest.fixture(scope="session")
def aec_bin() -> Path:
    """The CLI of the same checkout: `$AEC_BIN`, else target/debug/aec
    (built here when missing)."""
    given = os.environ.get("AEC_BIN")
    if given:
        return Path(given)
    path = ROOT / "target/debug/aec"
    if not path.exists():
        subprocess.run(["cargo", "build", "-p", "aec-cli"], cwd=ROOT, check=True)
    return path


def logged_rows(run_dir: Path) -> List[Dict[str, str]]:
    """metrics.csv without the columns that measure time (`perf/...`),
    which differ between any two runs."""
    with open(run_dir / "metrics.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    assert rows, f"{run_dir}/metrics.csv has no rows"
    return [{k: v for k, v in row.items() if not k.startswith("perf/")} for row in rows]


RAY = Path(sys.executable).with_name("ray")

# Ray (2.60) replaces a loopback node address by the machine's outward one,
# and then listens on every interface, unless this is 0; it is read when ray
# is imported, so it is set before any test imports it, and the drivers the
# tests start inherit it. Authentication off for the cluster and every
# driver alike, so that a token a local `ray.init()` once wrote in ~/.ray
# cannot set them apart.
LOOPBACK_ONLY = {"RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER": "0", "RAY_AUTH_MODE": "disabled"}
os.environ.update(LOOPBACK_ONLY)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="session")
def ray_cluster():
    """`ray start --head` on 127.0.0.1 with two CPUs, and this process
    connected to it; `ray stop` afterwards. Yields the cluster's address."""
    ray = pytest.importorskip("ray")
    temp = tempfile.mkdtemp(prefix="aecray", dir="/tmp")  # socket paths must stay short
    port = free_port()
    env = {**os.environ, **LOOPBACK_ONLY, "RAY_USAGE_STATS_ENABLED": "0"}
    start = [
        str(RAY), "start", "--head", "--node-ip-address=127.0.0.1", f"--port={port}",
        "--num-cpus=2", "--include-dashboard=false", "--disable-usage-stats", f"--temp-dir={temp}",
    ]
    subprocess.run(start, check=True, env=env, capture_output=True, text=True)
    address = f"127.0.0.1:{port}"
    try:
        ray.init(address=address, logging_level="ERROR")
        yield address
    finally:
        ray.shutdown()
        subprocess.run([str(RAY), "stop", "--force"], env=env, capture_output=True)
        shutil.rmtree(temp, ignore_errors=True)


