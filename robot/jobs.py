"""Many independent, seeded jobs on Dask distributed: the one way the long runs are spread out.

``run_jobs(fn, jobs, setup, options)`` calls ``fn(state, job)`` for every job and returns the
results in job order. ``state`` is built once per worker process by ``setup`` (a World and the
models, say), which travels to the workers pickled inside a Dask worker plugin: nothing is read
from a shared file system. With ``workers=1`` and no scheduler the jobs run in this process;
otherwise on a ``LocalCluster`` of ``workers`` processes (one thread each: pybullet is per
process), or on the running cluster at ``scheduler``. Each job carries its own seed, so the
results do not depend on how many workers there are or which one ran what.
"""
from __future__ import annotations

import logging
import os
import time
import uuid
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Callable, Generic, Sequence, TypeVar

from robot.errors import EngineError

J = TypeVar("J")
R = TypeVar("R")
S = TypeVar("S")
ProgressFn = Callable[[int, int], None]
CONNECT_TIMEOUT_S = 10.0
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class EngineOptions:
    """Where jobs run: ``workers`` local processes (1: this process), or a running cluster."""

    workers: int = 1
    scheduler: str | None = None          # e.g. tcp://10.0.0.5:8786 (`dask scheduler` prints it)
    progress: bool = True                 # a tqdm bar on stderr, drawn only on a terminal
    label: str = "jobs"
    connect_timeout_s: float = CONNECT_TIMEOUT_S

    @property
    def distributed(self) -> bool:
        return self.scheduler is not None or self.workers > 1


@dataclass(frozen=True)
class WorkerSetup(Generic[S]):
    """How a worker builds its state once: ``build(*args)`` (module-level callable, picklable
    arguments). A state with a ``close()`` method is closed when the run ends."""

    build: Callable[..., S]
    args: tuple = ()


@dataclass
class RunStats:
    """What a run cost (timings: not part of any result that must be reproducible)."""

    jobs: int
    workers: int
    engine: str                           # "in-process", "local cluster" or the scheduler's address
    startup_s: float                      # cluster start + worker state built
    wall_s: float                         # jobs submitted to last result
    worker_rss_mb: list[float] = field(default_factory=list)   # per worker, after its jobs


@dataclass
class JobRun(Generic[R]):
    results: list[R]
    stats: RunStats


def rss_mb() -> float:
    """This process's resident memory, MB."""
    import psutil

    return psutil.Process().memory_info().rss / 2 ** 20


def _close(state: Any) -> None:
    close = getattr(state, "close", None)
    if callable(close):
        close()


class _StateHolder:
    """One worker's state, built in ``setup`` and closed in ``teardown`` (as a Dask worker plugin:
    see ``_plugin_class``)."""

    def __init__(self, setup: WorkerSetup) -> None:
        self.spec = setup
        self.state: Any = None

    def setup(self, worker=None) -> None:
        self.state = self.spec.build(*self.spec.args)

    def teardown(self, worker=None) -> None:
        _close(self.state)
        self.state = None


def _plugin_class() -> type:
    """``_StateHolder`` as a ``distributed.WorkerPlugin``, made on first use: importing
    distributed costs over a second, which the in-process path never pays."""
    from distributed.diagnostics.plugin import WorkerPlugin

    cls = type("_StatePlugin", (_StateHolder, WorkerPlugin), {"__module__": __name__})
    globals()["_StatePlugin"] = cls
    return cls


def __getattr__(name: str) -> Any:       # unpickling ``robot.jobs._StatePlugin`` on a worker
    if name == "_StatePlugin":
        return _plugin_class()
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")


def _call(fn: Callable[[Any, Any], Any], plugin: str, job: Any) -> Any:
    from distributed import get_worker

    return fn(get_worker().plugins[plugin].state, job)


def _bar(options: EngineOptions, progress: ProgressFn | None) -> tuple[ProgressFn | None, Callable[[], None]]:
    if progress is not None or not options.progress:
        return progress, lambda: None
    from robot.log import progress_bar

    bars: list = []

    def update(done: int, total: int) -> None:
        if not bars:
            bars.append(progress_bar(total, options.label))
        bars[0].update(done - bars[0].n)

    return update, lambda: bars[0].close() if bars else None


def run_jobs(fn: Callable[[S, J], R], jobs: Sequence[J], setup: WorkerSetup[S],
             options: EngineOptions = EngineOptions(), progress: ProgressFn | None = None,
             cost: Callable[[J], float] | None = None) -> JobRun[R]:
    """``[fn(state, job) for job in jobs]`` on the engine ``options`` names, in job order.
    ``progress(done, total)`` is called as results arrive (default: a terminal progress bar);
    ``cost(job)``, an estimate of a job's cost: the dearest are sent first, so that no worker is
    left with a long job at the end (the results do not depend on it)."""
    update, close_bar = _bar(options, progress)
    try:
        if not options.distributed:
            return _in_process(fn, list(jobs), setup, update)
        with _quiet_dask():
            return _submit(fn, list(jobs), setup, options, update, cost)
    finally:
        close_bar()


