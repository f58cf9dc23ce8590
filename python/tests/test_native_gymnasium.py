"""The native tasks as gymnasium envs (`aec.envs`): gymnasium's own checker,
its seeding rules, and the same episode as the Rust env's own loop."""

from __future__ import annotations

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import aec  # noqa: F401  (registers the ids)
from aec.envs import TASKS


@pytest.mark.parametrize("env_id", sorted(TASKS))
def test_gymnasiums_env_checker_passes(env_id):
    env = gymnasium.make(env_id)
    check_env(env.unwrapped, skip_render_check=True)
    assert env.spec.kwargs["cost_limit"]["limit"] > 0


@pytest.mark.parametrize("env_id", sorted(TASKS))
def test_an_episode_from_python_equals_the_same_episode_stepped_in_rust(env_id):
    env = gymnasium.make(env_id).unwrapped
    rng = np.random.default_rng(7)
    actions = rng.uniform(env.action_space.low, env.action_space.high, size=(400, env.action_space.shape[0]))
    actions = actions.astype(np.float32)
    stepped = []
    obs, info = env.reset(seed=123)
    stepped.append((obs.tolist(), 0.0, 0.0, False, False))
    for action in actions:
        obs, reward, terminated, truncated, info = env.step(action)
        stepped.append((obs.tolist(), reward, info["cost"], terminated, truncated))
        if terminated or truncated:
            break
    in_rust = env.rollout(123, actions.tolist())
    assert len(stepped) == len(in_rust)
    for ours, theirs in zip(stepped, in_rust):
        assert np.array_equal(np.float32(ours[0]), np.float32(theirs[0]))
        assert ours[1:] == tuple(theirs[1:])
    assert any(step[2] > 0 for step in stepped) or env_id == "aec/PointGoal-v0"


def test_seeding_follows_gymnasium():
    env = gymnasium.make("aec/PointGoal-v0")
    first, _ = env.reset(seed=5)
    again, _ = env.reset(seed=5)
    other, _ = env.reset(seed=6)
    assert np.array_equal(first, again) and not np.array_equal(first, other)
    # Unseeded resets continue the stream: two in a row differ.
    a, _ = env.reset()
    b, _ = env.reset()
    assert not np.array_equal(a, b)
    # Without the first seed, two envs still start differently.
    x, _ = gymnasium.make("aec/PointGoal-v0").reset()
    y, _ = gymnasium.make("aec/PointGoal-v0").reset()
    assert not np.array_equal(x, y)


def test_an_env_block_of_its_own_and_a_bad_one():
    env = gymnasium.make("aec/PointRun-v0", env={"type": "point_run", "max_episode_steps": 20})
    env.reset(seed=0)
    for t in range(20):
        *_, truncated, _ = env.step(env.action_space.sample())
    assert truncated
    with pytest.raises(aec.ConfigError, match="unknown type `point_fly`"):
        gymnasium.make("aec/PointRun-v0", env={"type": "point_fly"})
