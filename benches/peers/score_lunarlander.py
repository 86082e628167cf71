"""Scores a LunarLander policy exported by `ene train --env LunarLanderContinuous-v3
--export FILE` in gymnasium 1.4.0's LunarLander-v3 (continuous), on the
held-out seeds it lists, and prints {"returns": [...]} as JSON.

    python benches/peers/score_lunarlander.py target/lunarlander-cross-check/policy.json

`cargo xtask cross-check-lunarlander` runs it in a venv made from
fixtures/golden/lunarlander-requirements.txt and compares with our
returns on the same seeds. The forward pass is written here from the
export's description (float32 throughout, as ours): observations
normalised and clipped, then a PLAN layer (W times the sum of the
potentiation's activations of the input) or MLP layers (each hidden layer
followed by its activation, the last one linear), then the action map.
"""
import json
import sys

import gymnasium as gym
import numpy as np

F = np.float32
ACTIVATIONS = {
    "linear": lambda x: x,
    "tanh": np.tanh,
    "relu": lambda x: np.maximum(x, F(0)),
    "sigmoid": lambda x: F(1) / (F(1) + np.exp(-x)),
    "leaky_relu": lambda x: np.where(x > 0, x, F(0.01) * x),
    "softsign": lambda x: x / (F(1) + np.abs(x)),
    "arctan": np.arctan,
    "sine": np.sin,
    "p_squared": lambda x: x * x,
}


def activation(name):
    if name not in ACTIVATIONS:
        sys.exit(f"score_lunarlander.py: activation {name!r} is not implemented here")
    return ACTIVATIONS[name]


def policy(export):
    layers = [
        np.asarray(l["weights"], dtype=F).reshape(l["rows"], l["cols"])
        for l in export["layers"]
    ]
    acts = [activation(a) for a in export["activations"]]
    norm = export["normalizer"]
    mean = np.asarray(norm["mean"], dtype=F) if norm else None
    std = np.asarray(norm["std"], dtype=F) if norm else None
    clip = F(norm["clip"]) if norm else None

    def forward(obs):
        x = obs.astype(F)
        if norm:
            x = np.clip((x - mean) / std, -clip, clip)
        if export["policy"] == "plan":
            x = sum(a(x) for a in acts)
            out = layers[0] @ x
        else:
            for i, w in enumerate(layers):
                x = w @ x
                if i < len(acts):
                    x = acts[i](x)
            out = x
        if export["action_map"] == "tanh":
            # Bounds [-1, 1]: lo + (tanh + 1) / 2 * (hi - lo).
            return F(-1) + (np.tanh(out) + F(1)) * F(0.5) * F(2)
        peak = np.max(np.abs(out))
        scale = F(1) / peak if peak > 0 else F(0)
        return np.clip(out * scale, F(-1), F(1))

    return forward


def main(path):
    with open(path) as f:
        export = json.load(f)
    act = policy(export)
    env = gym.make("LunarLander-v3", continuous=True)
    returns = []
    for seed in export["held_out_seeds"]:
        obs, _ = env.reset(seed=seed)
        total = 0.0
        while True:
            obs, reward, terminated, truncated, _ = env.step(act(obs))
            total += reward
            if terminated or truncated:
                break
        returns.append(total)
    print(json.dumps({"returns": returns}))


if __name__ == "__main__":
    main(sys.argv[1])
