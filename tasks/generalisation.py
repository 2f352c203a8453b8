"""Generalisation test: teach each task once, replay it on 50 seeded random new setups per type.

    python -m tasks.generalisation [--level plan|sim] [--n 50] [--types sort_color,...] [--out docs/TASKS.md]
                                   [--workers N] [--scheduler ADDRESS] [--json FILE]

Tasks are learned by teaching (never hard-coded): sort on the paper's Fig. 12a setup, put away
with one box, stack on three blocks; "sort by shape" replays the learned sort with the grouping
attribute replaced, and so does "sort by size" (``tasks.sizes``); "clear the table" is taught on a
table (everything into the box); "tidy up" is said, not shown: put away the red blocks, then stack
the green blocks, from the taught put away and stack (``tasks.composite``). ``--level plan`` runs on the symbolic tabletop (known labels, geometric
moves); ``--level sim`` runs the simulator (robot/sim) with the real skills and perception (``tasks.simrun``).
Success is judged on the world's truth after the replay; the report lists every failure's
cause and the mean number of moves against a lower bound. The sim setups are robot.jobs jobs
(``--workers`` local processes or the Dask cluster at ``--scheduler``): each worker gets the
config and the learned tasks with its setup; every setup has its own seed.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable, Protocol

from perception.records import Percept
from robot.config import REPO_ROOT, Config, load_config
from tasks.settings import TasksConfig
from robot.errors import RobotAssistantError
from robot.jobs import EngineOptions, WorkerSetup, check_scheduler, run_jobs
from robot.log import progress_enabled
from tasks.composite import compose, run_sequence
from tasks.definition import SEQUENCE, ObjectFilter, TaskDefinition, TaskStep
from tasks.episode import TeachingEpisode
from tasks.facts import WorldFacts, facts_from_percept
from tasks.goals import describe
from tasks.planner import Move, plan
from tasks.replay import ReplayResult, StepOutcome, execute
from tasks.setups import TASK_TYPES, Setup, minimum_moves, random_setup, to_items
from tasks.symbolic import SymbolicWorld


class TaskWorld(Protocol):
    """What the test drives: perceive, carry out a move, and judge the goal on the truth."""

    def percept(self) -> Percept: ...

    def apply(self, move: Move, facts: WorldFacts) -> StepOutcome: ...

    def truth_check(self, task_type: str) -> tuple[bool, str]: ...


TEACHING: dict[str, tuple[dict, str, list[tuple[str, str, str]], str | None]] = {
    # task word, scene, steps (moved id, relation, destination id), criterion said while teaching
    "sort": ({"surface": "ground", "objects": [
        {"id": "r1", "name": "block", "color": "red", "shape": "cuboid", "at": [-0.22, 0.58]},
        {"id": "g1", "name": "block", "color": "green", "shape": "cuboid", "at": [-0.08, 0.60]},
        {"id": "r2", "name": "block", "color": "red", "shape": "cuboid", "at": [0.06, 0.58]},
        {"id": "g2", "name": "block", "color": "green", "shape": "cuboid", "at": [0.20, 0.60]},
        {"id": "bb", "name": "box", "color": "brown", "size": [0.20, 0.16, 0.07], "at": [-0.15, 0.82]},
        {"id": "wb", "name": "box", "color": "white", "size": [0.20, 0.16, 0.07], "at": [0.15, 0.82]}]},
        "sort", [("r2", "in", "bb"), ("r1", "in", "bb"), ("g1", "in", "wb"), ("g2", "in", "wb")], None),
    "put away": ({"surface": "ground", "objects": [
        {"id": "a", "name": "block", "color": "blue", "shape": "cuboid", "at": [-0.15, 0.58]},
        {"id": "b", "name": "block", "color": "yellow", "shape": "triangular", "at": [0.05, 0.60]},
        {"id": "bx", "name": "box", "color": "brown", "size": [0.20, 0.16, 0.07], "at": [0.10, 0.82]}]},
        "put away", [("a", "in", "bx"), ("b", "in", "bx")], None),
    "stack": ({"surface": "ground", "objects": [
        {"id": "s1", "name": "block", "color": "red", "shape": "cuboid", "at": [-0.15, 0.60]},
        {"id": "s2", "name": "block", "color": "green", "shape": "cuboid", "at": [0.0, 0.62]},
        {"id": "s3", "name": "block", "color": "blue", "shape": "cuboid", "at": [0.15, 0.60]}]},
        "stack", [("s2", "on", "s1"), ("s3", "on", "s2")], None),
}
TEACHING["clear"] = ({"surface": "table", "table_height": 0.4, "objects": [
    {"id": "r1", "name": "block", "color": "red", "shape": "cuboid", "at": [-0.20, 0.58]},
    {"id": "a1", "name": "apple", "color": "red", "at": [0.02, 0.58]},
    {"id": "bx", "name": "box", "color": "brown", "size": [0.20, 0.16, 0.07], "at": [0.14, 0.82]}]},
    "clear the table", [("r1", "in", "bx"), ("a1", "in", "bx")], None)
TAUGHT_ON = {"clear": ObjectFilter()}            # what a teaching quantifies over (default: the blocks)
COMPOSED = {"tidy up": (TaskStep("put away", ObjectFilter("block", {"color": "red"})),   # said, not shown
                        TaskStep("stack", ObjectFilter("block", {"color": "green"})))}
REPLAY = {"sort_color": ("sort", None), "sort_shape": ("sort", "shape"), "put_away": ("put away", None),
          "stack": ("stack", None), "sort_size": ("sort", "size"), "clear_table": ("clear", None),
          "tidy_up": ("tidy up", None)}


def needed(word: str) -> set[str]:
    """The task words replaying ``word`` needs learned: itself, or a composed task's steps."""
    return {word} if word not in COMPOSED else {w for s in COMPOSED[word] for w in needed(s.word)}


