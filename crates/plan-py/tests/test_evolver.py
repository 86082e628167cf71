"""ENE's ask/tell over numpy."""

import pickle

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


@pytest.mark.parametrize(
    "env_id, shape, seed, population, generations, episodes",
    [("CartPole-v1", (2, 4), 5, 20, 8, 3), ("HalfCheetah-v5", (6, 17), 3, 8, 3, 1)],
)
def test_ask_tell_with_rollout_is_the_rust_trainer(env_id, shape, seed, population, generations, episodes, request):
    # The Rust API's train_control with the same seed, population and
    # episodes: the same best return in every generation (up to CartPole's
    # 500, where the Rust trainer stops).
    if env_id == "HalfCheetah-v5":
        request.getfixturevalue("mujoco")
    rust = _plan_ene.train_control_history(env_id, population, generations, episodes, seed)
    ev = Evolver.plan(outputs=shape[0], inputs=shape[1], population=population, seed=seed)
    ours = []
    for g in range(generations):
        returns = rollout(ev.ask(), env_id, episodes=episodes, seed=seed, generation=g)
        ev.tell(returns)
        ours.append(float(returns.max()))
        if env_id == "CartPole-v1" and returns.max() >= 500.0:
            break
    assert ours == rust[: len(ours)] and len(ours) > 0
    assert len(episode_seeds(seed, 0, episodes)) == episodes


def test_evolver_options_are_checked():
    Evolver.flat(dim=3, population=4, seed=0, strategy="less-selective", deviations="reference")
    Evolver.flat(dim=3, population=4, seed=0, block_scale="relative-to-best")
    Evolver.flat(dim=3, population=4, seed=0, weight_sigma=0.05, fitness_shaping="ranks")
    with pytest.raises(PlanError, match="sigma must be finite and positive"):
        Evolver.flat(dim=3, population=4, seed=0, weight_sigma=0.0)
    Evolver.flat(dim=3, population=4, seed=0, recombine_sigma=0.2)
    Evolver.flat(dim=3, population=4, seed=0, recombine_sigma=0.2, mirrored_steps=True)
    with pytest.raises(PlanError, match="mirrored_steps"):
        Evolver.flat(dim=3, population=4, seed=0, mirrored_steps=True)
    Evolver.flat(
        dim=3, population=4, seed=0, recombine_sigma=0.2, mirrored_steps=True, pairwise_selection=True
    )
    with pytest.raises(PlanError, match="pairwise_selection"):
        Evolver.flat(dim=3, population=4, seed=0, recombine_sigma=0.2, pairwise_selection=True)
    Evolver.flat(dim=3, population=4, seed=0, min_step_scale=0.1, max_activations=25)
    Evolver.flat(dim=3, population=4, seed=0, max_activations=None)
    with pytest.raises(PlanError, match=r"min_step_scale.*\(0, 1\]"):
        Evolver.flat(dim=3, population=4, seed=0, min_step_scale=0.0)
    with pytest.raises(PlanError, match="max_activations"):
        Evolver.flat(dim=3, population=4, seed=0, max_activations=0)
    with pytest.raises(PlanError, match="Weighted's sigma must be finite and positive"):
        Evolver.flat(dim=3, population=4, seed=0, recombine_sigma=float("nan"))
    with pytest.raises(PlanError, match="success rule"):
        Evolver.flat(dim=3, population=4, seed=0, recombine_sigma=0.2, weight_sigma=0.1)
    with pytest.raises(PlanError, match="max-abs, ranks"):
        Evolver.flat(dim=3, population=4, seed=0, fitness_shaping="rank")
    with pytest.raises(PlanError, match="fitness, relative-to-best"):
        Evolver.flat(dim=3, population=4, seed=0, block_scale="best")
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


