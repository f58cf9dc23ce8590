"""aec.tune against a real Ray cluster, started on loopback for this module."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest

ray = pytest.importorskip("ray")
from ray import tune  # noqa: E402
from ray.tune.schedulers import ASHAScheduler  # noqa: E402

import aec.tune  # noqa: E402
from conftest import PRESET, TINY  # noqa: E402

def test_trials_ask_for_train_threads_cpus():
    assert aec.tune.trainable(PRESET, {"train.threads": 2}).default_resource_request({}).required_resources == {
        "CPU": 2
    }
    with pytest.raises(aec.ConfigError, match="train.stepz"):
        aec.tune.trainable(PRESET, {"train.stepz": 2})


def test_a_two_trial_search_completes_and_asha_stops_the_worse_trial_early(ray_cluster, tmp_path):
    budget = {**TINY, "train.steps": 1500}  # evaluations at 300, 600, 900, 1200 and the final one
    scheduler = ASHAScheduler(max_t=5, grace_period=1, reduction_factor=2)
    tuner = tune.Tuner(
        aec.tune.trainable(PRESET, budget),
        # The logged limit is the metric, so that which trial is worse is
        # certain; one trial at a time, so that the second meets the first's
        # results at ASHA's first rung.
        param_space={"env.cost.limit": tune.grid_search([10.0, 5.0])},
        tune_config=tune.TuneConfig(
            metric="constraint/limit", mode="max", scheduler=scheduler, max_concurrent_trials=1
        ),
        run_config=tune.RunConfig(storage_path=str(tmp_path), name="search", verbose=0),
    )
    results = tuner.fit()
    assert results.num_errors == 0, [r.error for r in results]
    by_limit = {r.config["env.cost.limit"]: r for r in results}

    full, stopped = by_limit[10.0], by_limit[5.0]
    assert full.metrics["training_iteration"] == 5
    assert full.metrics["step"] == 1500
    full_run = Path(full.path) / aec.tune.RUN_FOLDER
    summary = json.loads((full_run / "summary.json").read_text())
    assert summary["steps"] == 1500
    assert full.metrics["eval/return"] == pytest.approx(summary["eval"]["return_mean"])

    # ASHA stopped the other at its first result; its run wrote a checkpoint.
    assert stopped.metrics["training_iteration"] == 1
    assert stopped.metrics["step"] == 300
    stopped_run = Path(stopped.path) / aec.tune.RUN_FOLDER
    assert not (stopped_run / "summary.json").exists()
    assert [p.name for p in (stopped_run / "checkpoints").iterdir() if p.name.startswith("step")]
    assert (stopped_run / "config.yaml").read_text().count("limit: 5.0") == 1


DRIVER = """
import signal, sys
# Started from a background job, the driver inherits SIGINT ignored, and
# Python then installs no KeyboardInterrupt handler: put Python's own back.
signal.signal(signal.SIGINT, signal.default_int_handler)
import ray
from ray import tune
import aec.tune
ray.init(address=sys.argv[1], logging_level="ERROR")
overrides = {**__import__("json").loads(sys.argv[3]), "train.steps": 1_000_000}
tuner = tune.Tuner(
    aec.tune.trainable(sys.argv[2], overrides),
    param_space={"seed": tune.grid_search([1, 2])},
    run_config=tune.RunConfig(storage_path=sys.argv[4], name="restored", verbose=0),
)
tuner.fit()
"""


def test_an_interrupted_search_restored_resumes_each_run_from_its_checkpoint(ray_cluster, tmp_path):
    import signal
    import subprocess
    import sys
    import time

    from conftest import logged_rows

    # A driver whose trials would run for hours, interrupted once both
    # trials have logged rows: Tune stops the trials, whose runs write their
    # checkpoints.
    driver = subprocess.Popen(
        [sys.executable, "-c", DRIVER, ray_cluster, str(PRESET), json.dumps(TINY), str(tmp_path)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 180
    while True:
        logs = list(tmp_path.glob("restored/*/run/metrics.csv"))
        if len(logs) == 2 and all(len(p.read_text().splitlines()) > 4 for p in logs):
            break
        assert driver.poll() is None, driver.stderr.read()
        assert time.monotonic() < deadline, "the trials logged nothing in 180 s"
        time.sleep(0.2)
    driver.send_signal(signal.SIGINT)
    driver.communicate(timeout=180)
    for log in logs:
        assert list((log.parent / "checkpoints").iterdir()), log.parent

    # Restored with a budget the runs can finish: each continues its run.
    budget = {**TINY, "train.steps": 2000}
    tuner = tune.Tuner.restore(
        str(tmp_path / "restored"),
        trainable=aec.tune.trainable(PRESET, budget),
        resume_unfinished=True,
    )
    results = tuner.fit()
    assert results.num_errors == 0, [r.error for r in results]
    for result in results:
        run = Path(result.path) / aec.tune.RUN_FOLDER
        assert json.loads((run / "summary.json").read_text())["steps"] == 2000
        whole = tmp_path / f"whole-{result.config['seed']}"
        aec.train(PRESET, {**budget, "seed": result.config["seed"]}, out=whole, quiet=True)
        assert logged_rows(run) == logged_rows(whole)


def test_every_listener_of_the_tests_ray_cluster_is_on_loopback(ray_cluster):
    import subprocess

    # While a driver (this process) is connected: the GCS, the raylet's
    # servers, the agents, the workers and the driver's own core worker.
    ray_names = ("gcs_server", "raylet", "ray::", "ray_")
    listening = subprocess.run(["ss", "-ltnpH"], capture_output=True, text=True, check=True).stdout
    ours = [
        line for line in listening.splitlines()
        if any(name in line for name in ray_names) or f"pid={os.getpid()}," in line
    ]
    names = " ".join(ours)
    assert "gcs_server" in names and "raylet" in names, listening
    port = ray_cluster.rsplit(":", 1)[1]
    assert any(f":{port} " in line and "gcs_server" in line for line in ours), listening
    for line in ours:
        local = line.split()[3]
        assert local.rsplit(":", 1)[0] in ("127.0.0.1", "[::ffff:127.0.0.1]", "[::1]"), line
