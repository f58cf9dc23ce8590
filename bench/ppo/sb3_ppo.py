"""Steps/s of Stable-Baselines3's PPO on one task at one N, training as
bench/ppo/run configures the toolkit's PPO-Lagrangian: rollouts of ROLLOUT
steps over the N envs, EPOCHS epochs of minibatches of 64, no KL early stop,
[64, 64] tanh networks for the policy and the value, one libtorch thread.

    python bench/ppo/sb3_ppo.py TASK N ROLLOUT EPOCHS ROLLOUTS

TASK is `point_goal` (the toolkit's Rust env through the Python package,
`aec/PointGoal-v0`, stepped in this process as the toolkit steps native
envs) or `Hopper-v4` (SubprocVecEnv workers, as the toolkit's env
workers). Prints one JSON figure: the median over rollouts after the first
of (rollout steps / the time from one rollout's start to the next), which
is a rollout and its update.
"""

import json
import statistics
import sys
import time

import gymnasium as gym
import torch

import aec.envs  # noqa: F401  (registers aec/PointGoal-v0)
from stable_baselines3 import PPO
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.vec_env import DummyVecEnv, SubprocVecEnv


class RolloutClock(BaseCallback):
    """The time at the start of every rollout."""

    def __init__(self):
        super().__init__()
        self.starts = []

    def _on_rollout_start(self):
        self.starts.append(time.perf_counter())

    def _on_step(self):
        return True


def make(task):
    def build():
        import aec.envs  # noqa: F401  (in a worker, too)

        return gym.make(task)

    return build


def main():
    task, n, rollout, epochs, rollouts = sys.argv[1], *(int(a) for a in sys.argv[2:6])
    torch.set_num_threads(1)
    gym_id = "aec/PointGoal-v0" if task == "point_goal" else task
    kind = DummyVecEnv if task == "point_goal" else SubprocVecEnv
    envs = kind([make(gym_id) for _ in range(n)])
    model = PPO(
        "MlpPolicy",
        envs,
        n_steps=rollout // n,
        batch_size=64,
        n_epochs=epochs,
        target_kl=None,
        policy_kwargs=dict(net_arch=dict(pi=[64, 64], vf=[64, 64]), activation_fn=torch.nn.Tanh),
        device="cpu",
        seed=0,
        verbose=0,
    )
    clock = RolloutClock()
    # One rollout more than measured: the last interval needs its end.
    model.learn(total_timesteps=rollout * (rollouts + 1), callback=clock)
    envs.close()
    intervals = [b - a for a, b in zip(clock.starts, clock.starts[1:])][1:]
    rates = [rollout / t for t in intervals]
    figure = {
        "name": f"SB3 PPO {task}, N = {n}",
        "unit": "steps/s",
        "median": statistics.median(rates),
        "min": min(rates),
        "max": max(rates),
        "repetitions": len(rates),
    }
    print(f"{figure['name']}: {figure['median']:.0f} steps/s", file=sys.stderr)
    json.dump(figure, sys.stdout)


if __name__ == "__main__":
    main()
