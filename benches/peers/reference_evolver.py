"""Time one reference ene.evolver generation for 10 x 64 PLAN genomes at
P = 26, 100, 1000 (the workload of benches/benches/evolve.rs).
VENV/bin/python benches/peers/reference_evolver.py"""
import time, warnings, sys, numpy as np, random
warnings.simplefilter("ignore")
from pyerualjetwork import ene
for P in (26, 100, 1000):
    rng = np.random.default_rng(P)
    base = rng.uniform(-1, 1, (P, 10, 64)).astype(np.float32)
    fitness = np.array([(i * 7919 % P) / P for i in range(P)], dtype=np.float32)
    ts = []
    reps = 30 if P < 1000 else 5
    for r in range(reps):
        w = base.copy(); acts = [["linear", "tanh"] for _ in range(P)]
        t = time.perf_counter()
        ene.evolver(w, acts, 1, fitness, bar_status=False)
        ts.append(time.perf_counter() - t)
    print(f"reference evolver P={P:5d}: median {np.median(ts)*1e3:8.3f} ms", flush=True)