def _key(facts: WorldFacts, scene_id: str) -> str:
    keys = [k for k, o in facts.objects.items() if o.scene_id == scene_id]
    if not keys:
        raise RuntimeError(f"teaching: object {scene_id} is not perceived")
    return keys[0]


def teach(world: TaskWorld, word: str, steps: list[tuple[str, str, str]], criterion: str | None,
          settings: TasksConfig) -> TeachingEpisode:
    """Carry out the teacher's instructions in ``world``, recording each like the dialog does."""
    episode = TeachingEpisode(word, TAUGHT_ON.get(word, ObjectFilter("block")), criterion, settings)
    for moved, relation, dest in steps:
        before = facts_from_percept(world.percept(), settings)
        move = Move(_key(before, moved), relation, _key(before, dest))
        outcome = world.apply(move, before)
        if not outcome.ok:
            raise RuntimeError(f"teaching step {moved} {relation} {dest} failed: {outcome.sentence}")
        episode.record("move", move.obj, relation, move.dest, before, facts_from_percept(world.percept(), settings))
    return episode


@dataclass
class Outcome:
    task_type: str
    seed: int
    ok: bool
    moves: int
    minimum: int
    cause: str = ""
    seconds: float = 0.0


@dataclass
class Report:
    level: str
    learned: dict[str, str] = field(default_factory=dict)      # word -> read-back
    teach_notes: dict[str, str] = field(default_factory=dict)  # word -> what the robot said
    outcomes: list[Outcome] = field(default_factory=list)


def run_setup(world: TaskWorld, task: TaskDefinition, task_type: str, setup: Setup,
              settings: TasksConfig, tasks: dict[str, TaskDefinition] | None = None) -> Outcome:
    criterion = REPLAY[task_type][1]
    t0 = time.perf_counter()
    if task.goal == SEQUENCE:
        done = run_sequence(task, (tasks or {}).get, world.apply, world.percept, settings)
        said, moves, robot_ok = done.sentence, done.moves, done.ok
    else:
        facts = facts_from_percept(world.percept(), settings)
        first = plan(task, facts, criterion, settings=settings)
        result: ReplayResult = execute(task, first, world.apply, world.percept, settings)
        said, moves, robot_ok = result.sentence, len(result.moves), result.ok
    ok, why = world.truth_check(task_type)
    cause = "" if ok else (why if robot_ok else f"{said} | truth: {why}")
    return Outcome(task_type, setup.seed, ok, moves, minimum_moves(task_type, setup.objects),
                   cause, time.perf_counter() - t0)


class SymbolicTaskWorld(SymbolicWorld):
    """The symbolic tabletop with a truth check (its percept is exact)."""

    def truth_check(self, task_type: str) -> tuple[bool, str]:
        from tasks.verify import verify

        word, criterion = REPLAY[task_type]
        if word in COMPOSED:                 # every step's goal holds at the end
            checks = [verify(TaskDefinition(s.word, "collect" if s.word == "put away" else "stack", s.objects,
                                            "in" if s.word == "put away" else "on"), self.percept())
                      for s in COMPOSED[word]]
            return all(c.ok for c in checks), " ".join(c.sentence for c in checks)
        probe = {"sort": TaskDefinition("sort", "partition", ObjectFilter("block"), group_by="color"),
                 "put away": TaskDefinition("put away", "collect", ObjectFilter("block")),
                 "clear": TaskDefinition("clear", "collect", ObjectFilter()),
                 "stack": TaskDefinition("stack", "stack", ObjectFilter("block"), "on")}[word]
        check = verify(probe, self.percept(), criterion)
        return check.ok, check.sentence


def symbolic_world(scene: dict, seed: int) -> SymbolicTaskWorld:
    return SymbolicTaskWorld(to_items(scene), seed=seed)


