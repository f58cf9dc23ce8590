"""Gymnasium environments that misbehave on purpose, for the bridge's error
tests. Importing this module registers them."""

import ctypes
import os
import subprocess

import gymnasium
import numpy as np


class Faulty(gymnasium.Env):
    """A 3-D point that fails at step `fail_at`: by raising, by returning
    NaN in its observation, inf as its reward or NaN as its cost, by
    crashing its process (`segfault`, or `exit` with status 3), or (reset)
    by raising at once. With `once_file`, it fails only if that file does
    not exist yet, and makes it as it fails: once per test, across the
    processes of restarted workers. With `helper_pids`, it starts a helper
    process that outlives nothing (`sleep`) and appends its pid there, as a
    simulator that spawns a renderer would."""

    def __init__(self, mode="raise", fail_at=50, once_file=None, helper_pids=None):
        self.mode, self.fail_at, self.t = mode, fail_at, 0
        self.once_file = once_file
        if helper_pids is not None:
            helper = subprocess.Popen(["sleep", "600"])
            with open(helper_pids, "a") as pids:
                pids.write(f"{helper.pid}\n")
        self.observation_space = gymnasium.spaces.Box(-np.inf, np.inf, (3,), np.float64)
        self.action_space = gymnasium.spaces.Box(-1.0, 1.0, (2,), np.float32)

    def reset(self, seed=None, options=None):
        super().reset(seed=seed)
        if self.mode == "raise_in_reset":
            raise ValueError("the arena could not be built")
        self.t = 0
        return np.zeros(3), {}

    def step(self, action):
        self.t += 1
        obs = np.full(3, 0.1 * self.t)
        failing = self.t == self.fail_at
        if failing and self.once_file is not None:
            if os.path.exists(self.once_file):
                failing = False
            else:
                open(self.once_file, "w").close()
        if failing and self.mode == "raise":
            raise RuntimeError(f"the simulator diverged at step {self.t}")
        if failing and self.mode == "segfault":
            ctypes.string_at(0)
        if failing and self.mode == "exit":
            os._exit(3)
        if failing and self.mode == "nan":
            obs[1] = np.nan
        reward = np.inf if failing and self.mode == "inf_reward" else float(action[0])
        cost = np.nan if failing and self.mode == "nan_cost" else 0.0
        return obs, reward, False, self.t >= 100, {"cost": cost}


gymnasium.register("AecFaulty-v0", entry_point=Faulty)
