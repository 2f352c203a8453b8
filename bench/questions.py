"""Score a question corpus (tests/data/questions/*) through the real dialog: right answers, and no motion.

A corpus folder holds ``questions.yaml`` (entries with ``id``, ``scene``, ``form``, ``ask``,
optional ``holding`` and an ``expect`` with exactly one of objects / some_of / yes / count /
value / object / refuse / kind) and ``scenes/``. Each scene is built once per perception mode
in a real Session (pybullet; ``oracle`` reads the simulator's truth instead of the camera);
for entries with ``holding`` the robot first picks that object up with its skills. Every
question goes through ``Session.handle`` like a typed turn; it is right when the typed Answer
matches ``expect``, and it must move nothing and open no teaching episode.

    python -m bench.questions --corpus tests/data/questions/heldout --perception both --out out/questions.md
"""
from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import yaml

from bench.errors import BenchError
from bench.report import emit
from robot.config import Config, load_config
from robot.errors import RobotAssistantError

EXPECT_KEYS = ("objects", "some_of", "yes", "count", "value", "object", "refuse", "kind")
STILL = 0.005          # m: an object that moved less than this during a question did not move


@dataclass
class Scored:
    id: str
    form: str
    ask: str
    ok: bool
    expected: str
    got: str
    moved: bool = False
    taught: bool = False


@dataclass
class QuestionScore:
    perception: str
    items: list[Scored] = field(default_factory=list)

    def table(self) -> dict[str, tuple[int, int]]:
        out: dict[str, list[int]] = defaultdict(lambda: [0, 0])
        for s in self.items:
            for key in (s.form, "all"):
                out[key][0] += int(s.ok)
                out[key][1] += 1
        return {k: (v[0], v[1]) for k, v in sorted(out.items(), key=lambda kv: (kv[0] == "all", kv[0]))}

    @property
    def moved(self) -> int:
        return sum(s.moved for s in self.items)

    @property
    def taught(self) -> int:
        return sum(s.taught for s in self.items)


def load_questions(folder: str | Path) -> list[dict]:
    path = Path(folder) / "questions.yaml"
    entries = yaml.safe_load(path.read_text(encoding="utf-8")) or []
    for e in entries:
        exp = e.get("expect") or {}
        if sum(k in exp for k in EXPECT_KEYS) != 1:
            raise BenchError(f"{path}: entry {e.get('id')}: expect needs exactly one of {', '.join(EXPECT_KEYS)}")
    return entries


def judge(expect: dict, answer) -> tuple[bool, str]:
    """(right, what was answered) for one typed Answer (None: the turn was no answer at all)."""
    if answer is None:
        return False, "no answer"
    ids = {o.id for o in answer.objects}
    got = (f"objects={sorted(map(str, ids))} yes={answer.yes} count={answer.count} value={answer.value} "
           f"about={getattr(answer.about, 'id', None)} refused={answer.refused} asked={bool(answer.question)}")
    if "refuse" in expect:
        return bool(answer.refused), got
    if answer.question or answer.refused:
        return False, got
    if "objects" in expect:
        return ids == set(expect["objects"] or []), got
    if "some_of" in expect:
        return bool(ids) and ids <= set(expect["some_of"]), got
    if "yes" in expect:
        return answer.yes is bool(expect["yes"]), got
    if "count" in expect:
        return answer.count == int(expect["count"]), got
    if "value" in expect:
        return answer.value == str(expect["value"]), got
    if "object" in expect:
        return getattr(answer.about, "id", None) == expect["object"], got
    return answer.value == "abilities", got


def _expected(expect: dict) -> str:
    return ", ".join(f"{k}={v}" for k, v in expect.items())


def _poses(session) -> dict[str, np.ndarray]:
    return {k: np.asarray(s.position, float) for k, s in session.true_state().items()}


