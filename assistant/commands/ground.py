"""`robot-assistant ground --scene F "instruction"... [--json] [--perception full|oracle]`.

Builds the scene, perceives it once (simulated Kinect + perception pipeline, or the oracle that
reads the simulator's truth), then for each instruction parses it and grounds its target
reference. ``--json``: one JSON object per instruction (JSON Lines), DESIGN.md's contract.
Exit status: 0 every instruction grounded, 1 some not grounded, 2 bad input (missing scene
file, unknown word: reported by the CLI as one line, before anything is perceived).
"""
from __future__ import annotations

import json
import time
from dataclasses import dataclass

from assistant.grounding.ground import Grounding, ground_chain, ground_plural
from perception.records import Percept
from robot.config import Config
from robot.errors import GroundingError

PERCEPTION_STAGES = ("capture", "segmentation", "attributes")


@dataclass
class Parsed:
    """One instruction and its parse."""

    text: str
    command: object            # assistant.language.command.Command
    parse_ms: float

    @property
    def reference(self):
        """The reference to ground: the target, else the destination's landmark."""
        c = self.command
        if getattr(c, "target", None) is not None:
            return c.target
        dest = getattr(c, "destination", None)
        return dest.landmark if dest is not None else None


def parse_all(instructions: list[str], lexicon, config: Config) -> list[Parsed]:
    """Parse every instruction first, so an unknown word fails before the scene is built."""
    from assistant.language.parser import parse
    from assistant.language.tokens import spacy_model

    spacy_model(config.language.spacy_model)      # load once, outside the per-instruction timing
    out = []
    for text in instructions:
        t0 = time.perf_counter()
        command = parse(text, lexicon, config)
        out.append(Parsed(text, command, (time.perf_counter() - t0) * 1e3))
    return out


def perceive_scene(scene: str, mode: str, config: Config) -> Percept:
    """Build the scene in a headless world and perceive it once (``full`` or ``oracle``)."""
    from robot.scene import build_scene, load_scene
    from robot.world import World

    spec = load_scene(scene)                      # names the file if it is missing or bad
    with World(config, gui=False) as world:
        build_scene(world, spec)
        if mode == "oracle":
            from perception.oracle import oracle_percept

            return oracle_percept(world)
        from perception.pipeline import Perceiver
        from robot.kinect import Kinect

        t0 = time.perf_counter()
        frame = Kinect(world, config.camera).capture(world.rng)
        capture_ms = (time.perf_counter() - t0) * 1e3
        percept = Perceiver(config).perceive(frame)
        percept.timing_ms.setdefault("capture", capture_ms)
        return percept


def ground_one(item: Parsed, percept: Percept, lexicon, config: Config) -> tuple[dict, bool]:
    """The JSON record of one instruction and whether it was grounded."""
    ref = item.reference
    record: dict = {"instruction": item.text, "annotation": getattr(ref, "annotation", None)}
    t0 = time.perf_counter()
    grounded = False
    if ref is None or ref.chain is None:
        what = "it" if ref is None else ref.annotation
        record.update({"target": None, "probability": 0.0, "ambiguous": False, "candidates": [],
                       "references": [], "reason": f"'{what}' refers to nothing said before; name the object."})
    elif ref.plural:
        try:
            objs = ground_plural(ref, percept, lexicon, config)
            ids = [o.id for o in objs]
            record.update({"target": ids[0], "targets": ids, "plural": True, "probability": 1.0,
                           "ambiguous": False, "candidates": [{"id": i, "probability": 1.0} for i in ids],
                           "references": []})
            grounded = True
        except GroundingError as e:
            record.update({"target": None, "targets": [], "plural": True, "probability": 0.0, "ambiguous": False,
                           "candidates": [], "references": [], "reason": str(e)})
    else:
        g: Grounding = ground_chain(ref.chain, percept, lexicon, config)
        record.update(g.to_json())
        grounded = g.target is not None
    stages = percept.timing_ms
    record["timing_ms"] = {**{k: round(float(stages.get(k, 0.0)), 3) for k in PERCEPTION_STAGES},
                           "parse": round(item.parse_ms, 3),
                           "grounding": round((time.perf_counter() - t0) * 1e3, 3)}
    return record, grounded


def human_line(record: dict) -> str:
    """A short line for the terminal."""
    head = f"{record['instruction']!r} [{record['annotation']}] -> "
    if record["target"] is None:
        return head + f"nothing: {record.get('reason', '')}"
    if record.get("plural"):
        return head + ", ".join(record["targets"])
    line = head + f"{record['target']} (p={record['probability']:.2f})"
    if record["ambiguous"] and len(record["candidates"]) > 1:
        second = record["candidates"][1]
        line += f", ambiguous with {second['id']} (p={second['probability']:.2f})"
    return line


def run(args, config: Config) -> int:
    from assistant.language.lexicon import load_lexicon

    lexicon = load_lexicon(config)
    parsed = parse_all(list(args.instructions), lexicon, config)
    percept = perceive_scene(args.scene, args.perception, config)
    all_grounded = True
    for item in parsed:
        record, ok = ground_one(item, percept, lexicon, config)
        all_grounded &= ok
        print(json.dumps(record) if args.json else human_line(record), flush=True)
    return 0 if all_grounded else 1

