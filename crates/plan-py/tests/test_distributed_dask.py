"""The same evaluation on a local Dask cluster, loopback only."""

import faulthandler

import numpy as np
import pytest
from sklearn.datasets import load_iris

from plan_ene import Evolver
from plan_ene.distributed import DaskEvaluator, LocalEvaluator

distributed = pytest.importorskip("distributed", reason="Dask is not installed (cargo xtask test-python installs it)")


@pytest.fixture(scope="module")
def client(tmp_path_factory):
    faulthandler.dump_traceback_later(300, exit=True)
    cluster = distributed.LocalCluster(
        host="127.0.0.1",
        dashboard_address=None,
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        local_directory=str(tmp_path_factory.mktemp("dask")),
    )
    c = distributed.Client(cluster, timeout=60)
    try:
        yield c
    finally:
        c.close()
        cluster.close()
        faulthandler.cancel_dump_traceback_later()


def test_dask_gives_the_in_process_history(client):
    local = LocalEvaluator.for_env("CartPole-v1", episodes=3, seed=3)
    expected = local.run(Evolver.plan(outputs=2, inputs=4, population=16, seed=3), generations=6)
    ev = DaskEvaluator.for_env(client, "CartPole-v1", episodes=3, seed=3, subbatch_size=5, timeout=120)
    assert ev.run(Evolver.plan(outputs=2, inputs=4, population=16, seed=3), generations=6) == expected


def test_dask_data_set_scores_as_in_process(client):
    X, y = load_iris(return_X_y=True)
    X = ((X - X.mean(0)) / X.std(0)).astype(np.float32)
    population = Evolver.plan(outputs=3, inputs=4, population=12, seed=1).ask()
    ev = DaskEvaluator.for_data(client, X, y, timeout=120)
    np.testing.assert_array_equal(ev.evaluate(population, 0), LocalEvaluator.for_data(X, y).evaluate(population, 0))