def _in_process(fn, jobs: list, setup: WorkerSetup, update: ProgressFn | None) -> JobRun:
    t0 = time.perf_counter()
    state = setup.build(*setup.args)
    started = time.perf_counter()
    try:
        results = []
        for i, job in enumerate(jobs, 1):
            results.append(fn(state, job))
            if update:
                update(i, len(jobs))
        return JobRun(results, RunStats(len(jobs), 1, "in-process", started - t0, time.perf_counter() - started,
                                        [round(rss_mb(), 1)]))
    finally:
        _close(state)


def connect(options: EngineOptions):
    """A Dask client: to ``options.scheduler``, or to a new local cluster of ``options.workers``
    single-threaded processes. The caller closes it (``close_client``)."""
    from distributed import Client, LocalCluster

    if options.scheduler:
        try:
            client = Client(options.scheduler, timeout=options.connect_timeout_s)
        except (OSError, TimeoutError) as exc:
            raise EngineError(f"cannot reach the Dask scheduler at {options.scheduler} ({exc}); start one with "
                              "`dask scheduler` (and workers with `dask worker ADDRESS`), or drop --scheduler "
                              "to run on a local cluster") from None
        try:
            client.wait_for_workers(1, timeout=options.connect_timeout_s)
        except (OSError, TimeoutError):
            client.close()
            raise EngineError(f"the Dask scheduler at {options.scheduler} has no workers; start some with "
                              f"`dask worker {options.scheduler}`") from None
        return client
    cluster = LocalCluster(n_workers=max(1, options.workers), threads_per_worker=1, processes=True,
                           dashboard_address=None, memory_limit=0,
                           scheduler_kwargs={"dashboard_address": ":0"},    # its HTTP routes on a free port silence_logs=logging.ERROR,
                           env=_worker_env())
    return Client(cluster)


def check_scheduler(options: EngineOptions) -> None:
    """Fail early (EngineError) when ``options.scheduler`` cannot be reached or has no workers."""
    if options.scheduler:
        with _quiet_dask():
            connect(options).close()


def _worker_env() -> dict[str, str]:
    """Environment of local worker processes: one BLAS thread, quiet Dask, this home directory."""
    env = {"OMP_NUM_THREADS": "1", "DASK_LOGGING__DISTRIBUTED": "error"}
    if os.environ.get("ROBOT_ASSISTANT_HOME"):
        env["ROBOT_ASSISTANT_HOME"] = os.environ["ROBOT_ASSISTANT_HOME"]
    return env


def close_client(client) -> None:
    """Close a client from ``connect`` and the local cluster it started (a running one stays)."""
    cluster = client.cluster
    client.close()
    if cluster is not None:
        cluster.close()


@contextmanager
def _quiet_dask():
    """Dask's own INFO lines (workers starting, plugins registered) stay out of the CLI's log."""
    import distributed  # noqa: F401  (its import sets the logger's level from Dask's config)

    logger = logging.getLogger("distributed")
    level = logger.level
    logger.setLevel(logging.ERROR)
    try:
        yield
    finally:
        logger.setLevel(level)


def _submit(fn, jobs: list, setup: WorkerSetup, options: EngineOptions, update: ProgressFn | None,
            cost: Callable[[Any], float] | None) -> JobRun:
    from distributed import as_completed

    """Run the jobs on the cluster ``options`` names; the workers' state is closed however it ends."""
    t0 = time.perf_counter()
    client = connect(options)
    name = f"robot-jobs-{uuid.uuid4().hex[:12]}"
    registered = False
    try:
        plugin = globals().get("_StatePlugin") or _plugin_class()
        client.register_plugin(plugin(setup), name=name)
        registered = True
        started = time.perf_counter()
        order = sorted(range(len(jobs)), key=lambda i: -cost(jobs[i])) if cost else list(range(len(jobs)))
        futures = client.map(_call, [fn] * len(jobs), [name] * len(jobs), [jobs[i] for i in order],
                             key=[f"{name}-{i}" for i in order], pure=False)
        index = {f.key: i for i, f in zip(order, futures)}
        results: list = [None] * len(jobs)
        try:
            for done, fut in enumerate(as_completed(futures), 1):
                results[index[fut.key]] = fut.result()
                if update:
                    update(done, len(jobs))
        except BaseException:
            client.cancel(futures)
            raise
        wall = time.perf_counter() - started
        rss = client.run(rss_mb)
        engine = options.scheduler or "local cluster"
        stats = RunStats(len(jobs), len(rss), engine, started - t0, wall, [round(v, 1) for v in rss.values()])
        return JobRun(results, stats)
    finally:
        if registered:
            try:
                client.unregister_worker_plugin(name)      # closes every worker's state (a running cluster stays clean)
            except Exception as exc:  # noqa: BLE001  (a worker gone already: nothing left to close)
                log.debug("unregister %s: %s", name, exc)
        close_client(client)
