"""ENE's ask/tell over numpy."""

import numpy as np
import pytest

from plan_ene import Evolver, PlanError, _plan_ene, rollout
from plan_ene.evolver import episode_seeds


def sphere(population):
    w = population.matrices[0][:, 0, :]
    return -((w - 0.5) ** 2).sum(axis=1)


def test_shapes_of_what_ask_returns():
    plan = Evolver.plan(outputs=3, inputs=5, population=8, seed=0).ask()
    assert plan.kind == "plan" and len(plan) == 8
    assert [m.shape for m in plan.matrices] == [(8, 3, 5)]
    assert all(len(a) >= 1 for a in plan.activations)
    mlp = Evolver.mlp([4, 6, 2], population=4, seed=0, activation="tanh").ask()
    assert [m.shape for m in mlp.matrices] == [(4, 6, 4), (4, 2, 6)]
    assert mlp.activations == [["tanh"]] * 4
    flat = Evolver.flat(dim=7, population=6, seed=0).ask()
    assert [m.shape for m in flat.matrices] == [(6, 1, 7)] and flat.activations == [[]] * 6
    assert len(flat.slice(2, 5)) == 3


def test_same_seed_same_run_other_seed_other_run():
    def run(seed):
        ev = Evolver.flat(dim=5, population=20, seed=seed)
        return ev.run(sphere, 15), ev.ask().matrices[0]

    (h1, w1), (h2, w2), (h3, w3) = run(1), run(1), run(2)
    assert h1 == h2 and np.array_equal(w1, w2)
    assert h1 != h3


def test_ask_tell_improves_a_sphere():
    ev = Evolver.flat(dim=4, population=30, seed=0)
    history = ev.run(sphere, 60)
    assert history[-1] > history[0]
    best, fitness = ev.best
    assert fitness == max(history)
    assert best.matrices[0].shape == (1, 1, 4)


def test_ask_tell_with_rollout_is_the_rust_trainer():
    # The Rust API's train_control with the same seed, population and
    # episodes: the same best return in every generation.
    seed, population, generations, episodes = 5, 20, 8, 3
    rust = _plan_ene.train_control_history("CartPole-v1", population, generations, episodes, seed)
    ev = Evolver.plan(outputs=2, inputs=4, population=population, seed=seed)
    ours = []
    for g in range(generations):
        returns = rollout(ev.ask(), "CartPole-v1", episodes=episodes, seed=seed, generation=g)
        ev.tell(returns)
        ours.append(float(returns.max()))
        if returns.max() >= 500.0:
            break
    assert ours == rust[: len(ours)]
    assert len(episode_seeds(seed, 0, episodes)) == episodes


def test_evolver_options_are_checked():
    Evolver.flat(dim=3, population=4, seed=0, strategy="less-selective", deviations="reference")
    with pytest.raises(PlanError, match="unknown evolver parameter `nope`"):
        Evolver.flat(dim=3, population=4, seed=0, nope=1)
    with pytest.raises(PlanError, match="fitness_bias"):
        Evolver.flat(dim=3, population=4, seed=0, fitness_bias=2.0)
    with pytest.raises(PlanError):
        Evolver.flat(dim=3, population=3, seed=0)


def test_tell_checks_its_fitness():
    ev = Evolver.flat(dim=3, population=4, seed=0)
    with pytest.raises(PlanError):
        ev.tell(np.zeros(3))
    with pytest.raises(PlanError):
        ev.tell(np.array([0.0, np.nan, 1.0, 2.0]))
    ev.tell(np.zeros(4))
    assert ev.generation == 1