@dataclass(frozen=True)
class SetupJob:
    """One replay: a task type on its seeded random setup."""

    task_type: str
    seed: int


@dataclass
class Replayer:
    """A worker's state: how to make a world, the learned tasks and the task settings."""

    make_world: Callable[[dict, int], TaskWorld]
    tasks: dict[str, TaskDefinition]
    settings: TasksConfig
    owned: bool = False            # the world factory is this state's to close

    def close(self) -> None:
        if self.owned:
            self.make_world.close()


def sim_replayer(config: Config, perception: str, tasks: dict[str, TaskDefinition]) -> Replayer:
    """A worker's simulator replayer (its own world factory, closed with it)."""
    from tasks.simrun import sim_world_factory

    return Replayer(sim_world_factory(config, perception), tasks, config.tasks, owned=True)


def replay_setup(replayer: Replayer, job: SetupJob) -> Outcome:
    """Replay the task of ``job.task_type`` on its setup, judged on the world's truth."""
    setup = random_setup(job.task_type, job.seed)
    world = replayer.make_world(setup.scene(), job.seed)
    return run_setup(world, replayer.tasks[REPLAY[job.task_type][0]], job.task_type, setup, replayer.settings,
                     replayer.tasks)


def learn(types: tuple[str, ...], make_world: Callable[[dict, int], TaskWorld], settings: TasksConfig,
          report: Report, log: Callable[[str], None] = print) -> dict[str, TaskDefinition]:
    """Teach, in ``make_world``, each task the replays of ``types`` need; the read-backs go to ``report``."""
    tasks: dict[str, TaskDefinition] = {}
    wanted = {w for t in types for w in needed(REPLAY[t][0])}
    for word, (scene, _, steps, criterion) in TEACHING.items():
        if word not in wanted:
            continue
        result = teach(make_world(scene, 0), word, steps, criterion, settings).close()
        if result.task is None:
            raise RuntimeError(f"teaching {word} learned nothing: {result.sentence}")
        tasks[word] = result.task
        report.learned[word] = describe(result.task)
        report.teach_notes[word] = result.sentence
        log(f"learned {word}: {report.learned[word]}")
    for word, steps in COMPOSED.items():
        if any(REPLAY[t][0] == word for t in types):
            tasks[word] = compose(word, list(steps), tasks.get)
            report.learned[word] = describe(tasks[word])
    return tasks


def run(level: str, n: int, types: tuple[str, ...], make_world: Callable[[dict, int], TaskWorld],
        settings: TasksConfig, log: Callable[[str], None] = print, engine: EngineOptions | None = None,
        perception: str = "oracle", config: Config | None = None,
        tasks: dict[str, TaskDefinition] | None = None) -> Report:
    """Teach each task needed by ``types`` in ``make_world``, then replay it on seeds 0..n-1 per
    type as jobs on ``engine`` (default: here, in ``make_world``). On a distributed engine each
    worker builds its own simulator worlds from ``config`` (and ``perception``), or, without a
    config, gets ``make_world`` itself (a picklable function such as ``symbolic_world``).
    ``tasks``: tasks learned already (no teaching)."""
    report = Report(level)
    tasks = tasks if tasks is not None else learn(types, make_world, settings, report, log)
    jobs = [SetupJob(t, seed) for seed in range(n) for t in types]   # interleaved: early results cover every type
    engine = engine or EngineOptions(progress=False)
    if engine.distributed and config is not None:
        setup = WorkerSetup(sim_replayer, (config, perception, tasks))
    else:
        setup = WorkerSetup(Replayer, (make_world, tasks, settings))
    t0 = time.perf_counter()

    def progress(i: int, total: int) -> None:        # a log line per setup where no bar is drawn
        log(f"  [{i}/{total} {time.perf_counter() - t0:.0f} s]")

    bar = engine.progress and progress_enabled()
    report.outcomes = run_jobs(replay_setup, jobs, setup, dataclasses.replace(engine, label="setups"),
                               None if bar else progress).results
    for out in report.outcomes:
        if not out.ok:
            log(f"  {out.task_type} seed {out.seed}: FAIL: {out.cause}")
    report.outcomes.sort(key=lambda o: (types.index(o.task_type), o.seed))
    for task_type in types:
        rows = [o for o in report.outcomes if o.task_type == task_type]
        log(f"{task_type}: {sum(o.ok for o in rows)}/{len(rows)} reached the goal")
    return report


def reproducible(reports: list[Report]) -> list[dict]:
    """The reports without the timings: what must be equal whatever the number of workers."""
    out = []
    for r in reports:
        d = dataclasses.asdict(r)
        for o in d["outcomes"]:
            o.pop("seconds")
        out.append(d)
    return out


