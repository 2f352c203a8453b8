"""Score a referring-expression corpus (tests/data/language/*): per construction, oracle or full perception.

A corpus folder holds ``expressions.yaml`` (entries with ``say``, ``scene`` and exactly one of
``target`` / ``targets`` / ``any_of`` + ``count`` / ``ambiguous`` / ``refuse``; optional
``previous``) and ``scenes/``. Each scene is built and perceived once; every sentence is parsed
and its reference grounded as the dialog would (a plural or counted reference as a set).

    python -m bench.language --corpus tests/data/language/heldout --perception oracle --out out/language
"""
from __future__ import annotations

import argparse
import sys
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Sequence

import yaml

from bench.errors import BenchError
from bench.report import emit
from robot.config import Config, load_config
from assistant.grounding.errors import GroundingError
from robot.errors import RobotAssistantError

EXPECT_KEYS = ("target", "targets", "any_of", "ambiguous", "refuse")


@dataclass
class Outcome:
    """One scored sentence."""

    id: str
    construction: str
    say: str
    ok: bool
    expected: str
    got: str
    annotation: str = ""


@dataclass
class CorpusScore:
    """Every outcome of one corpus under one perception mode."""

    perception: str
    outcomes: list[Outcome] = field(default_factory=list)

    def table(self) -> dict[str, tuple[int, int]]:
        """construction -> (right, total), plus "all"."""
        out: dict[str, list[int]] = defaultdict(lambda: [0, 0])
        for o in self.outcomes:
            for key in (o.construction, "all"):
                out[key][0] += int(o.ok)
                out[key][1] += 1
        return {k: (v[0], v[1]) for k, v in sorted(out.items(), key=lambda kv: (kv[0] == "all", kv[0]))}


def load_corpus(folder: str | Path) -> list[dict]:
    path = Path(folder) / "expressions.yaml"
    entries = yaml.safe_load(path.read_text(encoding="utf-8")) or []
    for e in entries:
        if sum(k in e for k in EXPECT_KEYS) != 1:
            raise BenchError(f"{path}: entry {e.get('id')} needs exactly one of {', '.join(EXPECT_KEYS)}")
    return entries


def _expected(e: dict) -> str:
    for k in EXPECT_KEYS:
        if k in e:
            return f"{k}={e[k]}" + (f" count={e['count']}" if k == "any_of" else "")
    return "?"


def judge(e: dict, command, percept, lexicon, config: Config) -> tuple[bool, str, str]:
    """(right, what the robot did, annotation) for one corpus entry."""
    from assistant.grounding.ground import ground_chain, ground_plural

    ref = command.target if command.target is not None else (
        command.destination.landmark if command.destination is not None else None)
    if ref is None or ref.chain is None:
        return False, f"no reference ({command.kind})", ""
    prev = percept.by_id(e["previous"]) if e.get("previous") else None
    previous = prev.segment if prev is not None else None
    if ref.plural or (ref.count or 1) > 1:
        try:
            ids = {o.id for o in ground_plural(ref, percept, lexicon, config, previous=previous)}
        except GroundingError as err:
            return "refuse" in e, f"refused: {err}", ref.annotation
        got = f"set {sorted(ids, key=str)}"
        if "targets" in e:
            return ids == set(e["targets"]), got, ref.annotation
        if "any_of" in e:
            return len(ids) == int(e.get("count", 1)) and ids <= set(e["any_of"]), got, ref.annotation
        if "target" in e:
            return ids == {e["target"]}, got, ref.annotation
        return False, got, ref.annotation
    g = ground_chain(ref.chain, percept, lexicon, config, previous=previous, definite=ref.definite)
    if g.target is None:
        return "refuse" in e, f"refused: {g.reason}", ref.annotation
    asked = {c.id for c in g.ambiguous_candidates(config.grounding.ambiguity_ratio)} if g.ambiguous else set()
    got = f"ask {sorted(asked, key=str)}" if g.ambiguous else f"{g.target_id} p={g.probability:.2f}"
    if "ambiguous" in e:
        return g.ambiguous and len(asked) >= 2 and asked <= set(e["ambiguous"]), got, ref.annotation
    if "any_of" in e:
        return int(e.get("count", 1)) == 1 and g.target_id in set(e["any_of"]), got, ref.annotation
    if "target" in e:
        return (not g.ambiguous) and g.target_id == e["target"], got, ref.annotation
    if "targets" in e:
        return (not g.ambiguous) and {g.target_id} == set(e["targets"]), got, ref.annotation
    return False, got, ref.annotation


