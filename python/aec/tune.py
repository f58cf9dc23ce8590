"""Hyperparameter search with Ray Tune.

:func:`trainable` turns a config into a Tune trainable whose trials are
``aec`` runs: Tune's ``param_space`` holds dotted config keys, which become
overrides, and every evaluation of a run is one Tune result, with the
metrics by their ``metrics.csv`` names (``eval/stochastic_return``,
``eval/stochastic_discounted_cost``, ...) and ``step``::

    from ray import tune
    import aec.tune

    tuner = tune.Tuner(
        aec.tune.trainable("examples/configs/point_run/aecsac.yaml",
                           overrides={"train.steps": 20_000}),
        param_space={"agent.cost_critic.multiplier.kp": tune.loguniform(0.01, 1.0)},
        tune_config=tune.TuneConfig(metric="eval/stochastic_return", mode="max",
                                    scheduler=tune.schedulers.ASHAScheduler()),
    )
    best = tuner.fit().get_best_result()

Each trial asks Tune for ``train.threads`` CPUs. Its run folder is
``<trial folder>/run`` under the experiment's storage path, so a trial that a
scheduler stopped keeps its checkpoint, and a restored experiment
(``tune.Tuner.restore``) resumes its unfinished runs from their checkpoints.

A scheduler's stop reaches the run through the callback of
:func:`aec.train`: the run writes a checkpoint and returns.
"""

from __future__ import annotations

import json
import os
import queue
import threading
from typing import Any, Dict, Mapping, Optional, Type

from ray import tune

import aec

#: The folder of a trial's run, inside its Tune trial folder.
RUN_FOLDER = "run"


def trainable(
    config: aec.Config = None,
    overrides: Optional[Mapping[str, Any]] = None,
) -> Type[tune.Trainable]:
    """A Tune trainable training ``config`` with ``overrides`` and then the
    trial's ``param_space`` values (dotted keys) on top.

    The config is resolved now, in the driver, so that a bad key fails here
    rather than in every trial; a relative path is taken from the current
    folder (trials run in their own folders).
    """
    if isinstance(config, (str, os.PathLike)):
        config = os.path.abspath(os.fspath(config))
    fixed = dict(overrides or {})
    resolved = aec.resolve(config, fixed)
    threads = int(resolved["train"]["threads"])
    steps = int(resolved["train"]["steps"])

    class AecTrainable(_AecTrainable):
        base_config = config
        base_overrides = fixed
        total_steps = steps

    AecTrainable.__name__ = AecTrainable.__qualname__ = "AecTrainable"
    return tune.with_resources(AecTrainable, {"cpu": threads})


def run_folder(trial_dir: str) -> str:
    """Where a trial keeps its run."""
    return os.path.join(trial_dir, RUN_FOLDER)


class _AecTrainable(tune.Trainable):
    """One ``aec`` run as a Tune trial; see :func:`trainable`."""

    base_config: aec.Config = None
    base_overrides: Dict[str, Any] = {}
    total_steps: int = 0

    def setup(self, config: Dict[str, Any]) -> None:
        storage = getattr(self, "_storage", None)
        trial_dir = getattr(storage, "trial_fs_path", None) or self.logdir
        self.run_dir = run_folder(trial_dir)
        overrides = {**self.base_overrides, **config}
        self._results: "queue.Queue[tuple]" = queue.Queue()
        self._go: "queue.Queue[bool]" = queue.Queue()
        self._waiting = False
        # The newest value of every metric: the final row holds only the
        # final evaluation, and a scheduler's metric must be in every result.
        self._latest: Dict[str, float] = {}
        self._latest_step = 0

        def callback(step: int, metrics: Dict[str, float]) -> bool:
            final = step >= self.total_steps
            self._results.put(("row", step, metrics, final))
            # The final row needs no answer: the run ends after it.
            return True if final else self._go.get()

        resuming = os.path.isdir(os.path.join(self.run_dir, "checkpoints"))

        def work() -> None:
            try:
                if resuming:
                    # The trainable's budget holds for a restored run too.
                    budget = {"train.steps": self.total_steps}
                    outcome = aec.resume(self.run_dir, budget, callback=callback, quiet=True)
                else:
                    outcome = aec.train(
                        self.base_config, overrides, out=self.run_dir, callback=callback, quiet=True
                    )
                self._results.put(("end", outcome))
            except BaseException as error:  # handed to Tune through step()
                self._results.put(("error", error))

        self._thread = threading.Thread(target=work, name="aec-trial", daemon=True)
        self._thread.start()

    def step(self) -> Dict[str, Any]:
        if self._waiting:
            self._waiting = False
            self._go.put(True)
        kind, *rest = self._results.get()
        if kind == "error":
            raise rest[0]
        if kind == "end":
            # A run that had nothing left to do (resumed after its end).
            return {**self._latest, "step": self.total_steps, "done": True}
        step, metrics, final = rest
        self._waiting = not final
        self._latest.update(metrics)
        self._latest_step = step
        return {**self._latest, "step": step, "done": final}

    def save_checkpoint(self, checkpoint_dir: str) -> None:
        # The run's own checkpoints, in its folder, are the state; Tune's
        # checkpoint records where they are.
        with open(os.path.join(checkpoint_dir, "aec.json"), "w") as f:
            json.dump({"run_dir": self.run_dir, "step": self._latest_step}, f)

    def load_checkpoint(self, checkpoint: Any) -> None:
        # setup() has already resumed the run from the newest checkpoint in
        # its folder, which is at or after the one recorded here.
        pass

    def cleanup(self) -> None:
        # A stopped trial's run writes its checkpoint before the actor goes.
        if self._waiting:
            self._waiting = False
            self._go.put(False)
        self._thread.join()
