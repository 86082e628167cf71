"""Time the reference's `nn.learn` on the workloads of benches/benches/train.rs
and report its test accuracy over seeds, for side-by-side comparison.

    VENV/bin/python benches/peers/reference_learn.py DATA_DIR [SEEDS]

DATA_DIR holds heart-splits/ (the reference's exact heart-disease split);
digits comes from this repository's fixtures with our 80/20 split exported
by `cargo xtask export-splits --seed 0 --out target/splits.json`.
The settings are the paper's: pop 100, 100 generations, fit start for
heart disease; pop 26, 20 generations for digits.
"""
import contextlib
import io
import json
import os
import random
import sys
import time
import warnings

import numpy as np

warnings.simplefilter("ignore")
sys.stderr = open(os.devnull, "w")  # its progress bars cannot be turned off
from pyerualjetwork import ene, model_ops, nn  # noqa: E402


def load(path):
    rows = open(path).read().strip().splitlines()[1:]
    arr = np.array([[float(v) for v in r.split(",")] for r in rows])
    return arr[:, :-1], arr[:, -1].astype(int)


def scale(train, test):
    mean, std = train.mean(axis=0), train.std(axis=0)
    std[std == 0] = 1.0
    return ((train - mean) / std).astype(np.float32), ((test - mean) / std).astype(np.float32)


def run(x, y, xt, yt, pop, gens, seeds):
    c = int(max(y.max(), yt.max()) + 1)
    oh, oht = np.eye(c, dtype=np.float32)[y], np.eye(c, dtype=np.float32)[yt]
    accs, secs = [], []
    for s in range(seeds):
        np.random.seed(s)
        random.seed(s)
        t = time.perf_counter()
        with contextlib.redirect_stdout(io.StringIO()):  # it prints every model it trains
            model = nn.learn(x, oh, genetic_optimizer=lambda *a, **k: ene.evolver(*a, **k),
                             iter=gens, pop_size=pop, fit_start=True)
        secs.append(time.perf_counter() - t)
        accs.append(float(nn.evaluate(xt, oht, model)[model_ops.get_acc()]))
    return accs, secs


def main():
    data_dir = sys.argv[1]
    seeds = int(sys.argv[2]) if len(sys.argv) > 2 else 10
    out = {}
    x, y = load(os.path.join(data_dir, "heart-splits", "heart-0.2-train.csv"))
    xt, yt = load(os.path.join(data_dir, "heart-splits", "heart-0.2-test.csv"))
    x, xt = scale(x, xt)
    out["heart"] = run(x, y, xt, yt, 100, 100, seeds)
    splits = json.load(open("target/splits.json"))
    d = next(e for e in splits if e["dataset"] == "digits")
    arr = np.loadtxt(d["file"], delimiter=",")
    tr, te = np.array(d["train"]), np.array(d["test"])
    x, xt = scale(arr[tr, :-1], arr[te, :-1])
    out["digits"] = run(x, arr[tr, -1].astype(int), xt, arr[te, -1].astype(int), 26, 20, seeds)
    for name, (accs, secs) in out.items():
        print(f"reference {name:7s} seconds/run median {np.median(secs):.3f}  "
              f"test accuracy mean {np.mean(accs):.4f} min {min(accs):.4f} max {max(accs):.4f}",
              file=sys.__stdout__)


if __name__ == "__main__":
    main()
