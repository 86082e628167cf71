"""plan_ene.make_vec against gymnasium's SyncVectorEnv and AsyncVectorEnv
over gymnasium's own tasks, and EnvPool, at equal numbers of environments;
then ENE's ask/tell on HalfCheetah-v5 from Python against the same
generations through the Rust trainer. Run by `cargo xtask bench-vector`
(in a venv with the wheel, gymnasium with Box2D and MuJoCo, and EnvPool):

    python bench_vector.py ROUNDS

Every round measures every side once, in the same order, so a slow
moment of the machine falls on all of them; the report is the median of
the rounds. One JSON object on the last line of stdout.
"""

import json
import statistics
import sys
import time

import envpool
import gymnasium
import numpy as np
from gymnasium.vector import AsyncVectorEnv, AutoresetMode, SyncVectorEnv

import plan_ene
from plan_ene import Evolver, _plan_ene, rollout

NUM_ENVS = 8
# Steps of the whole vector per measurement: about a second for
# make_vec, more for the slower sides (they are given fewer).
TASKS = {"CartPole-v1": 20_000, "LunarLanderContinuous-v3": 4_000, "HalfCheetah-v5": 2_000}


def actions(space, n, count=64):
    """``count`` batches of random actions, drawn before the clock starts."""
    rng = np.random.default_rng(0)
    if isinstance(space, gymnasium.spaces.Discrete):
        return [rng.integers(0, space.n, size=n) for _ in range(count)]
    return [rng.uniform(space.low, space.high, size=(n, *space.shape)).astype(np.float32) for _ in range(count)]


def steps_per_second(envs, single_action_space, steps):
    # EnvPool takes its seed at construction; the others at reset.
    envs.reset() if isinstance(envs, envpool.python.envpool.EnvPoolMixin) else envs.reset(seed=0)
    batches = actions(single_action_space, NUM_ENVS)
    start = time.perf_counter()
    for i in range(steps):
        envs.step(batches[i % len(batches)])
    return steps * NUM_ENVS / (time.perf_counter() - start)


def sides(env_id):
    """Each side's vector of NUM_ENVS ``env_id`` and its single action space."""
    make = [lambda: gymnasium.make(env_id) for _ in range(NUM_ENVS)]
    ours = plan_ene.make_vec(env_id, NUM_ENVS)
    pool = envpool.make_gymnasium(env_id, num_envs=NUM_ENVS, seed=0)
    return {
        "make_vec": (ours, ours.single_action_space, 1),
        "SyncVectorEnv": (SyncVectorEnv(make, autoreset_mode=AutoresetMode.NEXT_STEP), ours.single_action_space, 4),
        "AsyncVectorEnv": (AsyncVectorEnv(make, autoreset_mode=AutoresetMode.NEXT_STEP), ours.single_action_space, 4),
        "EnvPool": (pool, pool.action_space, 1),
    }


def vector_rows(rounds):
    rows = []
    for env_id, steps in TASKS.items():
        vectors = sides(env_id)
        rates = {name: [] for name in vectors}
        for _ in range(rounds):
            for name, (envs, space, slower) in vectors.items():
                rates[name].append(steps_per_second(envs, space, steps // slower))
        for name, (envs, _, _) in vectors.items():
            if hasattr(envs, "close"):
                envs.close()
        rows.append({"env": env_id, "num_envs": NUM_ENVS, **{k: statistics.median(v) for k, v in rates.items()}})
        print(json.dumps(rows[-1]), file=sys.stderr)
    return rows


def ask_tell(population, generations, episodes, seed):
    """The README's ask/tell loop on HalfCheetah-v5, timed."""
    start = time.perf_counter()
    ev = Evolver.plan(outputs=6, inputs=17, population=population, seed=seed)
    best = []
    for g in range(generations):
        returns = rollout(ev.ask(), "HalfCheetah-v5", episodes=episodes, seed=seed, generation=g)
        ev.tell(returns)
        best.append(float(returns.max()))
    return time.perf_counter() - start, best


def rust_trainer(population, generations, episodes, seed):
    start = time.perf_counter()
    best = _plan_ene.train_control_history("HalfCheetah-v5", population, generations, episodes, seed)
    return time.perf_counter() - start, best


def ask_tell_row(rounds):
    population, generations, episodes, seed = 50, 10, 1, 0
    python, rust = [], []
    for _ in range(rounds):
        seconds, ours = ask_tell(population, generations, episodes, seed)
        python.append(seconds)
        seconds, theirs = rust_trainer(population, generations, episodes, seed)
        rust.append(seconds)
        if ours != theirs:
            raise SystemExit("the ask/tell loop left the Rust trainer's run")
    return {
        "env": "HalfCheetah-v5",
        "population": population,
        "generations": generations,
        "episodes": episodes,
        "python_seconds": statistics.median(python),
        "rust_seconds": statistics.median(rust),
    }


if __name__ == "__main__":
    rounds = int(sys.argv[1]) if len(sys.argv) > 1 else 3
    report = {"rounds": rounds, "vector": vector_rows(rounds), "ask_tell": ask_tell_row(rounds)}
    print(json.dumps(report))
