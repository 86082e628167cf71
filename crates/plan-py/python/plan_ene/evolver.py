"""ENE's ask/tell over numpy, and a population's rollouts in Rust threads."""

from __future__ import annotations

import os
import pickle

import numpy as np

from plan_ene import _native, _plan_ene
from plan_ene._arrays import c_array

__all__ = ["Evolver", "rollout", "episode_seeds"]


class Evolver:
    """ENE, ask/tell: ``ask()`` a population, evaluate it, ``tell(fitness)``.

    Make one with :meth:`plan`, :meth:`mlp` or :meth:`flat`. The same seed
    gives the same run as the Rust API (``ene_evolve::AskTell`` over the
    population ``ene_control::train_control`` draws). Keyword arguments
    beyond the shape are ENE's operator parameters
    (``plan_ene._plan_ene.EVOLVER_KEYS``), e.g. ``strategy="less-selective"``.

    >>> ev = Evolver.flat(dim=3, population=10, seed=0)
    >>> for _ in range(20):
    ...     w = ev.ask().matrices[0][:, 0, :]          # (population, dim)
    ...     ev.tell(-np.abs(w - 0.5).sum(axis=1))
    >>> ev.generation
    20
    """

    def __init__(self, inner, seed, evolver):
        self._inner = inner
        self._seed = seed
        self._evolver = dict(evolver)

    @classmethod
    def plan(cls, outputs, inputs, population=50, seed=0, **evolver):
        """PLAN genomes: ``outputs × inputs`` weights from U(−1, 1) and one
        random pool activation each."""
        return cls(_plan_ene.Evolver.plan(outputs, inputs, population, seed, evolver or None), seed, evolver)

    @classmethod
    def mlp(cls, sizes, population=50, seed=0, activation=None, **evolver):
        """MLP genomes of layer ``sizes`` (inputs, hidden units…, outputs),
        each hidden layer starting with ``activation`` (random if None)."""
        inner = _plan_ene.Evolver.mlp(list(sizes), population, seed, activation, evolver or None)
        return cls(inner, seed, evolver)

    @classmethod
    def flat(cls, dim, population=50, seed=0, **evolver):
        """Flat genomes: a vector of ``dim`` weights, no activations."""
        return cls(_plan_ene.Evolver.flat(dim, population, seed, evolver or None), seed, evolver)

    @classmethod
    def from_population(cls, population, seed=0, **evolver):
        """An evolver starting from genomes of your own (a
        :class:`plan_ene.Population`, e.g. ``Population.from_arrays``)."""
        inner = _plan_ene.Evolver.restore(population, seed, 0, None, None, evolver or None)
        return cls(inner, seed, evolver)

    def checkpoint(self, path):
        """Saves everything the run's next generations depend on (written
        atomically): :meth:`resume` continues exactly where this left off."""
        generation, population, best, last_best, step = self._inner.state()
        state = {
            "format": 3,
            "seed": self._seed,
            "evolver": self._evolver,
            "generation": generation,
            "population": population,
            "best": best,
            "last_best": last_best,
            "step": step,
        }
        path = os.fspath(path)
        tmp = f"{path}.tmp-{os.getpid()}"
        with open(tmp, "wb") as f:
            pickle.dump(state, f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)

    @classmethod
    def resume(cls, path):
        """The evolver of a :meth:`checkpoint`."""
        with open(path, "rb") as f:
            state = pickle.load(f)
        # Format 1 came before the success rule's state: its runs had none;
        # format 2 before weighted recombination's path and mean, which
        # its runs could not use.
        if not isinstance(state, dict) or state.get("format") not in (1, 2, 3):
            raise ValueError(f"{path}: not an Evolver checkpoint")
        step = state.get("step")
        if state["format"] == 2 and step is not None:
            step = (*step, [], [])
        inner = _plan_ene.Evolver.restore(
            state["population"],
            state["seed"],
            state["generation"],
            state["best"],
            state["last_best"],
            state["evolver"] or None,
            step,
        )
        return cls(inner, state["seed"], state["evolver"])

    def ask(self):
        """The genomes to evaluate now: a :class:`plan_ene.Population` whose
        ``matrices`` are ``(population, rows, cols)`` arrays (PLAN:
        ``(population, outputs, inputs)``) and ``activations`` each genome's
        activation names."""
        return self._inner.ask()

    def tell(self, fitness):
        """The fitness of ``ask()``'s genomes, in order (higher is better)."""
        self._inner.tell(c_array(np.reshape(fitness, -1), np.float64))

    @property
    def best(self):
        """``(population of one, fitness)`` of the best genome told, or None."""
        return self._inner.best

    @property
    def generation(self):
        """Generations told so far."""
        return self._inner.generation

    def run(self, fitness_fn, generations, checkpoint=None, target=None):
        """Calls ``fitness_fn(population)`` (a 1-D array of fitness values
        back) and tells it, ``generations`` times (fewer if the best fitness
        reaches ``target``); with ``checkpoint`` a path, the evolver is saved
        there after every generation (see :meth:`resume`). The best fitness
        of each generation."""
        history = []
        for _ in range(generations):
            fitness = np.reshape(fitness_fn(self.ask()), -1)
            self.tell(fitness)
            history.append(float(np.max(fitness)))
            if checkpoint is not None:
                self.checkpoint(checkpoint)
            if target is not None and history[-1] >= target:
                break
        return history


def rollout(population, env_id, episodes=1, seed=0, generation=0):
    """The mean return of every genome of ``population`` (PLAN or MLP, from
    :meth:`Evolver.ask`) on the native ``env_id`` over ``episodes`` episodes,
    all in Rust threads. The episodes are those the Rust trainer plays in
    ``generation`` of a run seeded ``seed`` (:func:`episode_seeds`). A task
    whose engine is missing raises ``ImportError`` naming what to install."""
    _native.require(env_id)
    return _plan_ene.rollout_returns(population, env_id, episodes, seed, generation)


def episode_seeds(seed, generation, episodes):
    """The episode seeds of ``generation`` of a run seeded ``seed``."""
    return _plan_ene.generation_seeds(seed, generation, episodes)
