"""Time the reference's plan_fit and predict on 100,000 x 64 rows, 10 classes
(the workload of benches/benches/plan.rs). VENV/bin/python benches/peers/reference_plan.py"""
import time, warnings, numpy as np
warnings.simplefilter("ignore")
from pyerualjetwork import nn
from pyerualjetwork.cpu.activation_functions import apply_activation
rng = np.random.default_rng(0)
x = (rng.random((100_000, 64), dtype=np.float32) * 6 - 3)
y = np.eye(10, dtype=np.float32)[np.arange(100_000) % 10]
for acts in (["linear"], ["tanh", "sigmoid", "relu"]):
    ts = []; tp = []
    for _ in range(15):
        t = time.perf_counter(); w = nn.plan_fit(x, y, activations=acts); ts.append(time.perf_counter() - t)
        t = time.perf_counter(); l = apply_activation(x, acts) @ w.T; p = np.exp(l - l.max(1, keepdims=True)); p /= p.sum(1, keepdims=True); tp.append(time.perf_counter() - t)
    print(f"reference {'+'.join(acts):18s} fit {np.median(ts)*1e3:7.2f} ms   predict {np.median(tp)*1e3:7.2f} ms")
