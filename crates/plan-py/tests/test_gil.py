"""Rust computations run without the GIL: other Python threads go on."""

import threading
import time

import numpy as np

from plan_ene import Evolver, PLANClassifier, rollout


def ticks_during(call):
    """Runs `call` while another thread records the times it gets to run;
    returns (start, end, ticks)."""
    ticks, stop = [], threading.Event()

    def spin():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.0005)

    t = threading.Thread(target=spin)
    t.start()
    time.sleep(0.05)
    start = time.perf_counter()
    call()
    end = time.perf_counter()
    stop.set()
    t.join()
    return start, end, [x for x in ticks if start <= x <= end]


def assert_python_ran_throughout(start, end, ticks):
    # With the GIL held by one Rust call the other thread would not run
    # at all until it returned: no tick inside, one gap as long as the call.
    assert end - start > 0.2, "the call should be long enough to tell"
    points = [start, *ticks, end]
    longest_gap = max(b - a for a, b in zip(points, points[1:]))
    assert len(ticks) > 20 and longest_gap < 0.5 * (end - start), (len(ticks), longest_gap, end - start)


def test_fit_releases_the_gil():
    rng = np.random.default_rng(0)
    X = rng.standard_normal((20_000, 32)).astype(np.float32)
    y = (X[:, 0] > 0).astype(int)
    clf = PLANClassifier(generations=60)
    assert_python_ran_throughout(*ticks_during(lambda: clf.fit(X, y)))


def test_predict_releases_the_gil():
    rng = np.random.default_rng(1)
    X = rng.standard_normal((400_000, 64)).astype(np.float32)
    y = (X[:, 0] > 0).astype(int)
    clf = PLANClassifier(mode="cumulative", activations="tanh+sigmoid+relu").fit(X[:1000], y[:1000])

    def predict_many():
        for _ in range(20):
            clf.predict_proba(X)

    assert_python_ran_throughout(*ticks_during(predict_many))


def test_rollout_releases_the_gil():
    ev = Evolver.mlp([3, 64, 64, 1], population=64, seed=0)
    population = ev.ask()
    assert_python_ran_throughout(*ticks_during(lambda: rollout(population, "Pendulum-v1", episodes=40)))
