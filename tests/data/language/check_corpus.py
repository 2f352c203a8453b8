"""Format check for a referring-expression corpus folder (tests/data/language/<name>/).

A corpus folder holds ``expressions.yaml`` (a list of entries) and ``scenes/*.yaml`` (scene files
in the scene contract, docs/CONTRACTS.md). ``check(folder)`` returns a list of human-readable problems; an empty
list means the corpus is well formed. It checks:

- every scene file in ``scenes/`` loads and validates (robot.scene.load_scene / validate_layout),
  and keeps to the perception limits the corpora are written under: at most 12 objects, at least
  6 cm between the footprints of objects standing on the surface, no block stacked on a block of
  the same colour, no two same-coloured objects (or an object of the container's colour) inside
  one container;
- every entry is a mapping with ``id``, ``scene``, ``construction`` and ``say``, only known keys,
  a unique id, a construction from CONSTRUCTIONS and a scene file that exists;
- exactly one of ``target`` / ``targets`` / ``any_of`` (+ ``count``) / ``ambiguous`` /
  ``refuse: true``, with every object id (and ``previous``) present in the entry's scene.

Usable from a test (``assert not check(folder)``) or from the shell:
``.venv/bin/python tests/data/language/check_corpus.py tests/data/language/heldout``.
"""
from __future__ import annotations

import itertools
import sys
from pathlib import Path

import numpy as np

CONSTRUCTIONS = ("ordinal", "middle", "between", "negation", "groups", "viewpoint", "distance",
                 "support", "size", "counting", "typos", "polite")
ANSWER_KEYS = ("target", "targets", "any_of", "ambiguous", "refuse")
ENTRY_KEYS = ("id", "scene", "construction", "say", "previous", "count") + ANSWER_KEYS
MAX_OBJECTS = 12
MIN_GAP = 0.06          # m between footprints of objects standing on the surface


def _seg_dist(p: np.ndarray, a: np.ndarray, b: np.ndarray) -> float:
    ab = b - a
    t = float(np.clip(np.dot(p - a, ab) / max(float(np.dot(ab, ab)), 1e-12), 0.0, 1.0))
    return float(np.linalg.norm(p - (a + t * ab)))


def _poly_gap(P: np.ndarray, Q: np.ndarray) -> float:
    """Smallest distance between two non-overlapping convex polygons."""
    best = float("inf")
    for A, B in ((P, Q), (Q, P)):
        for p in A:
            for i in range(len(B)):
                best = min(best, _seg_dist(p, B[i], B[(i + 1) % len(B)]))
    return best


def _check_scene(path: Path) -> tuple[set[str] | None, list[str]]:
    """(object ids or None when the file does not load, problems)."""
    from robot.catalogue import NAMES
    from robot.scene import footprint, load_scene, validate_layout

    try:
        spec = load_scene(path)
        validate_layout(spec)
    except Exception as e:                       # noqa: BLE001 - report any failure as a problem
        return None, [f"{path.name}: does not load: {e}"]
    problems: list[str] = []
    ids = {o.id: o for o in spec.objects}
    if len(spec.objects) > MAX_OBJECTS:
        problems.append(f"{path.name}: {len(spec.objects)} objects (at most {MAX_OBJECTS})")
    standing = [o for o in spec.objects if o.at is not None]
    feet = {o.id: footprint(o) for o in standing}
    for a, b in itertools.combinations(standing, 2):
        gap = _poly_gap(feet[a.id], feet[b.id])
        if gap < MIN_GAP - 1e-6:
            problems.append(f"{path.name}: {a.id} and {b.id} are {gap * 100:.1f} cm apart "
                            f"(keep at least {MIN_GAP * 100:.0f} cm)")
    contents: dict[str, list] = {}
    for o in spec.objects:
        if o.on is None:
            continue
        base = ids[o.on]
        if NAMES[base.name].container:
            contents.setdefault(base.id, []).append(o)
        elif base.color == o.color:
            problems.append(f"{path.name}: {o.id} is stacked on {base.id} of the same colour ({o.color})")
    for cid, items in contents.items():
        colours = [i.color for i in items]
        if len(set(colours)) < len(colours):
            problems.append(f"{path.name}: container {cid} holds two objects of the same colour")
        if ids[cid].color in colours:
            problems.append(f"{path.name}: container {cid} holds an object of its own colour")
    return set(ids), problems


def _id_list(entry: dict, key: str, where: str, problems: list[str]) -> list[str]:
    value = entry[key]
    if not isinstance(value, list) or not value or not all(isinstance(v, str) and v for v in value):
        problems.append(f"{where}: '{key}' must be a non-empty list of object ids, got {value!r}")
        return []
    if len(set(value)) < len(value):
        problems.append(f"{where}: '{key}' lists an id twice: {value}")
    return value


