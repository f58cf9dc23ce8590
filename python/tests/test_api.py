"""The Python API against the CLI: same runs, same files, same messages."""

from __future__ import annotations

import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest
import yaml

import aec
from conftest import PRESET, ROOT, TINY, as_set_args, logged_rows


def cli(aec_bin: Path, *args: str, env: dict | None = None) -> subprocess.CompletedProcess:
    return subprocess.run(
        [str(aec_bin), *args], capture_output=True, text=True, cwd=ROOT, env=env
    )


def test_a_seeded_run_from_python_logs_what_the_same_run_from_the_cli_logs(tmp_path, aec_bin):
    summary = aec.train(PRESET, overrides=TINY, out=tmp_path / "py", quiet=True)
    done = cli(aec_bin, "train", str(PRESET), *as_set_args(TINY), "--out", str(tmp_path / "cli"), "--quiet")
    assert done.returncode == 0, done.stderr
    assert logged_rows(tmp_path / "py") == logged_rows(tmp_path / "cli")
    from_cli = json.loads(done.stdout)
    assert summary["eval"] == from_cli["eval"]
    assert summary["run_dir"] == str(tmp_path / "py")
    assert (tmp_path / "py/config.yaml").read_text() == (tmp_path / "cli/config.yaml").read_text()


def test_an_on_policy_agent_trains_from_python_as_from_the_cli_and_its_callback_sees_its_multiplier(
    tmp_path, aec_bin
):
    preset = ROOT / "examples/configs/point_circle/ppolag.yaml"
    short = {
        "train.steps": 4096,
        "train.eval_every": 2048,
        "train.eval_episodes": 1,
        "agent.rollout_steps": 1024,
        "agent.epochs": 2,
    }
    seen = []
    summary = aec.train(
        preset,
        overrides=short,
        out=tmp_path / "py",
        quiet=True,
        callback=lambda step, metrics: seen.append((step, metrics)),
    )
    done = cli(aec_bin, "train", str(preset), *as_set_args(short), "--out", str(tmp_path / "cli"), "--quiet")
    assert done.returncode == 0, done.stderr
    assert logged_rows(tmp_path / "py") == logged_rows(tmp_path / "cli")
    assert summary["steps"] == 4096
    # The evaluation between rows sees the means of the two rollout
    # updates so far, the multiplier's included; the final one, the final
    # evaluation's row.
    assert [step for step, _ in seen] == [2048, 4096]
    assert "constraint/beta" in seen[0][1] and "constraint/jc_estimate" in seen[0][1]
    assert all("eval/stochastic_cost" in metrics for _, metrics in seen)


def test_a_config_dict_trains_the_run_its_file_trains(tmp_path):
    as_dict = yaml.safe_load(PRESET.read_text())
    aec.train(PRESET, overrides=TINY, out=tmp_path / "file", quiet=True)
    aec.train(as_dict, overrides=TINY, out=tmp_path / "dict", quiet=True)
    assert logged_rows(tmp_path / "file") == logged_rows(tmp_path / "dict")


def test_overrides_as_a_dict_or_as_key_value_strings_resolve_alike():
    as_dict = aec.resolve(PRESET, {"train.steps": 1234, "agent.cost_critic.reducer": {"type": "max"}})
    as_list = aec.resolve(PRESET, ["train.steps=1234", "agent.cost_critic.reducer={type: max}"])
    assert as_dict == as_list
    assert as_dict["train"]["steps"] == 1234
    assert as_dict["agent"]["cost_critic"]["reducer"] == {"type": "max"}
    assert aec.resolve()["agent"]["type"] == "sac"  # the embedded default, AECSAC


def test_the_callback_sees_every_evaluation_by_the_csv_names_and_false_stops_with_a_checkpoint(
    tmp_path, aec_bin
):
    seen = []

    def stop_at_the_second(step, metrics):
        seen.append((step, dict(metrics)))
        return len(seen) < 2

    run = tmp_path / "stopped"
    outcome = aec.train(PRESET, overrides=TINY, out=run, callback=stop_at_the_second, quiet=True)
    assert [step for step, _ in seen] == [300, 600]
    assert outcome["stopped_at_step"] == 600
    assert Path(outcome["checkpoint"]).exists()
    header = (run / "metrics.csv").read_text().splitlines()[0].split(",")
    for _, metrics in seen:
        assert "eval/return" in metrics and "eval/stochastic_cost" in metrics
        assert set(metrics) <= set(header)
        assert all(isinstance(v, float) for v in metrics.values())

    # Resumed, the run logs exactly what the uninterrupted CLI run logs.
    later = []
    finished = aec.resume(run, callback=lambda step, m: later.append(step), quiet=True)
    assert later == [900]
    assert finished["steps"] == 900
    done = cli(aec_bin, "train", str(PRESET), *as_set_args(TINY), "--out", str(tmp_path / "cli"), "--quiet")
    assert done.returncode == 0, done.stderr
    assert logged_rows(run) == logged_rows(tmp_path / "cli")