def markdown(reports: list[Report]) -> str:
    lines = ["# Task generalisation", "",
             "Generated by `python -m tasks.generalisation` (seeded; re-run to refresh). Each task is taught",
             "once by step-by-step instructions, stored as a goal definition, then replayed on new random",
             "setups (`tasks/setups.py`: other colours, counts, shapes, containers, positions; sometimes a",
             "block already in a container or stacked; distractor objects). Success is judged on the",
             "world's truth after replay. Moves: executed pick-and-place moves; minimum: a lower bound",
             "from the setup's truth (objects not already where an optimal assignment wants them).", ""]
    for r in reports:
        lines += [f"## Level: {r.level}", "", "Learned tasks read back:", ""]
        lines += [f"- **{w}**: {text}" for w, text in r.learned.items()]
        lines += ["", "| task type | setups | goal reached | rate | mean moves | mean minimum | mean s/setup |",
                  "|---|---|---|---|---|---|---|"]
        for t in TASK_TYPES:
            rows = [o for o in r.outcomes if o.task_type == t]
            if not rows:
                continue
            ok = sum(o.ok for o in rows)
            lines.append(f"| {t} | {len(rows)} | {ok} | {100.0 * ok / len(rows):.1f} % | "
                         f"{sum(o.moves for o in rows) / len(rows):.2f} | {sum(o.minimum for o in rows) / len(rows):.2f} | "
                         f"{sum(o.seconds for o in rows) / len(rows):.2f} |")
        fails = [o for o in r.outcomes if not o.ok]
        lines += ["", f"Failures ({len(fails)}):" if fails else "Failures: none.", ""]
        lines += [f"- {o.task_type} seed {o.seed}: {o.cause}" for o in fails]
        extra = [o for o in r.outcomes if o.ok and o.moves > o.minimum]
        if extra:
            lines += ["", f"Successful setups with more moves than the lower bound: {len(extra)} "
                          f"({', '.join(f'{o.task_type}/{o.seed}: {o.moves} vs {o.minimum}' for o in extra[:12])})."]
        lines.append("")
    return "\n".join(lines)


def report_path(out: Path) -> Path:
    """Where ``--out`` puts the report: TASKS.md inside a directory, or inside a new path without
    a suffix (``--out runs/today``, as for ``bench --out``); a path with a suffix is the file."""
    return out / "TASKS.md" if out.is_dir() or (not out.exists() and not out.suffix) else out


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m tasks.generalisation", description=__doc__.splitlines()[0])
    ap.add_argument("--level", choices=("plan", "sim", "both"), default="both")
    ap.add_argument("--n", type=int, default=50, help="setups per task type")
    ap.add_argument("--sim-n", type=int, default=None, help="setups per task type at the sim level (default --n)")
    ap.add_argument("--types", default=",".join(TASK_TYPES))
    ap.add_argument("--perception", choices=("full", "oracle"), default="full", help="sim level only")
    ap.add_argument("--workers", type=int, default=1,
                    help="sim level: replay setups in this many local worker processes (1: this process)")
    ap.add_argument("--scheduler", default=None, metavar="ADDRESS",
                    help="sim level: replay setups on the running Dask cluster at ADDRESS (tcp://host:8786)")
    ap.add_argument("--json", default=None, metavar="FILE", help="also write the reports as JSON")
    ap.add_argument("--out", default=str(REPO_ROOT / "docs" / "TASKS.md"),
                    help="markdown report (a directory, or a new path without a suffix: TASKS.md in it)")
    args = ap.parse_args(argv)
    try:
        return _main(args)
    except RobotAssistantError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return exc.exit_code


def _main(args: argparse.Namespace) -> int:
    out = report_path(Path(args.out))    # decided before the (long) runs, not after them
    engine = EngineOptions(workers=max(1, args.workers), scheduler=args.scheduler)
    check_scheduler(engine)               # before the teaching, not after it
    config = load_config()
    types = tuple(t for t in args.types.split(",") if t)
    reports = []
    if args.level in ("plan", "both"):
        reports.append(run("plan (symbolic tabletop)", args.n, types, symbolic_world, config.tasks))
    if args.level in ("sim", "both"):
        from tasks.simrun import sim_world_factory

        factory = sim_world_factory(config, args.perception)
        try:
            n_sim = args.n if args.sim_n is None else args.sim_n
            reports.append(run(f"sim (simulator, real skills, {args.perception} perception)", n_sim, types,
                               factory, config.tasks, engine=engine, perception=args.perception, config=config))
        finally:
            factory.close()
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(markdown(reports))
    print(f"wrote {out}")
    if args.json:
        Path(args.json).write_text(json.dumps([dataclasses.asdict(r) for r in reports], indent=1))
    return 0 if all(o.ok for r in reports for o in r.outcomes) else 1


if __name__ == "__main__":
    raise SystemExit(main())