def check(folder: str | Path) -> list[str]:
    """Problems found in the corpus folder (expressions.yaml + scenes/); [] when it is fine."""
    from robot.scene import yaml_load

    folder = Path(folder)
    problems: list[str] = []
    scene_dir = folder / "scenes"
    if not scene_dir.is_dir():
        return [f"{folder}: no scenes/ folder"]
    scenes: dict[str, set[str] | None] = {}
    for path in sorted(scene_dir.glob("*.yaml")):
        scenes[path.name], found = _check_scene(path)
        problems += found
    if not scenes:
        problems.append(f"{scene_dir}: no scene files")

    expr = folder / "expressions.yaml"
    if not expr.is_file():
        return problems + [f"{folder}: no expressions.yaml"]
    try:
        entries = yaml_load(expr.read_text())
    except Exception as e:                       # noqa: BLE001
        return problems + [f"{expr}: not valid YAML: {e}"]
    if not isinstance(entries, list) or not entries:
        return problems + [f"{expr}: must be a non-empty list of entries"]

    seen: set[str] = set()
    for n, entry in enumerate(entries):
        where = f"expressions.yaml entry {n + 1}"
        if not isinstance(entry, dict):
            problems.append(f"{where}: must be a mapping, got {entry!r}")
            continue
        eid = entry.get("id")
        if isinstance(eid, str) and eid:
            where = f"entry {eid}"
            if eid in seen:
                problems.append(f"{where}: duplicate id")
            seen.add(eid)
        else:
            problems.append(f"{where}: missing or empty 'id'")
        for key in entry:
            if key not in ENTRY_KEYS:
                problems.append(f"{where}: unknown key '{key}' (known: {', '.join(ENTRY_KEYS)})")
        say = entry.get("say")
        if not isinstance(say, str) or not say.strip():
            problems.append(f"{where}: 'say' must be a non-empty sentence")
        cons = entry.get("construction")
        if cons not in CONSTRUCTIONS:
            problems.append(f"{where}: construction {cons!r} is not one of {', '.join(CONSTRUCTIONS)}")
        scene = entry.get("scene")
        known = None
        if not isinstance(scene, str) or scene not in scenes:
            problems.append(f"{where}: scene {scene!r} is not a file in {scene_dir}")
        else:
            known = scenes[scene]

        answers = [k for k in ANSWER_KEYS if k in entry]
        if len(answers) != 1:
            problems.append(f"{where}: needs exactly one of {', '.join(ANSWER_KEYS)}, has {answers or 'none'}")
        used: list[str] = []
        if "target" in entry:
            if isinstance(entry["target"], str) and entry["target"]:
                used.append(entry["target"])
            else:
                problems.append(f"{where}: 'target' must be one object id, got {entry['target']!r}")
        if "targets" in entry:
            used += _id_list(entry, "targets", where, problems)
        if "ambiguous" in entry:
            cands = _id_list(entry, "ambiguous", where, problems)
            if len(cands) == 1:
                problems.append(f"{where}: 'ambiguous' needs at least two candidates")
            used += cands
        if "any_of" in entry:
            pool = _id_list(entry, "any_of", where, problems)
            used += pool
            count = entry.get("count")
            if isinstance(count, bool) or not isinstance(count, int) or not 1 <= count <= max(len(pool), 1):
                problems.append(f"{where}: 'any_of' needs 'count' between 1 and {len(pool)}, got {count!r}")
        elif "count" in entry:
            problems.append(f"{where}: 'count' only goes with 'any_of'")
        if "refuse" in entry and entry["refuse"] is not True:
            problems.append(f"{where}: 'refuse' must be true, got {entry['refuse']!r}")
        if "previous" in entry:
            if isinstance(entry["previous"], str) and entry["previous"]:
                used.append(entry["previous"])
            else:
                problems.append(f"{where}: 'previous' must be one object id, got {entry['previous']!r}")
        if known is not None:
            for oid in used:
                if oid not in known:
                    problems.append(f"{where}: object id {oid!r} is not in {scene}")
    return problems


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print("usage: check_corpus.py FOLDER", file=sys.stderr)
        return 2
    problems = check(argv[0])
    for p in problems:
        print(p)
    return 1 if problems else 0


if __name__ == "__main__":
    root = Path(__file__).resolve().parents[3]
    if str(root) not in sys.path:
        sys.path.insert(0, str(root))
    sys.exit(main(sys.argv[1:]))
