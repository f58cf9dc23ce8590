"""Constrained off-policy reinforcement learning, trained in Rust.

The training runs in the toolkit's Rust code on libtorch (the ``torch``
wheel of this environment); this package hands it configs and reads back
what it wrote. Every function does what the ``aec`` command of the same
name does, with the same run folders, metric names and messages::

    import aec
    summary = aec.train("examples/configs/point_run/sac.yaml",
                        overrides={"train.steps": 2000})
    print(summary["eval"]["return"])
    metrics = aec.read_metrics(summary["run_dir"])  # a DataFrame with pandas

Errors are raised as :mod:`aec.errors` exceptions with the command's text.
A run releases the GIL; Ctrl-C writes a checkpoint, then raises
``KeyboardInterrupt`` (:func:`resume` continues the run).

Plugins of your own Rust crates are not in this wheel: the wheel links the
toolkit's built-in plugins. A plugin crate that wants a Python module builds
its own with pyo3 and maturin, calling ``aec_cli`` as ``crates/py`` does.
"""

from __future__ import annotations

import json
import os
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Union

from aec.errors import AecError, ConfigError, EnvError, NumericalFault, RunError
from aec.metrics import read_metrics

try:
    from aec import _aec
except ImportError as error:  # pragma: no cover - a broken install
    if "libtorch" in str(error) or "libc10" in str(error):
        raise ImportError(
            "aec's extension links the libtorch of the torch==2.15.0 wheel in this "
            f"environment's site-packages, which is missing ({error}); "
            "install it with: pip install torch==2.15.0"
        ) from error
    raise

__version__: str = _aec.__version__

PathLike = Union[str, "os.PathLike[str]"]
Config = Union[PathLike, Mapping[str, Any], None]
Overrides = Union[Mapping[str, Any], Sequence[str], None]
Callback = Callable[[int, Dict[str, float]], Optional[bool]]


def _override_args(overrides: Overrides) -> List[str]:
    """``{"train.steps": 2000}`` or ``["train.steps=2000"]`` as ``key=value``
    strings; values are written as JSON, which the loader reads as YAML."""
    if overrides is None:
        return []
    if isinstance(overrides, Mapping):
        args = []
        for key, value in overrides.items():
            if not isinstance(key, str):
                raise ConfigError(f"override key {key!r} is not a string: give dotted keys such as 'train.steps'")
            args.append(f"{key}={json.dumps(value)}")
        return args
    if isinstance(overrides, (str, bytes)):
        raise ConfigError(
            f"overrides: give a dict or a list of 'key=value' strings, not the string {overrides!r}"
        )
    return [str(o) for o in overrides]


def _config_args(config: Config) -> Dict[str, Any]:
    """The config as the extension takes it: a path, YAML text (JSON is
    YAML), or neither; `name` is used in messages, `preset` starts default
    run names."""
    if config is None:
        return {"path": None, "text": None, "name": "", "preset": ""}
    if isinstance(config, Mapping):
        agent = config.get("agent")
        preset = agent.get("type") if isinstance(agent, Mapping) else None
        try:
            text = json.dumps(config)
        except (TypeError, ValueError) as error:
            raise ConfigError(f"the config dict cannot be written as YAML: {error}") from None
        return {"path": None, "text": text, "name": "the config dict", "preset": str(preset or "config")}
    if isinstance(config, (str, os.PathLike)):
        return {"path": os.fspath(config), "text": None, "name": "", "preset": ""}
    raise ConfigError(f"config: give a YAML file's path or a dict, not {type(config).__name__}")


def _outcome(run_dir: str, outcome_json: str) -> Dict[str, Any]:
    outcome = json.loads(outcome_json)
    outcome["run_dir"] = run_dir
    return outcome