def test_a_run_releases_the_gil_for_other_python_threads(tmp_path):
    ticks = []
    running = threading.Event()
    running.set()

    def tick():
        while running.is_set():
            ticks.append(time.monotonic())
            time.sleep(0.01)

    ticker = threading.Thread(target=tick)
    ticker.start()
    try:
        started = time.monotonic()
        aec.train(PRESET, overrides=TINY, out=tmp_path / "run", quiet=True)
        ended = time.monotonic()
    finally:
        running.clear()
        ticker.join()
    during = [t for t in ticks if started < t < ended]
    # A run that held the GIL would leave the ticker no turn until it returned.
    assert len(during) >= 0.5 * (ended - started) / 0.01, (len(during), ended - started)


def test_an_exception_in_the_callback_stops_the_run_with_a_checkpoint_and_is_raised(tmp_path):
    def fail(step, metrics):
        raise LookupError("from the callback")

    with pytest.raises(LookupError, match="from the callback") as raised:
        aec.train(PRESET, overrides=TINY, out=tmp_path / "run", callback=fail, quiet=True)
    assert any("aec.resume" in note for note in raised.value.__notes__)
    assert list((tmp_path / "run/checkpoints").iterdir())


def test_evaluate_plugins_and_theory_return_what_the_cli_prints(tmp_path, aec_bin):
    run = tmp_path / "run"
    aec.train(PRESET, overrides=TINY, out=run, quiet=True)
    evaluation = aec.evaluate(run, episodes=2)
    done = cli(aec_bin, "eval", str(run), "--episodes", "2")
    assert done.returncode == 0, done.stderr
    assert evaluation == json.loads(done.stdout)

    # With a video: the same JSON as the CLI's, the same numbers as without.
    filmed = aec.evaluate(run, episodes=2, video=tmp_path / "two.gif", video_size=64)
    done = cli(aec_bin, "eval", str(run), "--episodes", "2", "--video",
               str(tmp_path / "cli.gif"), "--video-size", "64")
    from_cli = json.loads(done.stdout)
    assert filmed["eval"] == evaluation["eval"] == from_cli["eval"]
    assert filmed["video"]["frames"] == from_cli["video"]["frames"] > 0
    assert (tmp_path / "two.gif").read_bytes()[:6] == b"GIF89a"

    listed = cli(aec_bin, "plugins", "--json")
    assert aec.plugins() == json.loads(listed.stdout)

    report = aec.theory(n=4, m=3, samples=2000, seed=7)
    done = cli(aec_bin, "theory", "--n", "4", "--m", "3", "--samples", "2000", "--seed", "7")
    assert report == json.loads(done.stdout)


def test_read_metrics_gives_the_csv_columns_as_lists_or_a_dataframe(tmp_path):
    run = tmp_path / "run"
    aec.train(PRESET, overrides=TINY, out=run, quiet=True)
    header = (run / "metrics.csv").read_text().splitlines()[0].split(",")
    columns = aec.read_metrics(run, as_pandas=False)
    assert list(columns) == header
    assert columns["step"][:3] == [100, 200, 300]
    assert columns["eval/return"][0] is None and columns["eval/return"][2] is not None

    import pandas

    frame = aec.read_metrics(run)
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == header
    assert frame["eval/return"].notna().sum() == 3  # at steps 300 and 600, and the final one
    assert frame["step"].dtype.kind == "i"


def error_text(aec_bin: Path, *args: str, env: dict | None = None) -> str:
    done = cli(aec_bin, *args, env=env)
    assert done.returncode != 0
    line = done.stderr.strip().splitlines()[-1]
    assert line.startswith("error: "), done.stderr
    return line[len("error: "):]