@pytest.mark.parametrize(
    "make",
    [
        lambda: Evolver.plan(outputs=1, inputs=3, population=6, seed=0),
        lambda: Evolver.mlp([3, 4, 1], population=6, seed=0),
        lambda: Evolver.flat(dim=5, population=6, seed=0),
    ],
)
def test_populations_pickle_and_rebuild_from_their_arrays(make):
    import pickle

    population = make().ask()
    again = pickle.loads(pickle.dumps(population))
    assert again.kind == population.kind and len(again) == len(population)
    for a, b in zip(again.matrices, population.matrices):
        np.testing.assert_array_equal(a, b)
    assert again.activations == population.activations
    if population.kind != "flat":
        # The rebuilt genomes play as the originals do.
        np.testing.assert_array_equal(rollout(again, "Pendulum-v1"), rollout(population, "Pendulum-v1"))


def test_population_from_arrays_checks_its_parts():
    population = Evolver.mlp([3, 4, 1], population=2, seed=0).ask()
    m = population.matrices
    with pytest.raises(PlanError, match="chain|inputs"):
        plan_ene_population("mlp", [m[0], m[0]], population.activations)
    with pytest.raises(PlanError, match="genomes for"):
        plan_ene_population("mlp", m, population.activations[:1])
    with pytest.raises(PlanError, match="unknown genome kind"):
        plan_ene_population("tree", m, population.activations)
    # Any layout (an unpickled array may be strided): the same genomes.
    strided = plan_ene_population("mlp", [np.asfortranarray(m[0]), m[1][:, :, ::-1][:, :, ::-1]], population.activations)
    for a, b in zip(strided.matrices, m):
        np.testing.assert_array_equal(a, b)


def plan_ene_population(kind, matrices, activations):
    return _plan_ene.Population.from_arrays(kind, matrices, activations)


@pytest.mark.parametrize(
    "options",
    [
        {},
        {"weight_sigma": 0.3, "fitness_shaping": "ranks"},
        {"recombine_sigma": 0.3, "weight_sigma": 0.1, "weight_sigma_fixed": True},
    ],
    ids=["paper", "adaptive-steps", "recombination"],
)
def test_checkpoint_and_resume_continue_the_same_run(tmp_path, options):
    whole = Evolver.flat(dim=4, population=10, seed=2, strategy="less-selective", **options)
    expected = whole.run(sphere, 8)
    part = Evolver.flat(dim=4, population=10, seed=2, strategy="less-selective", **options)
    history = part.run(sphere, 5)
    part.checkpoint(tmp_path / "c.ckpt")
    resumed = Evolver.resume(tmp_path / "c.ckpt")
    assert resumed.generation == 5 and resumed.best[1] == part.best[1]
    history += resumed.run(sphere, 3)
    assert history == expected
    np.testing.assert_array_equal(resumed.ask().matrices[0], whole.ask().matrices[0])
    (tmp_path / "bad.ckpt").write_bytes(b"\x80\x04N.")
    with pytest.raises(ValueError, match="not an Evolver checkpoint"):
        Evolver.resume(tmp_path / "bad.ckpt")


def test_a_checkpoint_of_the_format_before_recombination_resumes(tmp_path):
    options = {"weight_sigma": 0.3, "fitness_shaping": "ranks"}
    ev = Evolver.flat(dim=4, population=10, seed=2, **options)
    ev.run(sphere, 3)
    ev.checkpoint(tmp_path / "now.ckpt")
    with open(tmp_path / "now.ckpt", "rb") as f:
        state = pickle.load(f)
    assert state["format"] == 3
    # Format 2 kept the factor and the sources only.
    state["format"], state["step"] = 2, state["step"][:2]
    with open(tmp_path / "old.ckpt", "wb") as f:
        pickle.dump(state, f)
    now, old = Evolver.resume(tmp_path / "now.ckpt"), Evolver.resume(tmp_path / "old.ckpt")
    assert now.run(sphere, 3) == old.run(sphere, 3)


def test_an_evolver_from_your_own_population():
    start = Evolver.flat(dim=3, population=6, seed=0).ask()
    a = Evolver.from_population(start, seed=4)
    b = Evolver.from_population(start, seed=4)
    assert a.run(sphere, 4) == b.run(sphere, 4)
    np.testing.assert_array_equal(a.ask().matrices[0], b.ask().matrices[0])