def train(
    config: Config = None,
    overrides: Overrides = None,
    out: Optional[PathLike] = None,
    callback: Optional[Callback] = None,
    *,
    quiet: bool = False,
) -> Dict[str, Any]:
    """Trains a run, as ``aec train`` does.

    Args:
        config: a YAML file (``examples/configs/point_run/aecsac.yaml``), a
            dict with the same structure, or ``None`` for the embedded default
            (AECSAC on ``point_run``).
        overrides: ``{"train.steps": 2000, "agent.cost_critic.reducer":
            {"type": "min"}}`` or ``["train.steps=2000"]``, applied in order
            as ``--set`` is.
        out: the run folder; by default ``runs/<preset>-<env>-<UTC time>``.
            A folder that holds files is refused.
        callback: ``callback(step, metrics)`` after every evaluation, with the
            row's metrics by their ``metrics.csv`` names. Returning ``False``
            stops the run with a checkpoint; an exception does too, and is
            raised once the checkpoint is written.
        quiet: no progress output on stderr.

    Returns:
        The run's summary (``summary.json``: ``eval``, ``stochastic_eval``,
        ``cost_limit``, ``steps_per_s``, ...) with ``run_dir`` added; for a run
        the callback stopped, ``stopped_at_step``, ``checkpoint`` and ``run_dir``.

    Raises:
        ConfigError, EnvError, NumericalFault, RunError: as the command reports them.
        KeyboardInterrupt: on Ctrl-C, once the checkpoint is written.
    """
    run_dir, outcome = _aec.train_run(
        _config_args(config),
        overrides=_override_args(overrides),
        out=None if out is None else os.fspath(out),
        callback=callback,
        quiet=quiet,
    )
    return _outcome(run_dir, outcome)


def resume(
    run_dir: PathLike,
    overrides: Overrides = None,
    callback: Optional[Callback] = None,
    *,
    quiet: bool = False,
) -> Dict[str, Any]:
    """Continues a run from its newest valid checkpoint, as ``aec resume`` does.

    ``overrides`` may change only keys the saved state does not depend on
    (``train.steps`` to extend a finished run, evaluation and logging
    settings); ``callback`` and the return value are those of :func:`train`.
    """
    run_dir_out, outcome = _aec.resume_run(
        run_dir=os.fspath(run_dir),
        overrides=_override_args(overrides),
        callback=callback,
        quiet=quiet,
    )
    return _outcome(run_dir_out, outcome)


def evaluate(
    run_dir: PathLike,
    episodes: Optional[int] = None,
    *,
    checkpoint: Optional[int] = None,
    stochastic: bool = False,
) -> Dict[str, Any]:
    """Evaluates a checkpoint's policy, as ``aec eval`` does.

    Args:
        run_dir: the run folder.
        episodes: how many (default: the run's ``train.eval_episodes``).
        checkpoint: the checkpoint of this step (default: the newest that verifies).
        stochastic: sample actions instead of taking the policy's mode.
    """
    if episodes is not None and episodes < 1:
        raise ConfigError(f"episodes = {episodes} is out of range: expected at least 1")
    return json.loads(_aec.evaluate_run(os.fspath(run_dir), episodes, checkpoint, stochastic))


def plugins() -> List[Dict[str, Any]]:
    """Every registered plugin, as ``aec plugins --json`` lists it: ``role``,
    ``name``, ``summary`` and ``default_yaml``."""
    return json.loads(_aec.plugin_listing())


def theory(
    n: int = 10,
    m: int = 10,
    tau: float = 1.0,
    gamma: float = 0.99,
    mode: str = "independent",
    samples: int = 200_000,
    seed: int = 0,
) -> Dict[str, Any]:
    """The Monte-Carlo check of Theorem 1, as ``aec theory`` runs it.

    ``mode`` is ``"independent"`` (β = 0) or ``"min_cost"`` (β → ∞).
    Returns the report: E[Z^{N,K}] for each K with its 95% interval and,
    where one exists, the closed form.
    """
    for name, value in (("n", n), ("m", m), ("samples", samples), ("seed", seed)):
        if not isinstance(value, int) or value < 0:
            raise ConfigError(f"--{name} must be a non-negative integer, got {value!r}")
    return json.loads(_aec.theory_report(n, m, float(tau), float(gamma), mode, samples, seed))


def resolve(config: Config = None, overrides: Overrides = None) -> Dict[str, Any]:
    """The fully resolved config, defaults filled in, as ``aec train
    --dry-run`` prints it (and as the run's ``config.yaml`` will hold it)."""
    return json.loads(_aec.resolve_config(_config_args(config), _override_args(overrides)))


def default_config() -> str:
    """The YAML of the embedded default run (AECSAC on ``point_run``)."""
    return _aec.default_config()


__all__ = [
    "AecError",
    "ConfigError",
    "EnvError",
    "NumericalFault",
    "RunError",
    "default_config",
    "evaluate",
    "plugins",
    "read_metrics",
    "resolve",
    "resume",
    "theory",
    "train",
]
