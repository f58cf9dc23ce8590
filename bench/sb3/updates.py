"""Times one gradient update of Stable-Baselines3 SAC and sb3-contrib TQC at
the sizes of `aec bench`: obs 17, act 6, batch 256; SAC critics 2 x [256, 256],
TQC critics 5 x 25 quantiles x [512, 512, 512], actors [256, 256].

Prints one JSON object: {"versions": {...}, "figures": [{"name", "threads",
"precision", "median", "min", "max", "unit", "repetitions"}, ...]}, the
libraries it timed and the same shape of figures as
`aec bench --json` (fp32 throughout), so that `aec quote` can set a figure
of one over the same-precision figure of the other.
"""

import json
import statistics
import sys
import time

import gymnasium as gym
import numpy as np
import torch
import sb3_contrib
import stable_baselines3
from sb3_contrib import TQC
from stable_baselines3 import SAC
from stable_baselines3.common.logger import configure

OBS, ACT, BATCH = 17, 6, 256


class Walker2dSized(gym.Env):
    """An env with Walker2d's space sizes; only its spaces are used."""

    observation_space = gym.spaces.Box(-np.inf, np.inf, (OBS,), np.float32)
    action_space = gym.spaces.Box(-1.0, 1.0, (ACT,), np.float32)

    def reset(self, seed=None, options=None):
        return np.zeros(OBS, np.float32), {}

    def step(self, action):
        return np.zeros(OBS, np.float32), 0.0, False, False, {}


def filled(model, count=10_000):
    rng = np.random.default_rng(0)
    for _ in range(count):
        model.replay_buffer.add(
            rng.uniform(-1, 1, (1, OBS)).astype(np.float32),
            rng.uniform(-1, 1, (1, OBS)).astype(np.float32),
            rng.uniform(-1, 1, (1, ACT)).astype(np.float32),
            rng.uniform(-1, 1, 1).astype(np.float32),
            np.zeros(1, bool),
            [{}],
        )
    model.set_logger(configure(None, []))
    return model


def update_millis(model, reps):
    for _ in range(3):
        model.train(gradient_steps=1, batch_size=BATCH)
    samples = []
    for _ in range(reps):
        started = time.perf_counter()
        model.train(gradient_steps=1, batch_size=BATCH)
        samples.append((time.perf_counter() - started) * 1e3)
    return samples


def main():
    reps = int(sys.argv[1]) if len(sys.argv) > 1 else 30
    builders = {
        "SB3 SAC, 2 critics [256, 256]": lambda: SAC(
            "MlpPolicy",
            Walker2dSized(),
            batch_size=BATCH,
            buffer_size=10_000,
            policy_kwargs={"net_arch": [256, 256]},
            seed=0,
            device="cpu",
        ),
        "sb3-contrib TQC, 5 x 25 [512, 512, 512]": lambda: TQC(
            "MlpPolicy",
            Walker2dSized(),
            batch_size=BATCH,
            buffer_size=10_000,
            top_quantiles_to_drop_per_net=2,
            policy_kwargs={
                "net_arch": {"pi": [256, 256], "qf": [512, 512, 512]},
                "n_critics": 5,
                "n_quantiles": 25,
            },
            seed=0,
            device="cpu",
        ),
    }
    figures = []
    for name, build in builders.items():
        for threads in (1, 2):
            torch.set_num_threads(threads)
            samples = update_millis(filled(build()), reps)
            figures.append(
                {
                    "name": name,
                    "unit": "ms",
                    "threads": threads,
                    "precision": "fp32",
                    "median": statistics.median(samples),
                    "min": min(samples),
                    "max": max(samples),
                    "repetitions": reps,
                }
            )
    versions = {
        "stable_baselines3": stable_baselines3.__version__,
        "sb3_contrib": sb3_contrib.__version__,
        "torch": torch.__version__,
    }
    print(json.dumps({"versions": versions, "figures": figures}, indent=2))


if __name__ == "__main__":
    main()
