"""The native environments with gymnasium's API."""

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import plan_ene
from plan_ene import Evolver, PlanError, rollout
from plan_ene.envs import ENV_IDS, NativeEnv


MUJOCO_IDS = ["HalfCheetah-v5", "Pusher-v5", "Humanoid-v5"]


@pytest.mark.parametrize("env_id", [e for e in ENV_IDS if e not in MUJOCO_IDS])
def test_registered_env_passes_check_env(env_id):
    env = gymnasium.make(f"plan_ene/{env_id}")
    check_env(env.unwrapped, skip_render_check=True)


@pytest.mark.parametrize("env_id", MUJOCO_IDS)
def test_registered_mujoco_env_passes_check_env(env_id, mujoco):
    check_env(gymnasium.make(f"plan_ene/{env_id}").unwrapped, skip_render_check=True)


@pytest.mark.parametrize("env_id", [*MUJOCO_IDS, "LunarLanderContinuous-v3"])
def test_the_new_tasks_have_gymnasium_s_spaces_and_limits(env_id, request):
    if env_id in MUJOCO_IDS:
        request.getfixturevalue("mujoco")
    ours = gymnasium.make(f"plan_ene/{env_id}")
    # gymnasium's spaces, as gymnasium 1.4.0 declares them (recorded here:
    # the test venv has no Box2D for gymnasium's own LunarLander).
    shapes = {"HalfCheetah-v5": (17, 6, 1.0), "Pusher-v5": (23, 7, 2.0), "Humanoid-v5": (348, 17, 0.4)}
    if env_id in shapes:
        obs_dim, act_dim, bound = shapes[env_id]
        assert ours.observation_space == gymnasium.spaces.Box(-np.inf, np.inf, (obs_dim,), np.float64)
    else:
        high = np.array([2.5, 2.5, 10, 10, 2 * np.pi, 10, 1, 1], np.float32)
        low = -high
        low[6:] = 0
        assert ours.observation_space == gymnasium.spaces.Box(low, high, dtype=np.float32)
        act_dim, bound = 2, 1.0
    assert ours.action_space == gymnasium.spaces.Box(-bound, bound, (act_dim,), np.float32)
    obs, _ = ours.reset(seed=4)
    assert obs in ours.observation_space
    steps, done = 0, False
    while not done:
        obs, reward, terminated, truncated, _ = ours.step(np.zeros(act_dim, np.float32))
        steps += 1
        done = terminated or truncated
    assert np.isfinite(reward) and obs in ours.observation_space
    if truncated and not terminated:
        assert steps == {"Pusher-v5": 100}.get(env_id, 1000)


def test_cartpole_episode_through_gymnasium():
    env = gymnasium.make("plan_ene/CartPole-v1")
    obs, _ = env.reset(seed=3)
    again, _ = env.reset(seed=3)
    assert np.array_equal(obs, again) and obs.dtype == np.float32
    total, done = 0.0, False
    while not done:
        obs, reward, terminated, truncated, _ = env.step(int(obs[2] > 0))
        total += reward
        done = terminated or truncated
    assert 1 <= total <= 500


def test_pendulum_truncates_at_200_steps():
    env = NativeEnv("Pendulum-v1")
    env.reset(seed=0)
    for step in range(200):
        _, reward, terminated, truncated, _ = env.step(np.zeros(1, np.float32))
        assert reward <= 0 and not terminated
    assert truncated


def test_rollout_of_a_population():
    ev = Evolver.plan(outputs=2, inputs=4, population=10, seed=0)
    returns = rollout(ev.ask(), "CartPole-v1", episodes=5, seed=1)
    assert returns.shape == (10,) and ((returns >= 1) & (returns <= 500)).all()
    assert np.array_equal(returns, rollout(ev.ask(), "CartPole-v1", episodes=5, seed=1))
    assert not np.array_equal(returns, rollout(ev.ask(), "CartPole-v1", episodes=5, seed=2))


def test_bad_environment_input():
    with pytest.raises(PlanError, match="unknown environment"):
        NativeEnv("Humanoid-v4")
    with pytest.raises(PlanError, match="unknown environment"):
        plan_ene._plan_ene.Env("Humanoid-v4")
    ev = Evolver.plan(outputs=1, inputs=3, population=4, seed=0)
    with pytest.raises(PlanError, match="inputs"):
        rollout(ev.ask(), "CartPole-v1")
    with pytest.raises(PlanError, match="flat genomes"):
        rollout(Evolver.flat(dim=3, population=4, seed=0).ask(), "CartPole-v1")
    env = plan_ene._plan_ene.Env("CartPole-v1")
    env.reset(0)
    with pytest.raises(PlanError, match=r"CartPole-v1 has 2 actions \(0 to 1\), but was given action 2"):
        env.step(2)
    with pytest.raises(PlanError, match="not in 0..2"):
        env.step(-1)
    pendulum = plan_ene._plan_ene.Env("Pendulum-v1")
    pendulum.reset(0)
    with pytest.raises(PlanError, match="Pendulum-v1 takes actions of length 1, but was given one of length 2"):
        pendulum.step(np.zeros(2, np.float32))
    with pytest.raises(PlanError, match="non-finite"):
        pendulum.step(np.array([np.nan], np.float32))
