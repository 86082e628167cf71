"""The MuJoCo cases of `cargo xtask bench-peers`, on gymnasium 1.4.0 +
MuJoCo 3.17.0 (mujoco-requirements.txt):

    VENV/bin/python benches/peers/reference_mujoco.py steps ENV SECONDS
    VENV/bin/python benches/peers/reference_mujoco.py generation GENERATIONS
    VENV/bin/python benches/peers/reference_mujoco.py train ENV POP EPISODES GENERATIONS SEED STATES [THRESHOLD]

`steps`: gymnasium's `env.step` per second with a fixed action (0.3 on
every actuator), episodes reset as they end: what a Python rollout costs
before any policy runs. `generation`: seconds of one ENE generation on
HalfCheetah-v5 with the reference's PLAN genomes (`ene.define_genomes`,
population 50, one episode each, actions tanh of the outputs as ours),
then `ene.evolver`; the median over GENERATIONS generations. `train`: the
reference's ENE with PLAN genomes on ENV (Pusher-v5): every genome of a
generation plays the same EPISODES seeds, observations through the same
running normaliser as ours (reference_control.py's), actions tanh scaled
to the bounds; after each generation its best genome plays the held-out
episodes, which start from STATES (a JSON list of qpos ++ qvel: our own
held-out start states); THRESHOLD is `ene.evolver`'s
`weight_mutate_threshold` (default 16, the reference's). Prints one JSON
value.
"""
import json
import os
import random
import statistics
import sys
import time
import warnings

import numpy as np

warnings.simplefilter("ignore")
sys.stderr = open(os.devnull, "w")  # the reference's progress bars cannot be turned off
import gymnasium as gym  # noqa: E402
from pyerualjetwork import ene  # noqa: E402
from pyerualjetwork.cpu.activation_functions import apply_activation  # noqa: E402
from reference_control import Normaliser  # noqa: E402


def steps(name, seconds):
    env = gym.make(name)
    env.reset(seed=0)
    action = np.full(env.action_space.shape, 0.3, dtype=np.float32)
    n, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        for _ in range(100):
            _, _, term, trunc, _ = env.step(action)
            n += 1
            if term or trunc:
                env.reset(seed=n)
    return n / (time.perf_counter() - start)


def act(w, a, obs, low, high):
    out = apply_activation(obs[None, :].astype(np.float32), a if isinstance(a, list) else [a]) @ w.T
    return (low + (np.tanh(out[0]) + 1.0) * 0.5 * (high - low)).astype(np.float32)


def episode(env, w, a, seed, norm, record, state=None):
    obs, _ = env.reset(seed=seed)
    if state is not None:
        raw = env.unwrapped
        state = np.array(state, dtype=np.float64)
        raw.set_state(state[: raw.model.nq], state[raw.model.nq:])
        obs = raw._get_obs()
    low, high = env.action_space.low, env.action_space.high
    total = 0.0
    while True:
        if record:
            norm.push(obs)
        obs, r, term, trunc, _ = env.step(act(w, a, norm(obs), low, high))
        total += r
        if term or trunc:
            return total


def generation(generations):
    env = gym.make("HalfCheetah-v5")
    weights, acts = ene.define_genomes(17, 6, 50)
    identity = Normaliser(17)  # never frozen: passes observations through
    times = []
    for g in range(generations):
        start = time.perf_counter()
        fitness = np.array([episode(env, weights[i], acts[i], g * 100 + i, identity, False) for i in range(50)])
        weights, acts = ene.evolver(weights, acts, g + 1, fitness, bar_status=False)[:2]
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def train(name, pop, episodes, generations, seed, states, threshold):
    np.random.seed(seed)
    random.seed(seed)
    env = gym.make(name)
    dim = env.observation_space.shape[0]
    weights, acts = ene.define_genomes(dim, env.action_space.shape[0], pop)
    norm = Normaliser(dim)
    start, best, curve = time.perf_counter(), -np.inf, []
    for g in range(generations):
        seeds = [seed * 1_000_003 + g * 1000 + e for e in range(episodes)]
        fitness = np.array([
            np.mean([episode(env, weights[i], acts[i], s, norm, True) for s in seeds]) for i in range(pop)
        ])
        b = int(np.argmax(fitness))
        held = float(np.mean([episode(env, weights[b], acts[b], 0, norm, False, st) for st in states]))
        best = max(best, held)
        curve.append(held)
        weights, acts = ene.evolver(
            weights, acts, g + 1, fitness, bar_status=False, weight_mutate_threshold=threshold
        )[:2]
        norm.freeze()
    return {
        "generations": generations,
        "solved_generation": None,
        "solved_seconds": None,
        "best_held_out": best,
        "seconds": time.perf_counter() - start,
    }


def main():
    command, args = sys.argv[1], sys.argv[2:]
    if command == "steps":
        out = steps(args[0], float(args[1]))
    elif command == "generation":
        out = generation(int(args[0]))
    elif command == "train":
        name, pop, episodes, generations, seed, states = args[:6]
        threshold = float(args[6]) if len(args) > 6 else 16
        out = train(name, int(pop), int(episodes), int(generations), int(seed), json.loads(states), threshold)
    else:
        raise SystemExit(f"unknown command {command}")
    print(json.dumps(out))


if __name__ == "__main__":
    main()
