"""RBT-SCENE-sim-20: the benchmark's cluttered subset (20 scenes each of 12, 16, 20 objects).

Scenes come from ``robot.scene_clutter.clutter_scene`` (gaps down to 1 cm, stacks of 2-3
blocks, objects in boxes and bowls), each settled once in pybullet when generated
(``robot.sim.settle_check``: a scene where anything fell, slid or left its support is replaced
by the next seed). Instructions are written as for NL-INST-1/2/3-sim (``bench.dataset.write_for``,
the same 12 writers x 3 types, the target the first describable object in a seeded order), over
the truth with stacked objects at their spawn x, y, and without the "highest" / "lowest"
superlatives: the truth reads height as an object's own, which is not what a person means by
the highest block when blocks stand on blocks.

Stored beside RBT-SCENE-sim, never mixed into it: ``<bench.data_dir>/clutter/`` holds
``scenes/<id>.yaml``, ``scenes/index.yaml`` and ``instructions.jsonl`` in the same formats
(``python -m bench.clutter --regenerate``; ``--check`` validates the stored data).
"""
from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path
from typing import Any

from bench.dataset import (Dataset, Instruction, SceneEntry, _rng, instruction_problems, load_dataset, report_problems,
                           scene_seed, write, write_for)
from bench.truth import TrueObject, margins_from_config, objects_from_spec
from bench.writers import WRITERS, Style
from robot.config import Config, load_config
from robot.errors import SceneError

NAME = "RBT-SCENE-sim-20"
SUBSETS = (12, 16, 20)
SCENES_PER_SUBSET = 20
DATA_SUBDIR = "clutter"
SEED_OFFSET = 7_000_000              # clutter seeds never equal an RBT-SCENE-sim seed
MAX_SEED_BUMPS = 40
HEIGHT_WORDS = ("highest", "lowest")
MIN_GAP = 0.01                       # m, what robot.scene_clutter.ClutterOptions places with


def data_root(config: Config) -> Path:
    """Where the subset is stored: ``clutter/`` under ``bench.data_dir``."""
    return config.resolve(config.bench.data_dir) / DATA_SUBDIR


def writers() -> list[Style]:
    """The NL-INST writers without the height superlatives (see the module docstring)."""
    return [dataclasses.replace(s, sizes=tuple(g for g in s.sizes if g not in HEIGHT_WORDS))
            for s in WRITERS.values()]


def true_objects(spec: Any) -> list[TrueObject]:
    """The benchmark truth of a cluttered scene (stacked and contained objects included)."""
    return objects_from_spec(spec, stacked=True)


def scene_id(subset: int, k: int) -> str:
    return f"clt{subset:02d}_{k:02d}"


def generate_scene(config: Config, subset: int, k: int,
                   physics: bool = True) -> tuple[SceneEntry, Any, list[Instruction]]:
    """Scene ``k`` of ``subset`` objects with every writer's instructions, from its own seeds;
    ``physics``: settle each candidate in pybullet and skip it when anything moved."""
    from robot.scene_clutter import clutter_scene

    sid = scene_id(subset, k)
    reasons: list[str] = []
    for bump in range(MAX_SEED_BUMPS):
        seed = scene_seed(config.bench.seed, subset, k, bump) + SEED_OFFSET
        try:
            spec = clutter_scene(subset, seed)
        except SceneError as exc:
            reasons.append(str(exc))
            continue
        if physics:
            problems = _settle(config, spec, seed)
            if problems:
                reasons.append(problems[0])
                continue
        found = instructions_for(config, sid, subset, seed, spec)
        if found is not None:
            return SceneEntry(sid, subset, seed, found[0].target, f"scenes/{sid}.yaml"), spec, found
        reasons.append(f"seed {seed}: no target every writer can describe")
    raise SceneError(f"{NAME} {sid}: no usable scene in {MAX_SEED_BUMPS} seeds (last: {reasons[-1:]}); "
                     "lower the object count or loosen robot.scene_clutter.ClutterOptions")


def instructions_for(config: Config, sid: str, subset: int, seed: int, spec: Any) -> list[Instruction] | None:
    """Every writer's instructions for the first object, in the seed's order, that all of them
    can describe in ``spec`` (None when no object can be)."""
    m = margins_from_config(config)
    styles = writers()
    objects = true_objects(spec)
    order = sorted(objects, key=lambda o: o.id)
    _rng(seed, "target").shuffle(order)
    for target in order:
        found = write_for(target, objects, sid, subset, seed, styles, m)
        if found is not None:
            return found
    return None


