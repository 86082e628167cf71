"""ENE generations per second on CartPole-v1 and Pendulum-v1, evaluated
in-process (Rust threads) and on a local loopback Ray cluster with 1 and 2
actors, and Ray's cost per generation (an evaluation that costs nothing:
PLAN genomes scored on 8 samples). Prints JSON. Run by `cargo xtask
bench-distributed`.

    VENV/bin/python benches/peers/distributed_scaling.py TEMP_DIR"""
import json
import sys
import time

import numpy as np
import ray

from plan_ene import Evolver
from plan_ene.distributed import LocalEvaluator, RayEvaluator, Task, init_local_ray

TASKS = {
    "CartPole-v1": (lambda: Evolver.plan(outputs=2, inputs=4, population=50, seed=0), 3, 20),
    "Pendulum-v1": (lambda: Evolver.mlp([3, 16, 1], population=50, seed=0, activation="tanh"), 3, 10),
}


def rate(evaluator, make, generations):
    evolver = make()
    evaluator.step(evolver)  # warm: actors started, pools spun up
    start = time.perf_counter()
    for _ in range(generations):
        evaluator.step(evolver)
    return generations / (time.perf_counter() - start)


init_local_ray(sys.argv[1], num_cpus=2)
out = {}
try:
    for env_id, (make, episodes, generations) in TASKS.items():
        row = {"in_process": rate(LocalEvaluator.for_env(env_id, episodes), make, generations)}
        for actors in (1, 2):
            with RayEvaluator.for_env(env_id, episodes, num_actors=actors) as ev:
                row[f"ray_{actors}"] = rate(ev, make, generations)
        out[env_id] = row
    x = np.zeros((8, 4), np.float32)
    y = np.arange(8) % 2
    population = Evolver.plan(outputs=2, inputs=4, population=50, seed=0).ask()
    for actors in (1, 2):
        with RayEvaluator.for_data(x, y, num_actors=actors) as ev:
            ev.evaluate(population, 0)
            times = []
            for g in range(30):
                t = time.perf_counter()
                ev.evaluate(population, g)
                times.append(time.perf_counter() - t)
        local = LocalEvaluator(Task(x=x, targets=y.astype(np.int64), n_classes=2))
        base = []
        for g in range(30):
            t = time.perf_counter()
            local.evaluate(population, g)
            base.append(time.perf_counter() - t)
        out[f"overhead_{actors}"] = float(np.median(times) - np.median(base))
finally:
    ray.shutdown()
print(json.dumps(out))
