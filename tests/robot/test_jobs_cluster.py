"""On a 2-worker Dask cluster started here, `bench --quick` and a one-setup-per-task-type generalisation give
the 1-worker run's results bit for bit (the JSON without its timings)."""
from __future__ import annotations

import json

import pytest


@pytest.fixture(scope="module")
def scheduler():
    from distributed import LocalCluster

    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None,
                      scheduler_kwargs={"dashboard_address": ":0"}, memory_limit=0) as cluster:
        yield cluster.scheduler_address


@pytest.mark.slow
def test_bench_quick_on_a_two_worker_cluster_equals_one_worker(scheduler, tmp_path, capsys):
    from assistant.cli import main
    from bench.runner import reproducible

    args = ["bench", "--quick", "--no-extra-timing", "--out"]
    assert main(args + [str(tmp_path / "one"), "--workers", "1"]) == 0
    assert main(args + [str(tmp_path / "two"), "--scheduler", scheduler]) == 0
    one, two = (json.loads((tmp_path / d / "results.json").read_text()) for d in ("one", "two"))
    assert one["meta"]["engine"]["engine"] == "in-process"
    assert two["meta"]["engine"]["engine"] == scheduler and two["meta"]["engine"]["workers"] == 2
    assert one["meta"]["instructions"] == two["meta"]["instructions"] == 90
    assert json.dumps(reproducible(one), sort_keys=True) == json.dumps(reproducible(two), sort_keys=True)
    assert "2 worker(s)" in capsys.readouterr().out


@pytest.mark.slow
def test_a_one_setup_per_type_generalisation_on_a_two_worker_cluster_equals_one_worker(scheduler):
    from tasks.settings import TasksConfig
    from robot.jobs import EngineOptions
    from tasks.generalisation import reproducible, run, symbolic_world
    from tasks.setups import TASK_TYPES

    def once(engine: EngineOptions):
        return run("plan", 1, TASK_TYPES, symbolic_world, TasksConfig(), log=lambda s: None, engine=engine)

    one = once(EngineOptions(workers=1, progress=False))
    two = once(EngineOptions(scheduler=scheduler, progress=False))
    assert len(one.outcomes) == len(TASK_TYPES) and all(o.ok for o in one.outcomes)   # one setup per task type
    assert json.dumps(reproducible([one])) == json.dumps(reproducible([two]))


@pytest.mark.slow
def test_a_pybullet_replay_on_the_cluster_equals_the_one_in_this_process(scheduler, config):
    """The sim level's workers build their own worlds from the shipped config (oracle perception
    and one stack setup, taught on the symbolic tabletop, to stay short)."""
    from robot.jobs import EngineOptions
    from tasks.generalisation import Report, learn, reproducible, run, symbolic_world
    from tasks.simrun import sim_world_factory

    tasks = learn(("stack",), symbolic_world, config.tasks, Report("teach"), log=lambda s: None)
    factory = sim_world_factory(config, "oracle")
    try:
        reports = [run("sim", 1, ("stack",), factory, config.tasks, log=lambda s: None, engine=engine,
                       perception="oracle", config=config, tasks=tasks)
                   for engine in (EngineOptions(workers=1, progress=False), EngineOptions(scheduler=scheduler, progress=False))]
    finally:
        factory.close()
    assert len(reports[0].outcomes) == 1 and reports[0].outcomes[0].moves > 0
    assert json.dumps(reproducible(reports[:1])) == json.dumps(reproducible(reports[1:]))