def _settle(config: Config, spec: Any, seed: int) -> list[str]:
    from robot.sim.settle_check import settle_problems
    from robot.sim.world import World

    with World(config, seed=seed) as world:
        return settle_problems(world, spec)


def generate(config: Config, physics: bool = True,
             progress: bool = False) -> tuple[list[tuple[SceneEntry, Any]], list[Instruction]]:
    """All 60 scenes and their 2,160 instructions, deterministically."""
    scenes: list[tuple[SceneEntry, Any]] = []
    instructions: list[Instruction] = []
    for subset in SUBSETS:
        for k in range(1, SCENES_PER_SUBSET + 1):
            entry, spec, found = generate_scene(config, subset, k, physics)
            scenes.append((entry, spec))
            instructions.extend(found)
            if progress:
                print(f"{entry.id}: seed {entry.seed}, target {entry.target}", file=sys.stderr)
    return scenes, instructions


def load(config: Config, root: Path | None = None) -> Dataset:
    """The stored subset (``data_root(config)`` unless ``root`` is given)."""
    return load_dataset(config, Path(root) if root is not None else data_root(config))


def check(dataset: Dataset, config: Config) -> list[str]:
    """The stored subset is what it claims: 20 scenes per object count, each with that many
    objects, surface gaps of at least 1 cm, a stack and a filled container, no tower that falls;
    every instruction picks out its target uniquely, keeps its type's cue restrictions and uses
    no height superlative."""
    from robot.scene import footprint
    from robot.scene_clutter import structure
    from robot.scene_gen import footprint_gap

    m = margins_from_config(config)
    problems: list[str] = []
    for subset in SUBSETS:
        have = sum(1 for e in dataset.scenes if e.subset == subset)
        if have != SCENES_PER_SUBSET:
            problems.append(f"{dataset.root}: {have} scenes of {subset} objects, want {SCENES_PER_SUBSET}")
    for entry in dataset.scenes:
        where = f"{dataset.scene_path(entry)}"
        spec = dataset.load_spec(entry)
        if len(spec.objects) != entry.subset:
            problems.append(f"{where}: {len(spec.objects)} objects, the index says {entry.subset}")
        ground = [o for o in spec.objects if o.at is not None]
        feet = [footprint(o) for o in ground]
        for i in range(len(ground)):
            for j in range(i + 1, len(ground)):
                gap = footprint_gap(feet[i], feet[j])
                if gap < MIN_GAP - 1e-6:
                    problems.append(f"{where}: {ground[i].id} and {ground[j].id} are {gap * 100:.2f} cm apart "
                                    f"(at least {MIN_GAP * 100:g} cm)")
        shape = structure(spec)
        if not shape["stacks"] or any(not 2 <= len(s) <= 3 for s in shape["stacks"]):
            problems.append(f"{where}: stacks {shape['stacks']}; want at least one, of 2-3 blocks each")
        if not shape["filled"]:
            problems.append(f"{where}: no object inside a container")
        problems.extend(spec.warnings)
        objects = true_objects(spec)
        target = next((o for o in objects if o.id == entry.target), None)
        if target is None:
            problems.append(f"{where}: target {entry.target} is not in the scene")
            continue
        ins = dataset.for_scene(entry.id)
        if len(ins) != 3 * len(WRITERS):
            problems.append(f"{entry.id}: {len(ins)} instructions, want {3 * len(WRITERS)}")
        for i in ins:
            problems.extend(instruction_problems(i, target, objects, m))
            if any(set(node.most) & set(HEIGHT_WORDS) for node in i.ref.nodes()):
                problems.append(f"{i.id}: '{i.text}' uses a height superlative")
    return problems


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench.clutter", description=__doc__.splitlines()[0])
    ap.add_argument("--regenerate", action="store_true", help="write the scenes and instructions afresh")
    ap.add_argument("--check", action="store_true", help="validate the stored data")
    ap.add_argument("--out", default=None, help="data directory (default: <bench.data_dir>/clutter)")
    ap.add_argument("--config", default=None)
    args = ap.parse_args(argv)
    config = load_config(args.config)
    root = Path(args.out) if args.out else data_root(config)
    if args.regenerate:
        scenes, instructions = generate(config, progress=True)
        write(scenes, instructions, root,
              header=f"# {NAME}: generated by `python -m bench.clutter --regenerate`; do not edit by hand\n")
        print(f"wrote {len(scenes)} scenes and {len(instructions)} instructions to {root}")
    if args.check or not args.regenerate:
        return report_problems(check(load(config, root), config))
    return 0


if __name__ == "__main__":
    sys.exit(main())
