"""Population evaluation beyond one machine: Ray actors (as EvoTorch runs
them) or a Dask cluster, with the Rust evolver in the driver and Rust
rollouts (or data-set scoring) in the workers.

``pip install 'plan-ene[ray]'`` (or ``[dask]``). An evaluator splits the
population of :meth:`plan_ene.Evolver.ask` into sub-batches, evaluates them
where its workers are, writes the results back by index, and
:meth:`Evaluator.step` tells them to the evolver::

    import ray
    from plan_ene import Evolver
    from plan_ene.distributed import RayEvaluator

    ray.init()
    ev = Evolver.plan(outputs=2, inputs=4, population=50, seed=0)
    with RayEvaluator.for_env("CartPole-v1", episodes=3, seed=0, num_actors=2) as evaluator:
        history = evaluator.run(ev, generations=20)

What a genome scores depends only on the genome, the task and the
generation (the episodes are the trainer's for that generation, the
data set is the same everywhere), never on which worker ran it: a run is
the same with 1 actor, 2 or 64, and the same as in-process
(:class:`LocalEvaluator`).
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass

import numpy as np

from plan_ene import _plan_ene
from plan_ene._arrays import c_array
from plan_ene.evolver import rollout

__all__ = [
    "Task",
    "Evaluator",
    "LocalEvaluator",
    "RayEvaluator",
    "DaskEvaluator",
    "EvaluationError",
    "init_local_ray",
]


class EvaluationError(RuntimeError):
    """A generation could not be evaluated (its retries ran out); the
    evolver was not told, so it is as it was before ``ask()``."""


@dataclass(frozen=True)
class Task:
    """What a genome is scored on: episodes of a native environment
    (``env_id``, ``episodes``, the run's ``seed``), or a data set (``x``
    float32 samples as the genomes see them, ``targets`` class indices,
    ``n_classes``) for PLAN genomes (WALS fitness)."""

    env_id: str | None = None
    episodes: int = 1
    seed: int = 0
    x: object = None
    targets: object = None
    n_classes: int = 0

    def evaluate(self, population, generation):
        """The fitness of every genome of ``population`` in ``generation``."""
        if self.env_id is not None:
            return rollout(population, self.env_id, self.episodes, self.seed, generation)
        return _plan_ene.plan_fitness(
            population, c_array(self.x, np.float32), c_array(self.targets, np.int64), self.n_classes
        )

    def split(self):
        """The task without its data set, and the data set (``None`` for an
        environment): what evaluators send once and what they send with
        every sub-batch."""
        if self.env_id is not None:
            return self, None
        return Task(n_classes=self.n_classes), (self.x, self.targets)

    def with_data(self, data):
        """The task with the data set of :meth:`split` back (if any)."""
        if data is None:
            return self
        x, targets = data
        return Task(self.env_id, self.episodes, self.seed, x, targets, self.n_classes)


def _data_task(x, y):
    x = c_array(x, np.float32)
    classes, targets = np.unique(np.asarray(y), return_inverse=True)
    return Task(x=x, targets=targets.astype(np.int64).reshape(-1), n_classes=len(classes))


def _batches(n, size):
    return [(start, min(start + size, n)) for start in range(0, n, size)]


class Evaluator:
    """Evaluates populations; :meth:`step` and :meth:`run` drive an evolver
    with it."""

    def evaluate(self, population, generation):  # pragma: no cover - interface
        raise NotImplementedError

    def step(self, evolver):
        """Asks, evaluates, tells; the generation's fitness. If the
        evaluation fails the evolver is not told (as before ``ask()``)."""
        population = evolver.ask()
        fitness = self.evaluate(population, evolver.generation)
        evolver.tell(fitness)
        return fitness

    def run(self, evolver, generations, checkpoint=None, target=None):
        """:meth:`plan_ene.Evolver.run` with this evaluator as the fitness:
        ``generations`` steps (fewer if the best fitness reaches
        ``target``), the evolver saved to ``checkpoint`` after each if
        given. The best fitness of each generation."""
        return evolver.run(
            lambda population: self.evaluate(population, evolver.generation),
            generations,
            checkpoint=checkpoint,
            target=target,
        )

    def close(self):
        """Releases the workers."""

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


class LocalEvaluator(Evaluator):
    """In-process evaluation (Rust threads): the reference the distributed
    evaluators are the same as."""

    def __init__(self, task):
        self.task = task

    @classmethod
    def for_env(cls, env_id, episodes=1, seed=0):
        return cls(Task(env_id=env_id, episodes=episodes, seed=seed))

    @classmethod
    def for_data(cls, x, y):
        return cls(_data_task(x, y))

    def evaluate(self, population, generation):
        return self.task.evaluate(population, generation)


def init_local_ray(folder, num_cpus=2, object_store_memory=200_000_000):
    """Starts a Ray cluster on this machine bound to 127.0.0.1 only, with
    token authentication on, its temp dir and token file inside ``folder``
    (what the tests and ``cargo xtask bench-distributed`` run on). Stop it
    with ``ray.shutdown()``."""
    import secrets
    from pathlib import Path

    ray = _ray()
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    token = folder / "token"
    token.write_text(secrets.token_hex(32))
    # Without the first, Ray on Linux replaces 127.0.0.1 by the machine's
    # own address.
    os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"
    os.environ["RAY_USAGE_STATS_ENABLED"] = "0"
    os.environ["RAY_AUTH_MODE"] = "token"
    os.environ["RAY_AUTH_TOKEN_PATH"] = str(token)
    ray.init(
        num_cpus=num_cpus,
        _node_ip_address="127.0.0.1",
        include_dashboard=False,
        object_store_memory=object_store_memory,
        _temp_dir=str(folder),
        log_to_driver=False,
    )


def _ray():
    try:
        import ray
    except ImportError as e:  # pragma: no cover - optional extra
        raise ImportError("RayEvaluator needs Ray: pip install 'plan-ene[ray]'") from e
    return ray


class _ActorBody:
    """A Ray actor's state: the task, its data set fetched once from the
    object store."""

    def __init__(self, task, data=None, threads=1):
        # An actor is given `threads` CPUs: its Rust thread pool (made on
        # first use) takes as many, not one per core of the machine.
        os.environ["RAYON_NUM_THREADS"] = str(threads)
        self.task = task.with_data(data)

    def evaluate(self, population, generation):
        return self.task.evaluate(population, generation)


class RayEvaluator(Evaluator):
    """Evaluates on a Ray cluster (``ray.init()`` first): ``num_actors``
    actors (default: one per CPU of the cluster, ``cpus_per_actor`` each),
    each holding the task,
    the population split into sub-batches of ``subbatch_size`` (default:
    one per actor). A sub-batch whose actor dies is retried on another
    (a new actor replaces the dead one), up to ``max_retries`` times; every
    wait is bounded by ``timeout`` seconds."""

    def __init__(
        self, task, num_actors=None, subbatch_size=None, max_retries=2, timeout=600.0, cpus_per_actor=1
    ):
        ray = _ray()
        if not ray.is_initialized():
            raise RuntimeError("RayEvaluator needs a running Ray: call ray.init() first")
        self.num_actors = int(num_actors or max(1, int(ray.cluster_resources().get("CPU", 1))))
        self.subbatch_size = subbatch_size
        self.max_retries = max_retries
        self.timeout = timeout
        self._actor_task, data = task.split()
        # The data set travels once, through the object store.
        self._data_ref = None if data is None else ray.put(data)
        self._cpus = cpus_per_actor
        self._remote = ray.remote(num_cpus=cpus_per_actor)(_ActorBody)
        self.actors = [self._new_actor() for _ in range(self.num_actors)]

    @classmethod
    def for_env(cls, env_id, episodes=1, seed=0, **options):
        """Rollouts of ``env_id``: the trainer's episodes of each generation."""
        return cls(Task(env_id=env_id, episodes=episodes, seed=seed), **options)

    @classmethod
    def for_data(cls, x, y, **options):
        """PLAN genomes scored on ``(x, y)`` (WALS of accuracy and loss)."""
        return cls(_data_task(x, y), **options)

    def _new_actor(self):
        return self._remote.remote(self._actor_task, self._data_ref, self._cpus)

    def evaluate(self, population, generation):
        ray = _ray()
        n = len(population)
        size = self.subbatch_size or max(1, math.ceil(n / self.num_actors))
        batches = _batches(n, size)
        fitness = np.empty(n)
        retries = {b: 0 for b in batches}
        pending = {}
        queue = list(batches)
        turn = 0
        deadline = time.monotonic() + self.timeout
        while queue or pending:
            while queue:
                b = queue.pop(0)
                slot = turn % len(self.actors)
                turn += 1
                ref = self.actors[slot].evaluate.remote(population.slice(*b), generation)
                pending[ref] = (b, slot)
            left = deadline - time.monotonic()
            if left <= 0:
                raise EvaluationError(f"generation {generation}: no result within {self.timeout} s")
            done, _ = ray.wait(list(pending), num_returns=1, timeout=left)
            for ref in done:
                b, slot = pending.pop(ref)
                try:
                    fitness[b[0] : b[1]] = ray.get(ref, timeout=max(1.0, deadline - time.monotonic()))
                except (ray.exceptions.RayActorError, ray.exceptions.WorkerCrashedError) as e:
                    retries[b] += 1
                    if retries[b] > self.max_retries:
                        raise EvaluationError(
                            f"generation {generation}: genomes {b[0]}..{b[1]} failed "
                            f"{retries[b]} times (max_retries={self.max_retries}); last: {type(e).__name__}"
                        ) from e
                    self._replace(slot)
                    queue.append(b)
        return fitness

    def _replace(self, slot):
        """A new actor in place of the one at ``slot`` (dead or dying)."""
        ray = _ray()
        try:
            ray.kill(self.actors[slot], no_restart=True)
        except Exception:  # noqa: BLE001 - it may be gone already
            pass
        self.actors[slot] = self._new_actor()

    def close(self):
        ray = _ray()
        for actor in self.actors:
            try:
                ray.kill(actor, no_restart=True)
            except Exception:  # noqa: BLE001 - the cluster may be down already
                pass
        self.actors = []


