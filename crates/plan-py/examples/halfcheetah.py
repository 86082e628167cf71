"""HalfCheetah-v5 from Python, natively (needs ``pip install
'plan-ene[mujoco]'``): the task with gymnasium's API, ENE's ask/tell with
every generation's episodes played in Rust threads, and many copies
stepped at once as a gymnasium ``VectorEnv``."""

import gymnasium
import numpy as np
from gymnasium.utils.env_checker import check_env

import plan_ene
from plan_ene import Evolver, rollout

# 1. The task, registered by `import plan_ene`: gymnasium's spaces, MuJoCo
#    3.17.0 underneath, gymnasium's model file.
env = gymnasium.make("plan_ene/HalfCheetah-v5")
check_env(env.unwrapped, skip_render_check=True)
print("plan_ene/HalfCheetah-v5:", env.observation_space, env.action_space)

# 2. ENE's ask/tell: PLAN policies (6 actions × 17 observations), 20
#    genomes, one 1000-step episode each per generation, in Rust threads.
ev = Evolver.plan(outputs=6, inputs=17, population=20, seed=0)
for generation in range(5):
    returns = rollout(ev.ask(), "HalfCheetah-v5", episodes=1, seed=0, generation=generation)
    ev.tell(returns)
    print(f"generation {generation}: best return {returns.max():.1f}")

# 3. Eight copies stepped together in Rust, observations in one array.
envs = plan_ene.make_vec("HalfCheetah-v5", num_envs=8)
obs, _ = envs.reset(seed=0)
for _ in range(100):
    obs, rewards, terminations, truncations, _ = envs.step(envs.action_space.sample())
assert obs.shape == (8, 17) and np.isfinite(rewards).all()
print("make_vec: 8 × 100 steps, mean reward", round(float(rewards.mean()), 3))
