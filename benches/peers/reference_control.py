"""The reference's ENE on gymnasium: seconds to solve a control task.

    VENV/bin/python benches/peers/reference_control.py ENV POLICY POP EPISODES GENERATIONS SEED BUDGET_S STATES

ENV is CartPole-v1 or Pendulum-v1; POLICY is `plan` (the reference's PLAN
genomes from `ene.define_genomes`) or `mlp` (16 tanh hidden units). Every
genome of a generation plays the same EPISODES gymnasium seeds; its fitness
is the mean return, given to `ene.evolver` (aggressive policy, its
defaults). After each generation its best genome plays the held-out
episodes, which start from STATES (a JSON list of internal states: our
own held-out start states, so both sides are judged on the same
episodes); the task counts as solved when that mean reaches the threshold
(CartPole 475, Pendulum -200). Observations pass through the same running normaliser
as ours (statistics frozen within a generation, clipped to ±5), so the two
sides differ only in the evolver, the environment and the language.

Pendulum's PLAN genome gets two output rows and acts on the first: the
reference's evolver fails on one-row genomes (ALGORITHM.md §8).

Prints one JSON object: generations run, the generation and second the
task was solved at (null if not), the best held-out return, seconds.
"""
import json
import os
import random
import sys
import time
import warnings

import numpy as np

warnings.simplefilter("ignore")
sys.stderr = open(os.devnull, "w")  # the reference's progress bars cannot be turned off
import gymnasium as gym  # noqa: E402
from pyerualjetwork import ene  # noqa: E402
from pyerualjetwork.cpu.activation_functions import apply_activation  # noqa: E402

THRESHOLD = {"CartPole-v1": 475.0, "Pendulum-v1": -200.0}


class Normaliser:
    def __init__(self, dim):
        self.n, self.mean, self.m2 = 0, np.zeros(dim), np.zeros(dim)
        self.frozen = (np.zeros(dim, np.float32), np.ones(dim, np.float32))

    def push(self, x):
        self.n += 1
        d = x - self.mean
        self.mean += d / self.n
        self.m2 += d * (x - self.mean)

    def freeze(self):
        var = self.m2 / self.n if self.n > 1 else np.ones_like(self.m2)
        std = np.where(var > 1e-8, np.sqrt(var), 1.0)
        self.frozen = (self.mean.astype(np.float32), std.astype(np.float32))

    def __call__(self, x):
        m, s = self.frozen
        return np.clip((x - m) / s, -5, 5)


def act(kind, w, a, obs, continuous):
    x = obs[None, :].astype(np.float32)
    if kind == "plan":
        out = apply_activation(x, a if isinstance(a, list) else [a]) @ w.T
    else:
        h = apply_activation(x @ w[0].T, a[0] if isinstance(a[0], list) else [a[0]])
        out = h @ w[1].T
    out = out[0]
    return np.array([2.0 * np.tanh(out[0])], np.float32) if continuous else int(np.argmax(out))


def start(env, seed, state):
    obs, _ = env.reset(seed=seed)
    if state is None:
        return obs
    u = env.unwrapped
    u.state = np.array(state, dtype=np.float64)
    return u._get_obs() if hasattr(u, "_get_obs") else np.array(u.state, dtype=np.float32)


def episode(env, kind, w, a, seed, norm, record, state=None):
    obs = start(env, seed, state)
    total, continuous = 0.0, isinstance(env.action_space, gym.spaces.Box)
    while True:
        if record:
            norm.push(obs)
        obs, r, term, trunc, _ = env.step(act(kind, w, a, norm(obs), continuous))
        total += r
        if term or trunc:
            return total


def main():
    name, kind, pop, episodes, generations, seed, budget, states = sys.argv[1:9]
    states = json.loads(states)
    pop, episodes, generations, seed, budget = int(pop), int(episodes), int(generations), int(seed), float(budget)
    np.random.seed(seed)
    random.seed(seed)
    env = gym.make(name)
    dim = env.observation_space.shape[0]
    outputs = env.action_space.n if hasattr(env.action_space, "n") else 2
    if kind == "plan":
        weights, acts = ene.define_genomes(dim, outputs, pop)
    else:
        weights, acts = ene.define_genomes(dim, outputs, pop, neurons=[16], activation_functions=["tanh"])
    norm = Normaliser(dim)
    start, best, solved = time.perf_counter(), -np.inf, None
    for g in range(generations):
        seeds = [seed * 1_000_003 + g * 1000 + e for e in range(episodes)]
        fitness = np.array([
            np.mean([episode(env, kind, weights[i], acts[i], s, norm, True) for s in seeds])
            for i in range(pop)
        ])
        b = int(np.argmax(fitness))
        held = np.mean([episode(env, kind, weights[b], acts[b], 0, norm, False, st) for st in states])
        best = max(best, held)
        if held >= THRESHOLD[name]:
            solved = (g, time.perf_counter() - start)
            break
        if time.perf_counter() - start > budget:
            break
        weights, acts = ene.evolver(weights, acts, g + 1, fitness, bar_status=False, is_mlp=kind == "mlp")[:2]
        norm.freeze()
    print(json.dumps({
        "generations": g + 1,
        "solved_generation": None if solved is None else solved[0],
        "solved_seconds": None if solved is None else solved[1],
        "best_held_out": float(best),
        "seconds": time.perf_counter() - start,
    }))


if __name__ == "__main__":
    main()
