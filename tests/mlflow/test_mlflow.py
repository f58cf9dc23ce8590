"""The MLflow tracker against a real `mlflow server` (scripts/test-mlflow-server),
read back through MLflow's own Python client.

Run by scripts/test with .venv-mlflow's Python:
    AEC_BIN=target/debug/aec .venv-mlflow/bin/python -m pytest -q tests/mlflow
"""

import csv
import json
import math
import os
import subprocess
import time
from pathlib import Path

import pytest
import yaml
from mlflow.tracking import MlflowClient

ROOT = Path(__file__).resolve().parents[2]
AEC = os.environ.get("AEC_BIN", str(ROOT / "target/debug/aec"))
SERVER = ROOT / "scripts/test-mlflow-server"
PRESET = ROOT / "examples/configs/point_goal/sac.yaml"

# A short SAC run on 20-step point_goal episodes, logging every 100 steps.
SMALL = [
    "--set", "train.warmup_steps=200", "--set", "train.eval_every=200",
    "--set", "train.eval_episodes=1", "--set", "train.log_every=100",
    "--set", "env.max_episode_steps=20", "--set", "agent.batch_size=32",
    "--set", "train.threads=1",
]


class Server:
    """An mlflow server in its own folder; restartable on the same port."""

    def __init__(self, folder):
        self.folder = folder
        self.port = None

    def start(self):
        args = [str(SERVER), "start", str(self.folder)]
        if self.port:
            args.append(str(self.port))
        out = subprocess.run(args, check=True, capture_output=True, text=True)
        self.uri = out.stdout.strip().splitlines()[-1]
        self.port = int(self.uri.rsplit(":", 1)[1])
        return self

    def stop(self):
        subprocess.run([str(SERVER), "stop", str(self.folder)], check=True)

    def client(self):
        return MlflowClient(tracking_uri=self.uri)


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    s = Server(tmp_path_factory.mktemp("mlflow-server")).start()
    yield s
    s.stop()


def aec(*args, env=None, check=True):
    out = subprocess.run([AEC, *args], capture_output=True, text=True, env=env)
    if check:
        assert out.returncode == 0, out.stdout + out.stderr
    return out


def train(run, uri, *extra, steps=400):
    return aec(
        "train", str(PRESET), "--out", str(run), "--quiet", *SMALL,
        "--set", f"train.steps={steps}",
        "--set", "train.trackers=[csv, tensorboard, mlflow]",
        "--set", f"train.mlflow.tracking_uri={uri}", *extra,
    )


def csv_histories(run):
    """Per column of metrics.csv, its filled cells as [(step, value)]."""
    with open(run / "metrics.csv") as f:
        rows = list(csv.DictReader(f))
    out = {}
    for row in rows:
        for key, cell in row.items():
            if key != "step" and cell != "":
                out.setdefault(key, []).append((int(row["step"]), float(cell)))
    return out


def flatten(prefix, value, out):
    if isinstance(value, dict) and value:
        for k, v in value.items():
            flatten(f"{prefix}.{k}" if prefix else str(k), v, out)
    else:
        out[prefix] = value
    return out


def same_param(logged, value):
    """A parameter as logged against the config's value: numbers compare as
    numbers, strings as themselves, the rest as JSON."""
    if isinstance(value, bool) or value is None:
        return logged == json.dumps(value)
    if isinstance(value, (int, float)):
        return math.isclose(float(logged), float(value), rel_tol=0, abs_tol=0)
    if isinstance(value, str):
        return logged == value
    return json.loads(logged) == value


def the_run(client, experiment, name):
    exp = client.get_experiment_by_name(experiment)
    assert exp is not None, f"no experiment {experiment!r}"
    runs = client.search_runs([exp.experiment_id], filter_string=f"attributes.run_name = '{name}'")
    assert len(runs) == 1, [r.info.run_name for r in runs]
    return runs[0]


def check_histories(client, run_id, run_dir, timing=True):
    """Every metric of metrics.csv has the CSV's history in MLflow, each step
    once (without `timing`, perf/steps_per_s only at the CSV's steps: a run
    killed and resumed measures its speed anew)."""
    histories = csv_histories(run_dir)
    assert len(histories) > 5
    for key, expected in histories.items():
        got = sorted((m.step, m.value) for m in client.get_metric_history(run_id, key))
        if key == "perf/steps_per_s" and not timing:
            assert [s for s, _ in got] == [s for s, _ in expected], key
            continue
        assert got == expected, key


def test_a_run_logs_its_config_every_row_its_summary_and_files(server, tmp_path):
    run = tmp_path / "single"
    train(run, server.uri, "--set", "train.mlflow.experiment=single",
          "--set", "train.mlflow.tags={team: lab}")
    client = server.client()
    mlflow_run = the_run(client, "single", "single")
    state = json.loads((run / "mlflow.json").read_text())
    assert state["run_id"] == mlflow_run.info.run_id
    assert mlflow_run.info.status == "FINISHED"

    config = flatten("", yaml.safe_load((run / "config.yaml").read_text()), {})
    params = mlflow_run.data.params
    assert set(params) == set(config)
    for key, value in config.items():
        assert same_param(params[key], value), (key, params[key], value)

    check_histories(client, mlflow_run.info.run_id, run)
    summary = json.loads((run / "summary.json").read_text())
    metrics = mlflow_run.data.metrics
    assert metrics["summary/eval/return_mean"] == summary["eval"]["return_mean"]
    assert metrics["summary/steps"] == 400

    tags = mlflow_run.data.tags
    assert tags["team"] == "lab"
    assert tags["aec.run_dir"] == str(run)
    artifacts = sorted(a.path for a in client.list_artifacts(mlflow_run.info.run_id))
    assert artifacts == ["config.yaml", "summary.json"]
    local = client.download_artifacts(mlflow_run.info.run_id, "summary.json", str(tmp_path))
    assert Path(local).read_text() == (run / "summary.json").read_text()


