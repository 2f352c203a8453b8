"""RBT-SCENE-sim and NL-INST-1/2/3-sim: the benchmark's scenes and instructions, stored as data.

100 scenes (20 each with 2, 4, 6, 8, 10 catalogue objects on the ground, ``random_scene`` with
fixed seeds), one marked target per scene, and 12 writers x 3 instruction types per scene =
3,600 instructions. The target of a scene is the first object, in a seeded random order, that
every writer can describe at every level; the scene's seed is bumped when none can.

Files under ``config.bench.data_dir`` (regenerate with ``python -m bench.dataset --regenerate``):
``scenes/<id>.yaml`` (scene-file contract), ``scenes/index.yaml`` (id, subset, seed, target,
file) and ``instructions.jsonl`` (one instruction per line, with its structured description).
"""
from __future__ import annotations

import argparse
import json
import random
import sys
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable

import yaml

from bench.errors import BenchError
from bench.describe import describe
from bench.truth import Ref, TrueObject, TruthMargins, margins_from_config, objects_from_spec, picks_out
from bench.words import all_attribute_tokens, all_name_tokens
from bench.writers import WRITERS, Style, render
from robot.config import Config, load_config
from robot.errors import SceneError

SUBSETS = (2, 4, 6, 8, 10)
SCENES_PER_SUBSET = 20
LEVELS = (1, 2, 3)
MAX_SEED_BUMPS = 50
MAX_PHRASINGS = 6            # retries for a writer whose phrase another writer already used
DENSE_GAPS = ((10, 0.06), (14, 0.04), (20, 0.025))   # (up to n objects, m between footprints): 20 need less room


def scene_gap(subset: int) -> float:
    """Footprint gap of a generated scene: random_scene's default 0.06 m up to 10 objects (the
    stored set), less for the denser scenes of ``bench --scale L`` (the workspace holds no more)."""
    return next((gap for n, gap in DENSE_GAPS if subset <= n), DENSE_GAPS[-1][1])


@dataclass(frozen=True)
class SceneEntry:
    """One RBT-SCENE-sim scene: which file, which seed made it, which object is the target."""

    id: str
    subset: int
    seed: int
    target: str
    file: str                # relative to the data directory


@dataclass(frozen=True)
class Instruction:
    """One NL-INST-sim instruction with the description it renders."""

    id: str
    scene: str
    subset: int
    level: int               # 1 relations only, 2 attributes without names, 3 all cues
    writer: str
    text: str
    target: str
    ref: Ref

    def cues(self) -> dict[str, int]:
        return self.ref.cue_counts()

    def to_dict(self) -> dict[str, Any]:
        return {"id": self.id, "scene": self.scene, "subset": self.subset, "level": self.level,
                "writer": self.writer, "text": self.text, "target": self.target,
                "cues": self.cues(), "description": self.ref.to_dict()}

    @staticmethod
    def from_dict(d: dict[str, Any]) -> "Instruction":
        return Instruction(d["id"], d["scene"], d["subset"], d["level"], d["writer"], d["text"], d["target"],
                           Ref.from_dict(d["description"]))


@dataclass
class Dataset:
    """The loaded benchmark data (scene specs are loaded on demand)."""

    root: Path
    scenes: list[SceneEntry]
    instructions: list[Instruction]

    def scene_path(self, entry: SceneEntry) -> Path:
        return self.root / entry.file

    def load_spec(self, entry: SceneEntry) -> Any:
        from robot.scene import load_scene

        return load_scene(self.scene_path(entry))

    def for_scene(self, scene_id: str) -> list[Instruction]:
        return [i for i in self.instructions if i.scene == scene_id]


# --- generation ----------------------------------------------------------------------------

def scene_seed(base: int, subset: int, index: int, bump: int) -> int:
    return base * 1000 + subset * 100 + index + 100_000 * bump


def _rng(*parts: object) -> random.Random:
    return random.Random(":".join(map(str, parts)))


