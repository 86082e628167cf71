"""Many native environments stepped at once, as a gymnasium ``VectorEnv``.

>>> import plan_ene
>>> envs = plan_ene.make_vec("CartPole-v1", num_envs=8)
>>> obs, infos = envs.reset(seed=0)
>>> obs.shape
(8, 4)
>>> obs, rewards, terminations, truncations, infos = envs.step(envs.action_space.sample())

One ``step`` steps every sub-environment in Rust threads, without the GIL,
observations written into one array. Autoreset is gymnasium 1.x's
next-step mode: after a sub-environment's episode ends, the next ``step``
resets it (its first observation, reward 0, neither flag) and ignores its
action. The sub-environments draw their starts as ``plan_ene/<id>`` does
(a Rust seed from each one's ``np_random``, seeded ``seed + i``), so a
``SyncVectorEnv`` over ``plan_ene/<id>`` gives the same trajectories.
"""

from __future__ import annotations

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
    from gymnasium.utils import seeding
    from gymnasium.vector import AutoresetMode
    from gymnasium.vector.utils import batch_space
except ImportError as e:  # pragma: no cover - gymnasium is an optional extra
    raise ImportError("plan_ene.vector needs gymnasium: pip install 'plan-ene[gym]'") from e

from plan_ene import _plan_ene
from plan_ene._arrays import c_array
from plan_ene.envs import _action_space, _observation_space, require

__all__ = ["NativeVectorEnv", "make_vec"]


class NativeVectorEnv(gymnasium.vector.VectorEnv):
    """``num_envs`` copies of the native task ``env_id`` (one of
    ``plan_ene.envs.ENV_IDS``), stepped together in Rust on ``threads``
    threads (0: one per core)."""

    metadata = {"autoreset_mode": AutoresetMode.NEXT_STEP, "render_modes": []}

    def __init__(self, env_id, num_envs, threads=0):
        if not isinstance(num_envs, (int, np.integer)) or num_envs < 1:
            raise ValueError(f"num_envs must be a positive int, not {num_envs!r}")
        require(env_id)
        self.env_id = env_id
        self._vec = _plan_ene.VecEnv(env_id, int(num_envs), int(threads))
        self.num_envs = int(num_envs)
        self.render_mode = None
        self.single_observation_space = _observation_space(env_id, self._vec.observation_dim)
        self._dtype = self.single_observation_space.dtype
        self.single_action_space = _action_space(self._vec.action_space)
        self.observation_space = batch_space(self.single_observation_space, self.num_envs)
        self.action_space = batch_space(self.single_action_space, self.num_envs)
        self._rngs = [None] * self.num_envs
        self._autoreset = np.zeros(self.num_envs, dtype=bool)

    def reset(self, *, seed=None, options=None):
        """Starts an episode in every sub-environment: ``seed`` an int
        (sub-environment ``i`` from ``seed + i``), a list of one seed (or
        ``None``) each, or ``None`` (each continues its own generator)."""
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, (int, np.integer)):
            seeds = [int(seed) + i for i in range(self.num_envs)]
        else:
            seeds = list(seed)
            if len(seeds) != self.num_envs:
                raise ValueError(f"{len(seeds)} seeds for {self.num_envs} sub-environments")
        for i, s in enumerate(seeds):
            if s is not None or self._rngs[i] is None:
                self._rngs[i], _ = seeding.np_random(s)
        rust = np.array([self._draw(i) for i in range(self.num_envs)], dtype=np.uint64)
        obs = self._vec.reset(rust)
        self._autoreset[:] = False
        return obs.astype(self._dtype, copy=False), {}

    def step(self, actions):
        if self._rngs[0] is None:
            raise gymnasium.error.ResetNeeded("call reset before step")
        seeds = np.zeros(self.num_envs, dtype=np.uint64)
        for i in np.flatnonzero(self._autoreset):
            seeds[i] = self._draw(i)
        if isinstance(self.single_action_space, spaces.Discrete):
            actions = c_array(np.reshape(np.asarray(actions), -1), np.int64)
        else:
            actions = c_array(np.reshape(np.asarray(actions, dtype=np.float32), (self.num_envs, -1)), np.float32)
        obs, rewards, terminations, truncations = self._vec.step(actions, self._autoreset.copy(), seeds)
        self._autoreset = np.logical_or(terminations, truncations)
        return obs.astype(self._dtype, copy=False), rewards, terminations, truncations, {}

    def _draw(self, i):
        """Sub-environment ``i``'s next Rust seed, as ``plan_ene/<id>``
        draws it from its ``np_random``."""
        return int(self._rngs[i].integers(0, 2**63))


def make_vec(env_id, num_envs, threads=0):
    """``num_envs`` native ``env_id`` environments as one
    :class:`NativeVectorEnv` (``env_id`` with or without the ``plan_ene/``
    prefix)."""
    return NativeVectorEnv(env_id.removeprefix("plan_ene/"), num_envs, threads)
