"""Policy files of the `ene` command, loaded and acted with from Python."""

from pathlib import Path

import gymnasium
import numpy as np
import pytest
from gymnasium.utils import seeding

from plan_ene import PlanError, Policy

FIXTURES = Path(__file__).resolve().parents[3] / "fixtures" / "policy-files"


@pytest.mark.parametrize(
    ("name", "env_id"),
    [("v1-cartpole-plan", "CartPole-v1"), ("v1-pendulum-mlp", "Pendulum-v1")],
)
def test_a_policy_acting_in_a_gymnasium_loop_scores_what_rust_scores(name, env_id):
    policy = Policy.load(FIXTURES / f"{name}.enepolicy")
    assert policy.env_id == env_id
    env = gymnasium.make(f"plan_ene/{env_id}")
    seeds = [0, 1, 2, 1_000_000]
    ours = []
    for seed in seeds:
        obs, _ = env.reset(seed=seed)
        total, done = 0.0, False
        while not done:
            obs, reward, terminated, truncated, _ = env.step(policy.act(obs))
            total += reward
            done = terminated or truncated
        ours.append(total)
    # The gymnasium wrapper draws the Rust task's seed from its np_random,
    # as gymnasium's own tasks draw their starts.
    rust_seeds = [int(seeding.np_random(seed)[0].integers(0, 2**63)) for seed in seeds]
    assert ours == policy.returns(rust_seeds)


def test_actions_fit_the_task():
    cartpole = Policy.load(FIXTURES / "v1-cartpole-plan.enepolicy")
    assert cartpole.act(np.zeros(4, np.float32)) in (0, 1)
    pendulum = Policy.load(FIXTURES / "v1-pendulum-mlp.enepolicy")
    a = pendulum.act(np.zeros(3, np.float32))
    assert a.dtype == np.float32 and a.shape == (1,) and -2 <= a[0] <= 2
    with pytest.raises(PlanError, match="observation values"):
        cartpole.act(np.zeros(3, np.float32))


def test_a_damaged_or_missing_file_is_an_error(tmp_path):
    data = bytearray((FIXTURES / "v1-cartpole-plan.enepolicy").read_bytes())
    data[len(data) // 2] ^= 1
    damaged = tmp_path / "damaged.enepolicy"
    damaged.write_bytes(bytes(data))
    with pytest.raises(PlanError, match="damaged"):
        Policy.load(damaged)
    with pytest.raises(PlanError):
        Policy.load(tmp_path / "missing.enepolicy")
