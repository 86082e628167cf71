"""PLAN and ENE, in Rust, with scikit-learn's and gymnasium's APIs.

- :class:`PLANClassifier`: PLAN (no hidden layer, no gradient) as a
  scikit-learn estimator, trained in any of the paper's modes, with the
  exact ``partial_fit`` and the CLI's model files.
- :class:`Evolver`: ENE's ask/tell over numpy, for PLAN, MLP and flat
  genomes; :func:`rollout` plays a population's episodes in Rust threads.
- :class:`Policy`: a policy file of the ``ene`` command
  (``Policy.load(path).act(obs)``), to act in any loop, gymnasium's too.
- :mod:`plan_ene.envs`: the native CartPole, Acrobot, MountainCarContinuous,
  Pendulum and LunarLanderContinuous, and with ``pip install
  'plan-ene[mujoco]'`` HalfCheetah, Pusher and Humanoid, with gymnasium's
  API, registered as ``plan_ene/<id>``; and :func:`make_vec`, many of them
  stepped at once in Rust threads as one gymnasium ``VectorEnv`` (both
  need gymnasium).
"""

from plan_ene import _native  # noqa: F401  (first: picks the native build)
from plan_ene._plan_ene import PlanError, Policy, Population
from plan_ene.classifier import PLANClassifier
from plan_ene.evolver import Evolver, rollout

__all__ = ["PLANClassifier", "Evolver", "Policy", "Population", "PlanError", "rollout"]

try:  # Registers plan_ene/<id> with gymnasium, when it is installed.
    import gymnasium as _gymnasium  # noqa: F401
except ImportError:  # pragma: no cover - gymnasium is an optional extra
    pass
else:
    from plan_ene import envs as _envs
    from plan_ene.vector import make_vec

    _envs.register_envs()
    __all__.append("make_vec")
