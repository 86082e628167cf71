"""The reference's side of `cargo xtask bench-peers`.

    VENV/bin/python benches/peers/workloads.py WORKLOAD REPS [DATA_DIR SPLITS_JSON]

Runs WORKLOAD REPS times after an untimed warm-up (at least one run and
WARM_UP_S seconds, the figure our side uses) and prints the seconds of each
run as a JSON list. Workloads (the shapes of our criterion benches):
`fit-linear-N`, `predict-linear-N`, `fit-tsr-N`, `predict-tsr-N` (N rows ×
64 features × 10 classes; tsr = tanh+sigmoid+relu), `evolver-P` (one
generation of P 10×64 genomes), `learn-heart` (the reference's exact 20 %
split, pop 100, 100 generations, fit start) and `learn-digits` (our seed-0
split, pop 26, 20 generations).
"""
import contextlib
import io
import json
import os
import sys
import time
import warnings

import numpy as np

warnings.simplefilter("ignore")
sys.stderr = open(os.devnull, "w")  # the reference's progress bars cannot be turned off
from pyerualjetwork import ene, nn  # noqa: E402
from pyerualjetwork.cpu.activation_functions import apply_activation  # noqa: E402

TSR = ["tanh", "sigmoid", "relu"]


def scaled(x, xt=None):
    mean, std = x.mean(axis=0), x.std(axis=0)
    std[std == 0] = 1.0
    return ((x - mean) / std).astype(np.float32), None if xt is None else ((xt - mean) / std).astype(np.float32)


def workload(name, data_dir, splits):
    rng = np.random.default_rng(0)
    kind, _, size = name.rpartition("-")
    if kind in ("fit-linear", "predict-linear", "fit-tsr", "predict-tsr"):
        n = int(size)
        x = rng.random((n, 64), dtype=np.float32) * 6 - 3
        y = np.eye(10, dtype=np.float32)[np.arange(n) % 10]
        acts = ["linear"] if "linear" in kind else TSR
        if kind.startswith("fit"):
            return lambda: nn.plan_fit(x, y, activations=acts)
        w = nn.plan_fit(x, y, activations=acts)

        def predict():
            logits = apply_activation(x, acts) @ w.T
            p = np.exp(logits - logits.max(axis=1, keepdims=True))
            return p / p.sum(axis=1, keepdims=True)
        return predict
    if kind == "evolver":
        p = int(size)
        base = rng.uniform(-1, 1, (p, 10, 64)).astype(np.float32)
        fitness = np.array([(i * 7919 % p) / p for i in range(p)], dtype=np.float32)
        return lambda: ene.evolver(base.copy(), [["linear", "tanh"] for _ in range(p)], 1, fitness, bar_status=False)
    if name == "learn-heart":
        def load(part):
            rows = open(os.path.join(data_dir, "heart-splits", f"heart-0.2-{part}.csv")).read().strip().splitlines()[1:]
            return np.array([[float(v) for v in r.split(",")] for r in rows])
        arr = load("train")
        x, _ = scaled(arr[:, :-1])
        y = np.eye(2, dtype=np.float32)[arr[:, -1].astype(int)]
        gens, pop = 100, 100
    elif name == "learn-digits":
        d = next(e for e in json.load(open(splits)) if e["dataset"] == "digits")
        arr = np.loadtxt(d["file"], delimiter=",")[np.array(d["train"])]
        x, _ = scaled(arr[:, :-1])
        y = np.eye(10, dtype=np.float32)[arr[:, -1].astype(int)]
        gens, pop = 20, 26
    else:
        raise SystemExit(f"unknown workload {name}")

    def learn():
        with contextlib.redirect_stdout(io.StringIO()):
            nn.learn(x, y, genetic_optimizer=lambda *a, **k: ene.evolver(*a, **k), iter=gens, pop_size=pop, fit_start=True)
    return learn

WARM_UP_S = 0.2  # WARM_UP_S in xtask/src/peers.rs


def main():
    name, reps = sys.argv[1], int(sys.argv[2])
    data_dir = sys.argv[3] if len(sys.argv) > 3 else ""
    splits = sys.argv[4] if len(sys.argv) > 4 else ""
    run = workload(name, data_dir, splits)
    # Warm-up, by time as on our side; the first nn.learn of a process
    # alone pays about 0.5 s.
    start = time.perf_counter()
    run()
    while time.perf_counter() - start < WARM_UP_S:
        run()
    times = []
    for _ in range(reps):
        t = time.perf_counter()
        run()
        times.append(time.perf_counter() - t)
    sys.__stdout__.write(json.dumps(times) + "\n")


if __name__ == "__main__":
    main()
