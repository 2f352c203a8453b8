"""robot.jobs: results in job order, one state per worker, the same on a local cluster, and an
unreachable scheduler named with how to fix it."""
from __future__ import annotations

import os

import pytest

from robot.errors import EngineError
from robot.jobs import EngineOptions, WorkerSetup, run_jobs


class Counter:
    """A worker state that counts its jobs and records being closed."""

    closed: list[int] = []

    def __init__(self, k: int) -> None:
        self.k, self.jobs = k, 0

    def close(self) -> None:
        Counter.closed.append(self.jobs)


def times_k(state: Counter, job: int) -> tuple[int, int]:
    state.jobs += 1
    return job * state.k, os.getpid()


def test_in_process_keeps_job_order_builds_one_state_and_closes_it():
    Counter.closed.clear()
    seen = []
    run = run_jobs(times_k, list(range(7)), WorkerSetup(Counter, (3,)), EngineOptions(workers=1),
                   progress=lambda done, total: seen.append((done, total)))
    assert [r for r, _ in run.results] == [3 * i for i in range(7)]
    assert {pid for _, pid in run.results} == {os.getpid()}
    assert Counter.closed == [7] and seen[-1] == (7, 7) and len(seen) == 7
    assert run.stats.workers == 1 and run.stats.engine == "in-process" and run.stats.worker_rss_mb[0] > 0


def test_an_unreachable_scheduler_says_how_to_fix_it():
    with pytest.raises(EngineError, match="cannot reach the Dask scheduler at tcp://127.0.0.1:9.*dask scheduler"):
        run_jobs(times_k, [1], WorkerSetup(Counter, (1,)),
                 EngineOptions(scheduler="tcp://127.0.0.1:9", connect_timeout_s=1.0, progress=False))


@pytest.mark.slow
def test_a_local_cluster_gives_the_same_results_in_job_order_from_two_processes():
    run = run_jobs(times_k, list(range(40)), WorkerSetup(Counter, (5,)), EngineOptions(workers=2, progress=False),
                   cost=lambda job: job % 7)                   # sent in another order, returned in job order
    assert [r for r, _ in run.results] == [5 * i for i in range(40)]
    assert os.getpid() not in {pid for _, pid in run.results}
    assert run.stats.workers == 2 and len(run.stats.worker_rss_mb) == 2 and run.stats.engine == "local cluster"


def fails_on_three(state: Counter, job: int) -> int:
    if job == 3:
        raise ValueError("job 3 fails")
    return job


def test_a_failing_job_raises_its_error_and_the_state_is_still_closed():
    Counter.closed.clear()
    with pytest.raises(ValueError, match="job 3 fails"):
        run_jobs(fails_on_three, list(range(6)), WorkerSetup(Counter, (1,)), EngineOptions(workers=1, progress=False))
    assert Counter.closed == [0]