def test_errors_are_raised_by_kind_with_the_cli_text(tmp_path, aec_bin):
    with pytest.raises(aec.ConfigError) as raised:
        aec.train(PRESET, overrides={"train.stepz": 5}, out=tmp_path / "a", quiet=True)
    assert str(raised.value) == error_text(aec_bin, "train", str(PRESET), "--set", "train.stepz=5")
    assert isinstance(raised.value, ValueError)

    with pytest.raises(aec.ConfigError, match="unknown type `nope`"):
        aec.train({"agent": {"type": "nope"}, "env": {"type": "point_run"}}, quiet=True)

    # A gymnasium task whose Python environment is missing.
    gym = ROOT / "examples/configs/hopper_velocity/aecsac.yaml"
    env = {**os.environ, "AEC_GYM_VENV": str(tmp_path / "no-venv")}
    os.environ["AEC_GYM_VENV"] = env["AEC_GYM_VENV"]
    try:
        with pytest.raises(aec.EnvError) as raised:
            aec.train(gym, overrides={"train.steps": 10}, out=tmp_path / "gym", quiet=True)
    finally:
        del os.environ["AEC_GYM_VENV"]
    expected = error_text(
        aec_bin, "train", str(gym), "--set", "train.steps=10", "--out", str(tmp_path / "gym"), env=env
    )
    assert str(raised.value) == expected

    with pytest.raises(aec.NumericalFault, match=r"is NaN at step \d+") as raised:
        aec.train(
            PRESET,
            overrides={**TINY, "agent.reward_critic.ensemble.lr": 1e38},
            out=tmp_path / "nan",
            quiet=True,
        )
    assert isinstance(raised.value, ArithmeticError)
    # The way on, if any, is a Python call, not the CLI's command.
    assert "`aec resume" not in str(raised.value), str(raised.value)

    with pytest.raises(aec.RunError) as raised:
        aec.resume(tmp_path)
    assert str(raised.value) == error_text(aec_bin, "resume", str(tmp_path))


def test_errors_name_the_python_arguments_not_the_cli_flags(tmp_path):
    run = tmp_path / "run"
    aec.train(PRESET, overrides=TINY, out=run, quiet=True)
    with pytest.raises(aec.RunError) as raised:
        aec.resume(run)
    said = str(raised.value)
    assert "overrides={'train.steps': N}" in said, said
    assert "--set" not in said, said
    with pytest.raises(aec.AecError) as raised:
        aec.train(PRESET, overrides=TINY, out=run, quiet=True)
    said = str(raised.value)
    assert "choose another `out=`" in said and "--out" not in said, said
    with pytest.raises(aec.ConfigError) as raised:
        aec.train(run, quiet=True)
    said = str(raised.value)
    assert f"aec.resume({str(run)!r})" in said.replace('"', "'") and "aec.evaluate(" in said, said
    assert "`aec resume" not in said, said
    with pytest.raises(aec.ConfigError) as raised:
        aec.evaluate(run, policy="greedy")
    assert "expected `stochastic`" in str(raised.value), str(raised.value)
    assert aec.evaluate(run, episodes=1)["policy"] == "stochastic"


# A process started in the background of a non-interactive shell inherits
# SIGINT ignored, and Python then installs no KeyboardInterrupt handler: the
# child puts Python's own back, as an interactive session has it.
SCRIPT = """
import signal, sys, aec
signal.signal(signal.SIGINT, signal.default_int_handler)
aec.train(sys.argv[1], overrides={"train.steps": 1_000_000, "train.warmup_steps": 300,
          "train.log_every": 100, "env.max_episode_steps": 200}, out=sys.argv[2], quiet=True)
"""


def test_ctrl_c_writes_a_checkpoint_then_raises_keyboard_interrupt(tmp_path):
    run = tmp_path / "run"
    child = subprocess.Popen(
        [sys.executable, "-c", SCRIPT, str(PRESET), str(run)],
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120
    while not (run / "metrics.csv").exists() or len((run / "metrics.csv").read_text().splitlines()) < 3:
        assert child.poll() is None, child.stderr.read()
        assert time.monotonic() < deadline, "the run logged nothing in 120 s"
        time.sleep(0.1)
    child.send_signal(signal.SIGINT)
    _, stderr = child.communicate(timeout=120)
    assert "KeyboardInterrupt" in stderr, stderr
    assert "aec.resume(" in stderr, stderr
    assert child.returncode != 0
    checkpoints = list((run / "checkpoints").iterdir())
    assert checkpoints, stderr
    stopped_at = int(re.search(r"the run stopped at step (\d+)", stderr).group(1))
    # The stopped run continues from its checkpoint, here to a nearer end.
    finished = aec.resume(run, overrides={"train.steps": stopped_at + 100}, quiet=True)
    assert finished["steps"] == stopped_at + 100