def write_for(target: TrueObject, objects: list[TrueObject], scene_id: str, subset: int, seed: int,
              writers: Iterable[Style], m: TruthMargins) -> list[Instruction] | None:
    """All writers' instructions of all three types for ``target``, or None if one cannot."""
    out: list[Instruction] = []
    for level in LEVELS:
        used: set[str] = set()
        for style in writers:
            chosen = None
            for attempt in range(MAX_PHRASINGS):
                rng = _rng(seed, scene_id, style.key, level, attempt)
                ref = describe(target, objects, style, level, m, rng)
                if ref is None:
                    continue
                text = render(ref, style, rng)
                if chosen is None or text not in used:
                    chosen = (ref, text)
                if text not in used:
                    break
            if chosen is None:
                return None
            ref, text = chosen
            used.add(text)
            out.append(Instruction(f"{scene_id}-t{level}-{style.key}", scene_id, subset, level, style.key, text,
                                   target.id, ref))
    return out


def generate_scene(config: Config, subset: int, k: int) -> tuple[SceneEntry, Any, list[Instruction]]:
    """Scene ``k`` of ``subset`` objects (entry, SceneSpec) and its instructions by every writer at
    every level, from its own seeds only: the same whichever process makes it, whatever else is made."""
    from robot.scene_gen import random_scene

    m = margins_from_config(config)
    writers = list(WRITERS.values())
    scene_id = f"rbt{subset:02d}_{k:02d}"
    for bump in range(MAX_SEED_BUMPS):
        seed = scene_seed(config.bench.seed, subset, k, bump)
        try:
            spec = random_scene(subset, seed, min_gap=scene_gap(subset))
        except SceneError:
            continue                  # no room for that many objects with this seed
        objects = objects_from_spec(spec)
        order = sorted(objects, key=lambda o: o.id)
        _rng(seed, "target").shuffle(order)
        for target in order:
            found = write_for(target, objects, scene_id, subset, seed, writers, m)
            if found is not None:
                return SceneEntry(scene_id, subset, seed, found[0].target, f"scenes/{scene_id}.yaml"), spec, found
    raise RuntimeError(f"{scene_id}: no describable target in {MAX_SEED_BUMPS} seeds")


def generate(config: Config, only: Iterable[str] | None = None) -> tuple[list[tuple[SceneEntry, Any]], list[Instruction]]:
    """All 100 scenes (entry, SceneSpec) and their 3,600 instructions, deterministically.

    ``only`` restricts the run to some scene ids (each scene depends on its own seeds only).
    """
    wanted = set(only) if only is not None else None
    scenes: list[tuple[SceneEntry, Any]] = []
    instructions: list[Instruction] = []
    for subset in SUBSETS:
        for k in range(1, SCENES_PER_SUBSET + 1):
            if wanted is not None and f"rbt{subset:02d}_{k:02d}" not in wanted:
                continue
            entry, spec, found = generate_scene(config, subset, k)
            scenes.append((entry, spec))
            instructions.extend(found)
    return scenes, instructions


def write(scenes: list[tuple[SceneEntry, Any]], instructions: list[Instruction], root: Path,
          header: str = "# RBT-SCENE-sim: generated by `python -m bench.dataset --regenerate`; do not edit by hand\n") -> None:
    """Store the scenes (contract YAML), the index (under ``header``) and the instructions (JSON Lines)."""
    from robot.scene import save_scene

    (root / "scenes").mkdir(parents=True, exist_ok=True)
    for entry, spec in scenes:
        save_scene(spec, root / entry.file)
    index = [{"id": e.id, "subset": e.subset, "seed": e.seed, "target": e.target, "file": e.file}
             for e, _ in scenes]
    (root / "scenes" / "index.yaml").write_text(header + yaml.safe_dump(index, sort_keys=False))
    with open(root / "instructions.jsonl", "w") as f:
        for ins in instructions:
            f.write(json.dumps(ins.to_dict(), sort_keys=True) + "\n")