def test_a_grid_groups_its_runs_in_one_experiment_with_their_tags(server, tmp_path):
    grid = tmp_path / "tracked.yaml"
    sets = "\n".join(
        f"  {SMALL[i + 1].split('=')[0]}: {SMALL[i + 1].split('=')[1]}" for i in range(0, len(SMALL), 2)
    )
    grid.write_text(
        f"configs: {ROOT / 'examples/configs'}\n"
        "tasks: [point_goal]\nalgorithms: [sac]\nseeds: [0, 1]\n"
        f"set:\n{sets}\n  train.steps: 300\n  train.trackers: [csv, mlflow]\n"
    )
    env = dict(os.environ, MLFLOW_TRACKING_URI=server.uri)
    aec("grid", str(grid), "--out", str(tmp_path / "grids/tracked"), "--workers", "2", env=env)
    client = server.client()
    for seed in (0, 1):
        r = the_run(client, "tracked", f"point_goal/sac/seed{seed}")
        assert r.info.status == "FINISHED"
        tags = r.data.tags
        assert (tags["aec.grid"], tags["aec.task"], tags["aec.algorithm"]) == ("tracked", "point_goal", "sac")
        assert tags["aec.seed"] == str(seed)
        check_histories(client, r.info.run_id, tmp_path / f"grids/tracked/point_goal/sac/seed{seed}")


def wait_for(what, ready, timeout=120):
    deadline = time.time() + timeout
    while time.time() < deadline:
        if ready():
            return
        time.sleep(0.2)
    raise AssertionError(f"timed out waiting for {what}")


def last_step(run):
    try:
        return json.loads((run / "mlflow.json").read_text()).get("last_step") or 0
    except (OSError, ValueError):
        return 0


def test_a_server_that_stops_mid_run_neither_stops_the_run_nor_loses_its_rows(tmp_path):
    server = Server(tmp_path / "server").start()
    run = tmp_path / "run"
    try:
        training = subprocess.Popen(
            [AEC, "train", str(PRESET), "--out", str(run), "--quiet", *SMALL,
             "--set", "train.steps=3000", "--set", "train.checkpoint_every=500",
             "--set", "train.trackers=[csv, mlflow]",
             "--set", f"train.mlflow.tracking_uri={server.uri}", "--pause-at", "2500"],
            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        )
        wait_for("the server to hold a few rows", lambda: last_step(run) >= 300)
        server.stop()
        started = time.time()
        out, err = training.communicate(timeout=300)
        assert training.returncode == 0, out + err
        # The run went on to its pause, the server down, and said what it kept.
        assert "stopped at step 2500" in err, err
        assert "were not sent to" in err and "metrics.csv" in err, err
        with open(run / "metrics.csv") as f:
            assert [int(r["step"]) for r in csv.DictReader(f)][-1] == 2500
        sent = last_step(run)
        assert 300 <= sent < 2500
        assert time.time() - started < 120

        # The server back on its port: the resumed run continues the same
        # MLflow run, sends the rows it missed from metrics.csv, and ends it.
        server.start()
        run_id = json.loads((run / "mlflow.json").read_text())["run_id"]
        resumed = aec("resume", str(run), "--quiet")
        assert "not sent" not in resumed.stderr, resumed.stderr
        client = server.client()
        r = client.get_run(run_id)
        assert r.info.status == "FINISHED"
        assert json.loads((run / "mlflow.json").read_text())["run_id"] == run_id
        check_histories(client, run_id, run)
    finally:
        server.stop()


def test_a_run_killed_after_sending_past_its_checkpoint_resumes_without_duplicates(server, tmp_path):
    run = tmp_path / "killed"
    training = subprocess.Popen(
        [AEC, "train", str(PRESET), "--out", str(run), "--quiet", *SMALL,
         "--set", "train.steps=3000", "--set", "train.checkpoint_every=1000",
         "--set", "train.trackers=[csv, mlflow]",
         "--set", f"train.mlflow.tracking_uri={server.uri}"],
        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
    )
    try:
        # Killed with rows past its checkpoint of step 1000 on the server.
        wait_for("rows past the checkpoint", lambda: last_step(run) >= 1300
                 and (run / "checkpoints").is_dir() and any((run / "checkpoints").iterdir()))
    finally:
        training.kill()
        training.wait()
    held = json.loads((run / "mlflow.json").read_text())
    assert held["rows"] >= 13
    aec("resume", str(run), "--quiet")
    client = server.client()
    assert client.get_run(held["run_id"]).info.status == "FINISHED"
    # Steps 1100 to the kill came again from the resumed run: sent once.
    check_histories(client, held["run_id"], run, timing=False)


def test_a_run_finishes_and_reports_when_the_server_is_gone(tmp_path):
    server = Server(tmp_path / "server").start()
    uri = server.uri
    server.stop()
    run = tmp_path / "run"
    started = time.time()
    out = train(run, uri)
    assert (run / "summary.json").exists()
    assert "were not sent to" in out.stderr and uri in out.stderr, out.stderr
    # The end waits a bounded time for the server, no more.
    assert time.time() - started < 60
