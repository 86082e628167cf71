"""Population evaluation on a real local Ray cluster, loopback only, bounded
in time, shut down always."""

import faulthandler
import shutil
import threading
import time

import numpy as np
import pytest
from sklearn.datasets import load_iris

from plan_ene import Evolver
from plan_ene.distributed import EvaluationError, LocalEvaluator, RayEvaluator, init_local_ray

ray = pytest.importorskip("ray", reason="Ray is not installed (cargo xtask test-python installs it)")


@pytest.fixture(scope="module")
def cluster(tmp_path_factory):
    folder = tmp_path_factory.mktemp("ray")
    # The whole module is bounded: a hung cluster ends the run with a trace.
    faulthandler.dump_traceback_later(420, exit=True)
    init_local_ray(folder, num_cpus=2)
    try:
        yield
    finally:
        ray.shutdown()
        faulthandler.cancel_dump_traceback_later()
        shutil.rmtree(folder, ignore_errors=True)


def cartpole(seed=3):
    return Evolver.plan(outputs=2, inputs=4, population=16, seed=seed)


def test_two_actors_give_the_in_process_history(cluster):
    local = LocalEvaluator.for_env("CartPole-v1", episodes=3, seed=3).run(cartpole(), generations=8)
    for actors in (1, 2):
        with RayEvaluator.for_env("CartPole-v1", episodes=3, seed=3, num_actors=actors, subbatch_size=5) as ev:
            evolver = cartpole()
            assert ev.run(evolver, generations=8) == local, actors
            assert evolver.generation == 8


def test_data_set_put_once_scores_as_in_process(cluster):
    X, y = load_iris(return_X_y=True)
    X = ((X - X.mean(0)) / X.std(0)).astype(np.float32)
    local = LocalEvaluator.for_data(X, y)
    population = Evolver.plan(outputs=3, inputs=4, population=12, seed=1).ask()
    with RayEvaluator.for_data(X, y, num_actors=2) as ev:
        np.testing.assert_array_equal(ev.evaluate(population, 0), local.evaluate(population, 0))


def test_an_actor_killed_mid_generation_is_retried_with_the_same_results(cluster):
    # About a second per sub-batch of two genomes: the kill lands while
    # the actors evaluate.
    slow = dict(env_id="Pendulum-v1", episodes=2000, seed=0)
    population = Evolver.mlp([3, 32, 32, 1], population=8, seed=0).ask()
    expected = LocalEvaluator.for_env(**slow).evaluate(population, 0)
    with RayEvaluator.for_env(**slow, num_actors=2, subbatch_size=2, max_retries=2) as ev:
        victim = ev.actors[0]
        killer = threading.Timer(0.3, lambda: ray.kill(victim, no_restart=True))
        killer.start()
        started = time.monotonic()
        got = ev.evaluate(population, 0)
        killer.join()
        assert victim not in ev.actors, "the dead actor was replaced"
    np.testing.assert_array_equal(got, expected)
    assert time.monotonic() - started < 120


def test_retries_that_run_out_raise_and_leave_the_evolver_resumable(cluster, tmp_path):
    uninterrupted = Evolver.plan(outputs=2, inputs=4, population=16, seed=5)
    expected = LocalEvaluator.for_env("CartPole-v1", episodes=2, seed=5).run(uninterrupted, generations=6)

    evolver = Evolver.plan(outputs=2, inputs=4, population=16, seed=5)
    path = tmp_path / "run.ckpt"
    with RayEvaluator.for_env("CartPole-v1", episodes=2, seed=5, num_actors=2, max_retries=0) as ev:
        history = ev.run(evolver, generations=3, checkpoint=path)
        before = evolver.ask().matrices[0].copy()
        for actor in ev.actors:
            ray.kill(actor, no_restart=True)
        with pytest.raises(EvaluationError, match="max_retries=0"):
            ev.step(evolver)
    # Not told: the evolver is as it was before ask().
    assert evolver.generation == 3
    np.testing.assert_array_equal(evolver.ask().matrices[0], before)
    # A new driver resumes from the checkpoint and ends where the
    # uninterrupted run did.
    resumed = Evolver.resume(path)
    assert resumed.generation == 3
    with RayEvaluator.for_env("CartPole-v1", episodes=2, seed=5, num_actors=2) as ev:
        history += ev.run(resumed, generations=3)
    assert history == expected
    np.testing.assert_array_equal(resumed.ask().matrices[0], uninterrupted.ask().matrices[0])
