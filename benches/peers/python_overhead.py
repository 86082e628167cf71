"""The Python binding's cost at 10^5 x 64, 10 classes (the workload of
benches/benches/plan.rs): `ours` times PLANClassifier.fit/predict beside the
Rust API they wrap, in the same process and on the same numpy buffer
(plan_ene._plan_ene.RustApiBench: PlanParams::fit_view, and
predict_proba_view with the argmax), call by call, in alternating order; `reference` times the reference's plan_fit and predict. Prints JSON:
seconds of every call. Run by `cargo xtask bench-python`.

    VENV/bin/python benches/peers/python_overhead.py ours|reference [REPS]"""
import json
import sys
import time
import warnings

import numpy as np

which = sys.argv[1]
reps = int(sys.argv[2]) if len(sys.argv) > 2 else 15
rng = np.random.default_rng(0)
x = rng.random((100_000, 64), dtype=np.float32) * 6 - 3
y = np.arange(100_000) % 10


def timed(f):
    t = time.perf_counter()
    f()
    return time.perf_counter() - t


out = {}
for acts in (["linear"], ["tanh", "sigmoid", "relu"]):
    name = "+".join(acts)
    if which == "ours":
        from plan_ene import PLANClassifier, _plan_ene

        rust = _plan_ene.RustApiBench(x, y, 10, acts)
        # The reference's plan_fit does not scale: compare like with like.
        clf = PLANClassifier(mode="cumulative", activations=acts, standardize=False).fit(x, y)
        r = {"rust_fit": [], "binding_fit": [], "rust_predict": [], "binding_predict": []}
        calls = {
            "rust_fit": lambda: rust.fit(x),
            "binding_fit": lambda: timed(lambda: clf.fit(x, y)),
            "rust_predict": lambda: rust.predict(x),
            "binding_predict": lambda: timed(lambda: clf.predict(x)),
        }
        for i in range(reps):
            # Each side first every other time: neither inherits the
            # other's cache state more often.
            for op in ("fit", "predict"):
                sides = ("rust", "binding") if i % 2 == 0 else ("binding", "rust")
                for side in sides:
                    r[f"{side}_{op}"].append(calls[f"{side}_{op}"]())
    else:
        warnings.simplefilter("ignore")
        from pyerualjetwork import nn
        from pyerualjetwork.cpu.activation_functions import apply_activation

        onehot = np.eye(10, dtype=np.float32)[y]

        def predict(w):
            logits = apply_activation(x, acts) @ w.T
            p = np.exp(logits - logits.max(1, keepdims=True))
            return (p / p.sum(1, keepdims=True)).argmax(1)

        r = {"reference_fit": [], "reference_predict": []}
        for _ in range(reps):
            t = time.perf_counter()
            w = nn.plan_fit(x, onehot, activations=acts)
            r["reference_fit"].append(time.perf_counter() - t)
            r["reference_predict"].append(timed(lambda: predict(w)))
    out[name] = r
print(json.dumps(out))
