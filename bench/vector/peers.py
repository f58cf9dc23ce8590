"""Steps/s of gymnasium's AsyncVectorEnv and Stable-Baselines3's SubprocVecEnv
at N = 1, 2, 4, 8 on Hopper-v4 and on the toolkit's native point_goal
(`aec/PointGoal-v0`, the Rust env through the Python package), with random
actions, as JSON figures in the shape `aec bench --json` prints.

    python bench/vector/peers.py STEPS HOPPER_STEPS REPS [N ...]

with N the numbers of envs to measure (default 1 2 4 8).

Each env resets on its own when its episode ends (both vector envs do this
themselves). Run by bench/vector/run in the project's .venv.
"""

import json
import statistics
import sys
import time

import gymnasium as gym
import numpy as np

import aec.envs  # noqa: F401  (registers aec/PointGoal-v0)
from stable_baselines3.common.vec_env import SubprocVecEnv

ENV_COUNTS = (1, 2, 4, 8)


def make(task):
    def build():
        import aec.envs  # noqa: F401  (in the worker, too)

        return gym.make(task)

    return build


def async_vector(task, n):
    envs = gym.vector.AsyncVectorEnv([make(task) for _ in range(n)])
    envs.reset(seed=list(range(n)))
    space = envs.action_space
    space.seed(0)
    actions = [space.sample() for _ in range(256)]
    return envs, lambda a: envs.step(a), actions


def subproc_vector(task, n):
    envs = SubprocVecEnv([make(task) for _ in range(n)])
    envs.seed(0)
    envs.reset()
    single = envs.action_space
    single.seed(0)
    actions = [np.stack([single.sample() for _ in range(n)]) for _ in range(256)]
    return envs, lambda a: envs.step(a), actions


def steps_per_second(kind, task, n, vector_steps):
    envs, step, actions = kind(task, n)
    started = time.perf_counter()
    for t in range(vector_steps):
        step(actions[t % len(actions)])
    elapsed = time.perf_counter() - started
    envs.close()
    return vector_steps * n / elapsed


def main():
    steps, hopper_steps, reps = (int(a) for a in sys.argv[1:4])
    counts = [int(a) for a in sys.argv[4:]] or ENV_COUNTS
    figures = []
    for task, label, count in (
        ("aec/PointGoal-v0", "point_goal (aec/PointGoal-v0)", steps),
        ("Hopper-v4", "Hopper-v4", hopper_steps),
    ):
        for kind, name in ((async_vector, "gymnasium AsyncVectorEnv"), (subproc_vector, "SB3 SubprocVecEnv")):
            for n in counts:
                samples = [steps_per_second(kind, task, n, count) for _ in range(reps)]
                figures.append(
                    {
                        "name": f"{name} {label}, N = {n}",
                        "unit": "steps/s",
                        "median": statistics.median(samples),
                        "min": min(samples),
                        "max": max(samples),
                        "repetitions": reps,
                    }
                )
                print(f"{figures[-1]['name']}: {figures[-1]['median']:.0f} steps/s", file=sys.stderr)
    json.dump({"figures": figures}, sys.stdout, indent=1)


if __name__ == "__main__":
    main()
