"""A bounded random soak of the whole robot: dialog, perception, skills, the simulator.

Over random scenes (the shipped ones, the test dialogs' and seeded ``random_scene`` layouts)
it mixes valid commands, questions, refusals and scene reloads (optionally injected faults),
and checks after every turn: at most one object held, the object count unchanged, nothing
below the floor or outside the world, the dialog answered (one non-empty, bounded reply, no
exception), and for a refusal nothing moved more than 1 mm and the hand kept what it held.

    python -m assistant.dialog.soak --turns 1000 --seed 1 [--faults 0.03] [--json out.json]
"""
from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from dataclasses import asdict, dataclass, field
from pathlib import Path

import numpy as np

from assistant.dialog import commands
from assistant.dialog.session import Session
from robot.config import Config, load_config
from robot.scene import SceneSpec, load_scene
from robot.scene_gen import random_scene
from skills.faults import FaultPlan

KINDS = ("refusal", "valid", "question", "reload")
WEIGHTS = (0.50, 0.17, 0.25, 0.08)
MOVED_TOL = 0.001           # m a refusal may leave an object displaced (numerical noise)
WORLD_XY = 1.5              # m from the robot's origin: beyond this an object has left the world
FLOOR_TOL = 0.01            # m below the support surface still counted as on it
PENETRATION_TOL = 0.005     # m an object may sink into the floor (contact solver slack)
MAX_REPLY = 400             # characters: a reply longer than this is a violation


@dataclass
class Turn:
    index: int
    scene: str
    kind: str
    text: str
    reply: str
    seconds: float
    violations: list[str] = field(default_factory=list)


@dataclass
class SoakReport:
    turns: int
    seed: int
    kinds: dict[str, int]
    refusals_clean: int
    refusals_moved: int
    violations: list[str]
    faults: list[str]
    scenes: int
    seconds: float
    log: list[Turn] = field(default_factory=list)

    def summary(self) -> str:
        return (f"{self.turns} turns (seed {self.seed}) over {self.scenes} scenes in {self.seconds:.0f} s: "
                + ", ".join(f"{k} {v}" for k, v in self.kinds.items())
                + f"; refusals clean {self.refusals_clean}, moved {self.refusals_moved}; "
                f"{len(self.faults)} faults injected; {len(self.violations)} invariant violations")


def scene_pool(config: Config, randoms: int, seed: int) -> list[SceneSpec]:
    """Shipped scenes, the dialog tests' scenes and ``randoms`` seeded random layouts."""
    root = config.resolve(".")
    files = sorted((root / "scenes").glob("*.yaml")) + sorted((root / "tests" / "dialogs" / "scenes").glob("*.yaml"))
    pool = [load_scene(f) for f in files]
    rng = np.random.default_rng(seed)
    for k in range(randoms):
        pool.append(random_scene(int(rng.integers(4, 8)), seed=int(rng.integers(1 << 30))))
    return pool


def snapshot(session: Session) -> tuple[dict[str, np.ndarray], str | None]:
    return {k: s.position.copy() for k, s in session.true_state().items()}, session.holding()


def invariants(session: Session, n_objects: int, reply: str) -> list[str]:
    """What must hold after every turn (the module docstring's list)."""
    bad = []
    body = session.body
    state = session.true_state()
    if len(state) != n_objects:
        bad.append(f"{len(state)} objects, expected {n_objects}")
    held = session.holding()
    surface = min((s.surface_z for s in state.values()), default=0.0)
    high = [k for k, s in state.items() if s.bottom > surface + 0.30 and k != held]
    if len(high) > 0:
        bad.append(f"in the air but not held: {high}")
    if (body.held is None) != (held is None):
        bad.append(f"the dialog's hand ({'empty' if body.held is None else 'full'}) differs from the arm's ({held})")
    truth = body.truth                      # the simulator's (robot/sim/truth.py)
    for k, s in state.items():
        # a tilted body's axis-aligned box reaches below the floor it lies on (robot/state.py):
        # judge by its centre and by how deep it really penetrates the floor
        depth = truth.floor_penetration(s.uid) if truth is not None else 0.0
        if s.position[2] < surface - FLOOR_TOL or depth < -PENETRATION_TOL:
            bad.append(f"{k} below the floor (centre z {s.position[2]:.3f} m, penetration {-depth * 1000:.1f} mm)")
        if float(np.hypot(s.position[0], s.position[1])) > WORLD_XY:
            bad.append(f"{k} outside the world at {s.position[:2].round(2).tolist()}")
    if truth is not None and truth.body_count() < n_objects:
        bad.append("the simulator lost bodies")
    if not isinstance(reply, str) or not reply.strip():
        bad.append("no reply")
    elif len(reply) > MAX_REPLY:
        bad.append(f"reply of {len(reply)} characters")
    return bad


