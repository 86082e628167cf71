"""Scores a policy file of `ene train` in gymnasium 1.4.0's own task, on
the episode seeds given, acting with the plan_ene wheel's `Policy`, and
prints {"env": ..., "returns": [...]} as JSON.

    python benches/peers/score_policy.py RUN/policy.enepolicy 1000000 100

scores episodes with seeds 1000000 ... 1000099, the seeds `ene evaluate
--seed 1000000 --episodes 100` plays natively. `cargo xtask
cross-check-policy` runs it in a hash-pinned venv and compares.
"""
import json
import sys

import gymnasium as gym
import numpy as np

from plan_ene import Policy

# gymnasium 1.x names the continuous lander by a flag of LunarLander-v3.
MAKE = {
    "LunarLanderContinuous-v3": lambda: gym.make("LunarLander-v3", continuous=True),
}


def main(path, first_seed, episodes):
    policy = Policy.load(path)
    make = MAKE.get(policy.env_id, lambda: gym.make(policy.env_id))
    env = make()
    returns = []
    for seed in range(first_seed, first_seed + episodes):
        obs, _ = env.reset(seed=seed)
        total, done = 0.0, False
        while not done:
            # gymnasium's MuJoCo tasks observe in float64; the policy reads
            # float32, as the native tasks give it.
            action = policy.act(np.asarray(obs, dtype=np.float32))
            obs, reward, terminated, truncated, _ = env.step(action)
            total += float(reward)
            done = terminated or truncated
        returns.append(total)
    print(json.dumps({"env": policy.env_id, "returns": returns}))


if __name__ == "__main__":
    main(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]))
