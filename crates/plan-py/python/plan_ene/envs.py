"""The native control tasks with gymnasium's API.

``import plan_ene`` registers them (when gymnasium is installed) as
``plan_ene/<id>``: ``CartPole-v1``, ``Acrobot-v1``,
``MountainCarContinuous-v0``, ``Pendulum-v1`` and
``LunarLanderContinuous-v3`` (Box2D is built in), and ``HalfCheetah-v5``,
``Pusher-v5`` and ``Humanoid-v5``, which need MuJoCo's library: ``pip
install 'plan-ene[mujoco]'`` (without it, making one raises an
``ImportError`` that says so).

>>> import gymnasium, plan_ene
>>> env = gymnasium.make("plan_ene/CartPole-v1")
>>> obs, info = env.reset(seed=0)

Their dynamics, rewards and limits are gymnasium's (the Rust crates replay
gymnasium's trajectories), and so are their spaces (MuJoCo's observations
float64, computed in float32); their reset draws are not numpy's, so a
seed gives other (equally distributed) starts than gymnasium's own task.
The MuJoCo tasks load the model files of the installed gymnasium.
"""

from __future__ import annotations

import math

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
except ImportError as e:  # pragma: no cover - gymnasium is an optional extra
    raise ImportError("plan_ene.envs needs gymnasium: pip install 'plan-ene[gym]'") from e

from plan_ene import _native, _plan_ene
from plan_ene._arrays import c_array
from plan_ene.evolver import rollout

__all__ = ["NativeEnv", "register_envs", "require", "ENV_IDS", "rollout"]

#: Every task's id, built in here or not.
ENV_IDS = tuple(_native.ENGINES)
require = _native.require

_INF = np.inf
# Observation bounds as gymnasium declares them for each task.
_OBSERVATION_HIGH = {
    "CartPole-v1": [2.4 * 2, _INF, 12 * 2 * math.pi / 360 * 2, _INF],
    "Acrobot-v1": [1.0, 1.0, 1.0, 1.0, 4 * math.pi, 9 * math.pi],
    "Pendulum-v1": [1.0, 1.0, 8.0],
}
_OBSERVATION_BOX = {
    "MountainCarContinuous-v0": ([-1.2, -0.07], [0.6, 0.07]),
    "LunarLanderContinuous-v3": (
        [-2.5, -2.5, -10.0, -10.0, -2 * math.pi, -10.0, -0.0, -0.0],
        [2.5, 2.5, 10.0, 10.0, 2 * math.pi, 10.0, 1.0, 1.0],
    ),
}


def _observation_space(env_id, dim):
    """gymnasium's observation space of ``env_id`` (``dim`` values)."""
    if _native.ENGINES[env_id][0] == "MuJoCo":
        return spaces.Box(-np.inf, np.inf, (dim,), dtype=np.float64)
    if env_id in _OBSERVATION_BOX:
        low, high = _OBSERVATION_BOX[env_id]
        return spaces.Box(np.array(low, np.float32), np.array(high, np.float32), dtype=np.float32)
    high = np.array(_OBSERVATION_HIGH[env_id], dtype=np.float32)
    return spaces.Box(-high, high, dtype=np.float32)


def _action_space(described):
    """gymnasium's space for the native module's ``(kind, a, b)``:
    ``("discrete", n, None)`` or ``("box", low, high)``."""
    kind, a, b = described
    if kind == "discrete":
        return spaces.Discrete(a)
    return spaces.Box(np.array(a, np.float32), np.array(b, np.float32), dtype=np.float32)


class NativeEnv(gymnasium.Env):
    """A native task (``env_id`` one of :data:`ENV_IDS`) as a gymnasium
    environment. Its step runs in Rust; the time limit is the task's own,
    reported as ``truncated``."""

    metadata = {"render_modes": []}

    def __init__(self, env_id, render_mode=None):
        if render_mode is not None:
            raise ValueError("the native environments do not render")
        require(env_id)
        self.env_id = env_id
        self._env = _plan_ene.Env(env_id)
        self.render_mode = None
        self.observation_space = _observation_space(env_id, self._env.observation_dim)
        self.action_space = _action_space(self._env.action_space)
        self._dtype = self.observation_space.dtype

    def reset(self, *, seed=None, options=None):
        """Starts an episode; the Rust task's seed is drawn from
        ``self.np_random`` (seeded by ``seed``, as gymnasium does)."""
        super().reset(seed=seed)
        rust_seed = int(self.np_random.integers(0, 2**63))
        return self._env.reset(rust_seed).astype(self._dtype, copy=False), {}

    def step(self, action):
        if isinstance(self.action_space, spaces.Discrete):
            action = int(action)
        else:
            action = c_array(np.reshape(action, -1), np.float32)
        obs, reward, terminated, truncated = self._env.step(action)
        return obs.astype(self._dtype, copy=False), float(reward), terminated, truncated, {}


def register_envs():
    """Registers every native task with gymnasium as ``plan_ene/<id>``
    (what ``import plan_ene`` does; calling it again is harmless)."""
    for env_id in ENV_IDS:
        name = f"plan_ene/{env_id}"
        if name not in gymnasium.registry:
            gymnasium.register(
                id=name,
                entry_point="plan_ene.envs:NativeEnv",
                kwargs={"env_id": env_id},
                max_episode_steps=None,
            )