def run_soak(config: Config, turns: int, seed: int, fault_rate: float = 0.0, randoms: int = 12,
             tasks_path: str | Path | None = None, progress=None,
             weights: tuple[float, ...] = WEIGHTS) -> SoakReport:
    """Run ``turns`` turns; deterministic for a seed (every random source is seeded).
    ``weights``: how often each of ``KINDS`` is drawn."""
    weights = tuple(np.asarray(weights, float) / float(np.sum(weights)))
    rng = np.random.default_rng(seed)
    pool = scene_pool(config, randoms, seed)
    faults = FaultPlan.random(seed, fault_rate) if fault_rate > 0 else None
    kinds = {k: 0 for k in KINDS}
    clean = moved = 0
    violations: list[str] = []
    log: list[Turn] = []
    t_start = time.perf_counter()
    with tempfile.TemporaryDirectory() as tmp, \
            Session(config, tasks_path=tasks_path or Path(tmp) / "tasks.yaml", faults=faults) as session:
        spec = pool[0]
        session.load_spec(spec)
        n_objects = len(session.true_state())
        things = commands.things_from_percept(session.body.perceive())
        scenes = 1
        for i in range(turns):
            kind = KINDS[int(rng.choice(len(KINDS), p=weights))]
            if kind == "refusal" and session.manager.pending is not None:
                kind = "question"                      # a reply to the open question comes first
            holding = session.holding() is not None
            if kind == "reload":
                spec = pool[int(rng.integers(len(pool)))]
                text = f"<reload {spec.source}>"
            elif kind == "refusal":
                text = commands.refusals(things, holding, rng, 1)[0]
            elif kind == "valid":
                text = commands.valid(things, holding, rng)
            elif session.manager.pending is not None and rng.random() < 0.5:
                text = "never mind"
            else:
                text = commands.question(things, rng)
            before = snapshot(session)
            t0 = time.perf_counter()
            try:
                if kind == "reload":
                    session.load_spec(spec)
                    n_objects = len(session.true_state())
                    scenes += 1
                    reply = "(reloaded)"
                else:
                    reply = session.handle(text).reply
                bad = invariants(session, n_objects, reply)
            except Exception as e:                     # noqa: BLE001 - an escaped exception is the finding
                reply, bad = f"<{type(e).__name__}: {e}>", [f"exception {type(e).__name__}: {e}"]
            if kind == "refusal" and not bad:
                after = snapshot(session)
                shift = max((float(np.linalg.norm(after[0][k] - v)) for k, v in before[0].items() if k in after[0]),
                            default=0.0)
                if reply.startswith("OK") or shift > MOVED_TOL or after[1] != before[1]:
                    moved += 1
                    bad.append(f"refusal moved things ({shift * 1000:.1f} mm, holding {before[1]} -> {after[1]})")
                else:
                    clean += 1
            kinds[kind] += 1
            turn = Turn(i, spec.source, kind, text, reply, time.perf_counter() - t0, bad)
            log.append(turn)
            violations += [f"turn {i} ({text!r}): {b}" for b in bad]
            if kind in ("reload", "valid") or i % 10 == 0:
                things = commands.things_from_percept(session.body.perceive())
            if progress is not None:
                progress(turn)
    return SoakReport(turns, seed, kinds, clean, moved, violations, list(faults.fired) if faults else [],
                      scenes, time.perf_counter() - t_start, log)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m assistant.dialog.soak", description=__doc__.split("\n")[0])
    ap.add_argument("--turns", type=int, default=1000, help="turns to run (default 1000)")
    ap.add_argument("--seed", type=int, default=1, help="seed of every random choice (default 1)")
    ap.add_argument("--faults", type=float, default=0.0, help="rate of injected faults per hook call (default 0)")
    ap.add_argument("--randoms", type=int, default=12, help="seeded random scenes in the pool (default 12)")
    ap.add_argument("--json", type=Path, help="write the report with every turn to this file")
    ap.add_argument("-v", "--verbose", action="store_true", help="print every turn")
    args = ap.parse_args(argv)

    def show(t: Turn) -> None:
        if args.verbose or t.violations:
            print(f"{t.index:5d} {t.kind:8s} {t.seconds:5.1f}s {t.text!r} -> {t.reply}"
                  + (f"  VIOLATION {t.violations}" if t.violations else ""), flush=True)

    report = run_soak(load_config(), args.turns, args.seed, args.faults, args.randoms, progress=show)
    print(report.summary())
    if args.json:
        args.json.write_text(json.dumps(asdict(report), indent=1, default=str))
    return 1 if report.violations else 0


if __name__ == "__main__":
    sys.exit(main())