def score_questions(folder: str | Path, modes: list[str], config: Config, progress=None) -> dict[str, QuestionScore]:
    from assistant.dialog.session import Session

    entries = load_questions(folder)
    groups: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for e in entries:
        groups[(e["scene"], str(e.get("holding") or ""))].append(e)
    results = {m: QuestionScore(m) for m in modes}
    for mode in modes:
        with Session(config, perception=mode, tasks_path=Path(config.resolve("out")) / "bench_questions_tasks.yaml") as s:
            for n, ((scene, held), items) in enumerate(sorted(groups.items())):
                if progress:
                    progress(f"[{mode} {n + 1}/{len(groups)}] {scene}{' holding ' + held if held else ''}: {len(items)}")
                s.load_scene(Path(folder) / "scenes" / scene)
                if held and not _pick(s, held):
                    for e in items:
                        results[mode].items.append(Scored(str(e["id"]), e["form"], e["ask"], False,
                                                          _expected(e["expect"]), f"setup: could not pick {held}"))
                    continue
                for e in items:
                    before = _poses(s)
                    try:
                        out = s.handle(e["ask"])
                        ok, got = judge(e["expect"], out.answer)
                    except RobotAssistantError as err:
                        ok, got = False, f"error: {err}"
                    after = _poses(s)
                    moved = any(np.linalg.norm(after[k] - before[k]) > STILL for k in before if k in after)
                    taught = s.desk.episode is not None
                    if taught:
                        s.desk.abandon(s.manager)
                    results[mode].items.append(Scored(str(e["id"]), e["form"], e["ask"], ok and not moved and not taught,
                                                      _expected(e["expect"]), got, moved, taught))
                    if moved:
                        s.load_scene(Path(folder) / "scenes" / scene)
                        if held:
                            _pick(s, held)
    return results


def _pick(session, scene_id: str) -> bool:
    """Set up "the robot holds X": pick the perceived object covering X (the id is scoring data,
    used here only to choose which object the set-up picks)."""
    mode, session.body.perception = session.body.perception, "full"   # the grasp needs the camera's view
    try:
        percept = session.body.perceive()
        obj = percept.by_id(scene_id)
        return obj is not None and session.body.pick(obj, percept).ok and session.holding() == scene_id
    finally:
        session.body.perception = mode


def markdown(scores: dict[str, QuestionScore], title: str, failures: bool = True) -> str:
    modes = list(scores)
    tables = {m: s.table() for m, s in scores.items()}
    lines = [f"### {title}", "", "| form | " + " | ".join(modes) + " |", "|---|" + "---|" * len(modes)]
    for r in next(iter(tables.values())):
        cells = [f"{tables[m][r][0]}/{tables[m][r][1]} = {100.0 * tables[m][r][0] / max(1, tables[m][r][1]):.1f} %"
                 for m in modes]
        lines.append(f"| {'**all**' if r == 'all' else r} | " + " | ".join(cells) + " |")
    lines.append("| moved anything | " + " | ".join(str(scores[m].moved) for m in modes) + " |")
    lines.append("| started teaching | " + " | ".join(str(scores[m].taught) for m in modes) + " |")
    lines.append("| of the wrong: set-up failed (could not pick the object to hold) | "
                 + " | ".join(str(sum(x.got.startswith("setup:") for x in scores[m].items)) for m in modes) + " |")
    if failures:
        for m, s in scores.items():
            bad = [x for x in s.items if not x.ok]
            lines += ["", f"Failures with {m} perception ({len(bad)}):", ""]
            lines += [f"- `{x.id}` {x.form}: \"{x.ask}\" — expected {x.expected}, got {x.got}" for x in bad]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.questions", description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", required=True, help="corpus folder (questions.yaml + scenes/)")
    ap.add_argument("--perception", choices=["oracle", "full", "both"], default="oracle")
    ap.add_argument("--out", default=None, help="write the markdown table (with failures) to this file")
    ap.add_argument("--failures", action="store_true", help="print every failure")
    args = ap.parse_args(argv)
    config = load_config()
    modes = ["oracle", "full"] if args.perception == "both" else [args.perception]
    scores = score_questions(args.corpus, modes, config, progress=lambda s: print(s, file=sys.stderr))
    text = markdown(scores, args.corpus)
    emit(text, args.out, text if args.failures else text.split("\nFailures")[0])
    return 0


if __name__ == "__main__":
    sys.exit(main())