def _evaluate_batch(task, data, population, generation):
    return task.with_data(data).evaluate(population, generation)


class DaskEvaluator(Evaluator):
    """Evaluates on a Dask cluster, a ``client.submit`` per sub-batch: the same
    interface as :class:`RayEvaluator` (the data set scattered to the
    workers once; Dask retries a failed sub-batch ``max_retries`` times)."""

    def __init__(self, client, task, subbatch_size=None, max_retries=2, timeout=600.0):
        self.client = client
        self.subbatch_size = subbatch_size
        self.max_retries = max_retries
        self.timeout = timeout
        workers = len(client.scheduler_info().get("workers", {})) or 1
        self.num_workers = workers
        self._task, data = task.split()
        # The data set is sent to every worker once; each sub-batch names it.
        self._data = None if data is None else client.scatter(data, broadcast=True)

    @classmethod
    def for_env(cls, client, env_id, episodes=1, seed=0, **options):
        return cls(client, Task(env_id=env_id, episodes=episodes, seed=seed), **options)

    @classmethod
    def for_data(cls, client, x, y, **options):
        return cls(client, _data_task(x, y), **options)

    def evaluate(self, population, generation):
        n = len(population)
        size = self.subbatch_size or max(1, math.ceil(n / self.num_workers))
        batches = _batches(n, size)
        futures = [
            self.client.submit(
                _evaluate_batch,
                self._task,
                self._data,
                population.slice(*b),
                generation,
                pure=False,
                retries=self.max_retries,
            )
            for b in batches
        ]
        from distributed import wait

        try:
            wait(futures, timeout=self.timeout)
            results = self.client.gather(futures)
        except Exception as e:  # noqa: BLE001 - Dask raises the task's error or a timeout
            for f in futures:
                f.cancel()
            raise EvaluationError(f"generation {generation}: {type(e).__name__}: {e}") from e
        fitness = np.empty(n)
        for (a, b), r in zip(batches, results):
            fitness[a:b] = r
        return fitness
