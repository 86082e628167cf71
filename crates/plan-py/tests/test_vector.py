"""plan_ene.make_vec: the native tasks stepped together in Rust, as a
gymnasium VectorEnv that matches SyncVectorEnv over plan_ene/<id>."""

import gymnasium
import numpy as np
import pytest
from gymnasium.vector import AutoresetMode, SyncVectorEnv

import plan_ene
from plan_ene import PlanError, make_vec

ENV_IDS = ["CartPole-v1", "Acrobot-v1", "MountainCarContinuous-v0", "Pendulum-v1", "LunarLanderContinuous-v3"]
MUJOCO_IDS = ["HalfCheetah-v5", "Pusher-v5"]


def actions_for(space, rng, n):
    if isinstance(space, gymnasium.spaces.Discrete):
        return rng.integers(0, space.n, size=n)
    return rng.uniform(space.low, space.high, size=(n, *space.shape)).astype(np.float32)


@pytest.mark.parametrize("env_id", ENV_IDS + MUJOCO_IDS)
def test_it_steps_as_sync_vector_env_over_the_single_envs_does(env_id, request):
    if env_id in MUJOCO_IDS:
        request.getfixturevalue("mujoco")
    n, steps = 3, 1100
    ours = make_vec(env_id, n)
    theirs = SyncVectorEnv(
        [lambda: gymnasium.make(f"plan_ene/{env_id}") for _ in range(n)],
        autoreset_mode=AutoresetMode.NEXT_STEP,
    )
    assert ours.single_action_space == theirs.single_action_space
    assert ours.observation_space == theirs.observation_space
    o1, _ = ours.reset(seed=11)
    o2, _ = theirs.reset(seed=11)
    np.testing.assert_array_equal(o1, o2)
    rng = np.random.default_rng(5)
    ended = 0
    for _ in range(steps):
        a = actions_for(ours.single_action_space, rng, n)
        got = ours.step(a)
        want = theirs.step(a)
        for x, y in zip(got[:4], want[:4]):
            np.testing.assert_array_equal(x, y)
        assert got[0] in ours.observation_space
        ended += int(np.sum(got[2] | got[3]))
    # Episodes ended and were reset along the way (the time limits are
    # 100 to 1000 steps), so autoreset was compared too.
    assert ended > 0
    # A reset without a seed continues each sub-environment's generator.
    np.testing.assert_array_equal(ours.reset()[0], theirs.reset()[0])


def test_the_same_trajectories_on_any_thread_count():
    def run(threads):
        envs = make_vec("Pendulum-v1", 5, threads=threads)
        envs.reset(seed=0)
        rng = np.random.default_rng(1)
        out = [envs.step(actions_for(envs.single_action_space, rng, 5))[0] for _ in range(50)]
        return np.stack(out)

    np.testing.assert_array_equal(run(1), run(2))


def test_bad_input_is_an_exception_with_the_reason():
    with pytest.raises(ValueError, match="num_envs"):
        make_vec("CartPole-v1", 0)
    with pytest.raises(PlanError, match="unknown environment"):
        make_vec("HalfCheetah-v0", 2)
    envs = make_vec("CartPole-v1", 2)
    with pytest.raises(gymnasium.error.ResetNeeded):
        envs.step(np.zeros(2, np.int64))
    envs.reset(seed=0)
    with pytest.raises(PlanError, match="3 actions for 2"):
        envs.step(np.zeros(3, np.int64))
    with pytest.raises(PlanError, match="not in 0..2"):
        envs.step(np.array([0, 2]))
    pendulum = make_vec("Pendulum-v1", 2)
    pendulum.reset(seed=0)
    with pytest.raises(PlanError, match="non-finite"):
        pendulum.step(np.array([[0.0], [np.nan]], np.float32))
    with pytest.raises(PlanError, match="2 values for a task of 1"):
        pendulum.step(np.zeros((2, 2), np.float32))
    assert "make_vec" in plan_ene.__all__


@pytest.mark.parametrize("env_id", ["CartPole-v1", "LunarLanderContinuous-v3", "HalfCheetah-v5"])
def test_it_keeps_the_vector_env_contract(env_id, request):
    # What gymnasium's env checker asks of one environment, asked of the
    # vector: batched spaces, seeded resets that repeat, results in the
    # spaces with gymnasium's dtypes, and arrays that a later step does not
    # overwrite.
    if env_id == "HalfCheetah-v5":
        request.getfixturevalue("mujoco")
    n = 4
    envs = make_vec(env_id, n)
    single = gymnasium.make(f"plan_ene/{env_id}")
    assert envs.single_observation_space == single.observation_space
    assert envs.single_action_space == single.action_space
    assert envs.observation_space == gymnasium.vector.utils.batch_space(single.observation_space, n)
    assert envs.metadata["autoreset_mode"] == AutoresetMode.NEXT_STEP
    first, infos = envs.reset(seed=7)
    assert isinstance(infos, dict) and first in envs.observation_space
    np.testing.assert_array_equal(envs.reset(seed=7)[0], first)
    assert not np.array_equal(envs.reset(seed=8)[0], first)
    obs, _ = envs.reset(seed=7)
    kept = obs.copy()
    envs.action_space.seed(0)
    for _ in range(3):
        step = envs.step(envs.action_space.sample())
        assert step[0] in envs.observation_space
        assert step[1].dtype == np.float64 and step[1].shape == (n,)
        assert step[2].dtype == np.bool_ and step[3].dtype == np.bool_
    np.testing.assert_array_equal(obs, kept)
    envs.close()