def load_dataset(config: Config, root: Path | None = None) -> Dataset:
    """Read the stored benchmark data (``config.bench.data_dir`` unless ``root`` is given)."""
    root = Path(root) if root is not None else config.resolve(config.bench.data_dir)
    index_path = root / "scenes" / "index.yaml"
    inst_path = root / "instructions.jsonl"
    if not index_path.exists() or not inst_path.exists():
        raise BenchError(f"{root}: benchmark data missing (need scenes/index.yaml and instructions.jsonl); "
                          "run `python -m bench.dataset --regenerate`")
    scenes = [SceneEntry(**d) for d in yaml.safe_load(index_path.read_text())]
    with open(inst_path) as f:
        instructions = [Instruction.from_dict(json.loads(line)) for line in f if line.strip()]
    return Dataset(root, scenes, instructions)


# --- checks --------------------------------------------------------------------------------

def _noun_phrase(ins: Instruction) -> str:
    """The instruction's noun phrase, without the writer's sentence frame ("could you ...")."""
    for frame in WRITERS[ins.writer].frames:
        pre, post = frame.split("{np}")
        if ins.text.startswith(pre) and ins.text.endswith(post):
            return ins.text[len(pre):len(ins.text) - len(post)]
    raise ValueError(f"{ins.id}: text does not fit any frame of writer {ins.writer}")


def cue_violations(ins: Instruction) -> list[str]:
    """Why an instruction breaks its type's cue restrictions (empty when it does not)."""
    problems = []
    counts = ins.cues()
    tokens = set(_noun_phrase(ins).lower().replace(",", " ").replace("-", " ").split())
    if ins.level == 1:
        if any(counts[k] for k in ("name", "color", "shape", "material")):
            problems.append("type 1 description uses attribute cues")
        if tokens & all_attribute_tokens() or tokens & all_name_tokens():
            problems.append(f"type 1 text has attribute/name words: {sorted(tokens & (all_attribute_tokens() | all_name_tokens()))}")
    if ins.level == 2:
        if counts["name"]:
            problems.append("type 2 description uses a name")
        color_words = {w for node in ins.ref.nodes() for c in node.cues if c.kind == "color" for w in c.word.split()}
        bad = (tokens - color_words) & all_name_tokens()
        if bad:
            problems.append(f"type 2 text has name words: {sorted(bad)}")
    if ins.level == 3 and counts["name"] == 0:
        problems.append("type 3 description has no name")
    return problems


def check(dataset: Dataset, config: Config) -> list[str]:
    """Every instruction picks out its target uniquely and keeps its type's cue restrictions."""
    m = margins_from_config(config)
    problems = []
    for entry in dataset.scenes:
        objects = objects_from_spec(dataset.load_spec(entry))
        target = next(o for o in objects if o.id == entry.target)
        for ins in dataset.for_scene(entry.id):
            problems.extend(instruction_problems(ins, target, objects, m))
    return problems


def instruction_problems(ins: Instruction, target: TrueObject, objects: list[TrueObject], m: TruthMargins) -> list[str]:
    """What is wrong with one stored instruction: it does not pick out its target uniquely among
    ``objects`` (margins ``m``), or it breaks its type's cue restrictions."""
    out = [] if picks_out(ins.ref, target, objects, m) else [f"{ins.id}: '{ins.text}' does not pick out {target.id} uniquely"]
    return out + [f"{ins.id}: {p}" for p in cue_violations(ins)]


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.dataset", description=__doc__.splitlines()[0])
    ap.add_argument("--regenerate", action="store_true", help="write scenes and instructions afresh")
    ap.add_argument("--check", action="store_true", help="check the stored data (uniqueness, cue restrictions)")
    ap.add_argument("--out", default=None, help="data directory (default: config bench.data_dir)")
    ap.add_argument("--config", default=None)
    args = ap.parse_args(argv)
    config = load_config(args.config)
    root = Path(args.out) if args.out else config.resolve(config.bench.data_dir)
    if args.regenerate:
        scenes, instructions = generate(config)
        write(scenes, instructions, root)
        print(f"wrote {len(scenes)} scenes and {len(instructions)} instructions to {root}")
    if args.check or not args.regenerate:
        return report_problems(check(load_dataset(config, root), config))
    return 0


def report_problems(problems: list[str], shown: int = 50) -> int:
    """Print a data check's problems (the first ``shown`` on stderr, the count on stdout); the exit code."""
    for p in problems[:shown]:
        print(p, file=sys.stderr)
    print(f"{len(problems)} problem(s)")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
