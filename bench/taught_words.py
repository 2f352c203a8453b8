"""Taught names generalise: teach new words on a few objects, then find other instances in new scenes.

Six words that are in no lexicon are each taught on three exemplars (objects of one catalogue
kind, seen in three random scenes through the full perception pipeline); then, in new random
scenes that hold exactly one object of a taught kind, "the <word>" is grounded in the dialog's
lexicon and scored against the simulator's truth. A word never taught must still be refused.

    python -m bench.taught_words --scenes 60 --first-seed 9000 --out out/taught_words.md
"""
from __future__ import annotations

import argparse
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

from bench.report import emit
from robot.config import Config, load_config
from assistant.language.errors import LanguageError

# word -> (catalogue name, colour or None: any); words checked to be unknown to the lexicon
WORDS: dict[str, tuple[str, str | None]] = {
    "widget": ("tape", None), "gizmo": ("can", None), "doohickey": ("bottle", None),
    "keystone": ("block", "red"), "thingamajig": ("apple", None), "sprocket": ("bowl", None)}
NEVER_TAUGHT = "florp"
DISTRACTORS = ("block", "cup", "mug", "box", "banana", "orange", "jar", "pear", "bag")


@dataclass
class TaughtScore:
    right: int = 0
    total: int = 0
    refused_untaught: int = 0
    failures: list[str] = field(default_factory=list)

    @property
    def accuracy(self) -> float:
        return self.right / max(1, self.total)


def _matches(obj, kind: tuple[str, str | None]) -> bool:
    return obj.name == kind[0] and (kind[1] is None or obj.color == kind[1])


def _scene(seed: int, n: int, kind: tuple[str, str | None], others: list[tuple[str, str | None]]):
    """A random scene with exactly one object of ``kind`` and none of the other taught kinds."""
    from robot.scene_gen import random_scene

    for k in range(200):
        spec = random_scene(n, seed * 1000 + k, names=[kind[0], *DISTRACTORS])
        hits = [o for o in spec.objects if _matches(o, kind)]
        clash = any(_matches(o, other) for o in spec.objects for other in others)
        same_name = [o for o in spec.objects if o.name == kind[0]]
        if len(hits) == 1 and not clash and (kind[1] is None or len(same_name) <= 2):
            return spec, hits[0].id
    raise RuntimeError(f"no random scene with one {kind} for seed {seed}")


def run(config: Config, scenes: int = 30, first_seed: int = 5000, progress=None) -> TaughtScore:
    """``first_seed``: the new scenes' seeds (5000.. was used while choosing the method; 9000.. was not)."""
    from assistant.dialog.session import Session
    from assistant.grounding.ground import ground_chain
    from assistant.language.parser import parse

    out = TaughtScore()
    kinds = list(WORDS.items())
    with tempfile.TemporaryDirectory() as tmp, Session(config, tasks_path=Path(tmp) / "tasks.yaml") as s:
        for word in [*WORDS, NEVER_TAUGHT]:
            if s.manager.lexicon.kind_of(word) is not None:
                raise RuntimeError(f"'{word}' is already a lexicon word; the benchmark needs new words")
        for w, (word, kind) in enumerate(kinds):                  # teaching: 3 exemplars each
            others = [k for x, k in kinds if x != word]
            for e in range(3):
                spec, target = _scene(100 + 10 * w + e, 4, kind, others)
                s.load_spec(spec)
                percept = s.body.perceive()
                obj = percept.by_id(target)        # the truth picks the exemplar (set-up, not perception)
                if obj is None:
                    out.failures.append(f"teach {word}: exemplar {target} not segmented")
                    continue
                s.words.words.teach(word, "name", obj)
            if progress:
                progress(f"taught {word} ({kind[0]}{' ' + kind[1] if kind[1] else ''})")
        s.words.words.save()
        s.manager.set_lexicon(s.words.lexicon_for(config))
        lex = s.manager.lexicon
        for i in range(scenes):                                     # new scenes
            word, kind = kinds[i % len(kinds)]
            others = [k for x, k in kinds if x != word]
            spec, target = _scene(first_seed + i, 5, kind, others)
            s.load_spec(spec)
            percept = s.body.perceive()
            ref = parse(f"pick up the {word}", lex, config).target
            g = ground_chain(ref.chain, percept, lex, config, definite=True)
            ok = g.target is not None and not g.ambiguous and g.target_id == target
            out.right += int(ok)
            out.total += 1
            if not ok:
                out.failures.append(f"scene {i}: the {word} -> {g.target_id if g.target else g.reason} "
                                    f"(truth {target}){' ambiguous' if g.ambiguous else ''}")
            try:
                parse(f"pick up the {NEVER_TAUGHT}", lex, config)
            except LanguageError:
                out.refused_untaught += 1
            if progress:
                progress(f"[{i + 1}/{scenes}] the {word}: {'right' if ok else 'WRONG'}")
    return out


def markdown(score: TaughtScore) -> str:
    lines = ["| taught names (6 words x 3 exemplars) | value |", "|---|---|",
             f"| right target in new scenes | {score.right}/{score.total} = {100 * score.accuracy:.1f} % |",
             f"| never-taught word refused | {score.refused_untaught}/{score.total} |"]
    if score.failures:
        lines += ["", "Failures:", ""] + [f"- {f}" for f in score.failures]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.taught_words", description=__doc__.splitlines()[0])
    ap.add_argument("--scenes", type=int, default=30)
    ap.add_argument("--first-seed", type=int, default=9000, help="seed of the first new scene (5000.. were tuned on)")
    ap.add_argument("--out", default=None)
    args = ap.parse_args(argv)
    score = run(load_config(), args.scenes, args.first_seed, progress=lambda m: print(m, file=sys.stderr))
    emit(markdown(score), args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