def score_corpus(folder: str | Path, perception: str | Sequence[str], config: Config,
                 progress=None) -> "CorpusScore | dict[str, CorpusScore]":
    """Build, perceive and score every scene of a corpus (one mode, or several from one world each)."""
    from assistant.commands.ground import perceive_scene_modes
    from assistant.language.lexicon import load_lexicon
    from assistant.language.parser import parse

    modes = (perception,) if isinstance(perception, str) else tuple(perception)
    lexicon = load_lexicon(config)
    entries = load_corpus(folder)
    by_scene: dict[str, list[dict]] = defaultdict(list)
    for e in entries:
        by_scene[e["scene"]].append(e)
    results = {m: CorpusScore(m) for m in modes}
    for n, (scene, items) in enumerate(sorted(by_scene.items())):
        if progress:
            progress(f"[{n + 1}/{len(by_scene)}] {scene}: {len(items)} sentences")
        percepts = perceive_scene_modes(str(Path(folder) / "scenes" / scene), modes, config)
        for e in items:
            try:
                command, failed = parse(e["say"], lexicon, config), None
            except RobotAssistantError as err:
                command, failed = None, err
            for mode in modes:
                try:
                    if failed is not None:
                        raise failed
                    ok, got, ann = judge(e, command, percepts[mode], lexicon, config)
                except RobotAssistantError as err:       # a parse or grounding refusal
                    ok, got, ann = "refuse" in e and isinstance(err, GroundingError), f"error: {err}", ""
                results[mode].outcomes.append(Outcome(str(e["id"]), str(e["construction"]), e["say"], ok,
                                                      _expected(e), got, ann))
    return results[modes[0]] if isinstance(perception, str) else results


def markdown(scores: dict[str, CorpusScore], title: str) -> str:
    """A per-construction table (one column per perception mode) and the failures."""
    modes = list(scores)
    tables = {m: s.table() for m, s in scores.items()}
    rows = list(next(iter(tables.values())))
    lines = [f"### {title}", "", "| construction | " + " | ".join(modes) + " |", "|---|" + "---|" * len(modes)]
    for r in rows:
        cells = [f"{tables[m][r][0]}/{tables[m][r][1]} = {100.0 * tables[m][r][0] / max(1, tables[m][r][1]):.1f} %"
                 for m in modes]
        lines.append(f"| {'**all**' if r == 'all' else r} | " + " | ".join(cells) + " |")
    for m, s in scores.items():
        bad = [o for o in s.outcomes if not o.ok]
        lines += ["", f"Failures with {m} perception ({len(bad)}):", ""]
        lines += [f"- `{o.id}` {o.construction}: \"{o.say}\" — expected {o.expected}, got {o.got}"
                  + (f" [`{o.annotation}`]" if o.annotation else "") for o in bad]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.language", description=__doc__.splitlines()[0])
    ap.add_argument("--corpus", required=True, help="corpus folder (expressions.yaml + scenes/)")
    ap.add_argument("--perception", choices=["oracle", "full", "both"], default="oracle")
    ap.add_argument("--out", default=None, help="write the markdown table to this file")
    ap.add_argument("--failures", action="store_true", help="print every failure")
    args = ap.parse_args(argv)
    config = load_config()
    modes = ["oracle", "full"] if args.perception == "both" else [args.perception]
    scores = score_corpus(args.corpus, modes, config, progress=lambda s: print(s, file=sys.stderr))
    text = markdown(scores, f"{args.corpus}")
    emit(text, args.out, text if args.failures else text.split("\nFailures")[0])
    return 0


if __name__ == "__main__":
    sys.exit(main())
