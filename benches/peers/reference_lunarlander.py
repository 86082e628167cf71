"""The LunarLander cases of `cargo xtask bench-peers`, on gymnasium 1.4.0's
LunarLanderContinuous-v3 (lunarlander-requirements.txt):

    VENV/bin/python benches/peers/reference_lunarlander.py steps SECONDS
    VENV/bin/python benches/peers/reference_lunarlander.py landing SECONDS
    VENV/bin/python benches/peers/reference_lunarlander.py generation GENERATIONS

`steps`: `env.step` per second with a fixed action (0.3, 0.3: the main
engine on, so the lander stays in flight and Box2D solves every step),
episodes reset as they end. `landing`: the same with the golden files'
linear controller acting (its episodes land and come to rest, so resets
and resting steps weigh in). `generation`: seconds of one ENE generation
with the reference's PLAN genomes (`ene.define_genomes`, population 300,
one episode each, raw observations, actions divided by their largest
magnitude as in the reference's LunarLander scripts), then `ene.evolver`;
the median over GENERATIONS generations. Prints one JSON number.
"""
import json
import statistics
import sys
import time

import numpy as np
from reference_mujoco import ene, gym, steps  # quiets the reference on import
from pyerualjetwork.cpu.activation_functions import apply_activation

ENV = "LunarLanderContinuous-v3"
CONTROLLER = np.array(
    [
        [0.0, -10.0, 0.0, -10.0, 0.0, 0.0, 0.0, 0.0],
        [-5.0, 0.0, -10.0, 0.0, 10.0, 20.0, 0.0, 0.0],
    ],
    dtype=np.float32,
)
BIAS = np.array([-1.5, 0.0], dtype=np.float32)


def landing(seconds):
    env = gym.make(ENV)
    obs, _ = env.reset(seed=0)
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(100):
            action = np.clip(CONTROLLER @ obs + BIAS, -1.0, 1.0)
            obs, _, term, trunc, _ = env.step(action)
            n += 1
            if term or trunc:
                obs, _ = env.reset(seed=n)
    return n / (time.perf_counter() - start)


def episode(env, w, a, seed):
    obs, _ = env.reset(seed=seed)
    total = 0.0
    while True:
        out = (apply_activation(obs[None, :].astype(np.float32), a if isinstance(a, list) else [a]) @ w.T)[0]
        peak = np.max(np.abs(out))
        action = out / peak if peak > 0 else np.zeros_like(out)
        obs, r, term, trunc, _ = env.step(np.clip(action, -1.0, 1.0).astype(np.float32))
        total += r
        if term or trunc:
            return total


def generation(generations):
    env = gym.make(ENV)
    pop = 300
    weights, acts = ene.define_genomes(8, 2, pop)
    times = []
    for g in range(generations):
        start = time.perf_counter()
        fitness = np.array([episode(env, weights[i], acts[i], g * 1000 + i) for i in range(pop)])
        weights, acts = ene.evolver(weights, acts, g + 1, fitness, bar_status=False)[:2]
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    command, arg = sys.argv[1], sys.argv[2]
    if command == "steps":
        out = steps(ENV, float(arg))
    elif command == "landing":
        out = landing(float(arg))
    elif command == "generation":
        out = generation(int(arg))
    else:
        raise SystemExit(f"unknown command {command}")
    print(json.dumps(out))


if __name__ == "__main__":
    main()
