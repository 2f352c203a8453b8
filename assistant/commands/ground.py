"""`robot-assistant ground --scene F "instruction"... [--json] [--perception full|oracle]`.

Builds the scene, perceives it once (simulated Kinect + perception pipeline, or the oracle that
reads the simulator's truth), then for each instruction parses it and grounds its target
reference. A batch never aborts: every instruction gets one line (``--json``: one JSON object,
JSON Lines, docs/CONTRACTS.md), and a refused one carries ``"target": null`` and
``"error": {"kind", "message", "word"}`` (kind: unknown_word, not_understood, no_match,
ambiguous, no_referent, ... as the exception names it). Exit status: 0 every instruction
grounded, 1 some not, 2 bad input (missing or bad scene file: one line, nothing grounded).
"""
from __future__ import annotations

import json
import logging
import time
from dataclasses import dataclass

from assistant.grounding.ground import Grounding, ground_chain, ground_plural
from perception.records import Percept
from robot.config import Config
from assistant.commands.output import SCHEMA, error_json
from assistant.grounding.errors import GroundingError
from robot.errors import RobotAssistantError

log = logging.getLogger(__name__)
PERCEPTION_STAGES = ("capture", "segmentation", "attributes")


@dataclass
class Parsed:
    """One instruction and its parse (``command`` None and ``error`` set when it could not be parsed)."""

    text: str
    command: object            # assistant.language.command.Command
    parse_ms: float
    error: dict | None = None

    @property
    def reference(self):
        """The reference to ground: the target, else the destination's landmark."""
        c = self.command
        if getattr(c, "target", None) is not None:
            return c.target
        dest = getattr(c, "destination", None)
        return dest.landmark if dest is not None else None


def parse_all(instructions: list[str], lexicon, config: Config) -> list[Parsed]:
    """Parse every instruction; one that cannot be parsed keeps its error (the batch goes on)."""
    from assistant.language.parser import parse
    from assistant.language.tokens import spacy_model

    spacy_model(config.language.spacy_model)      # load once, outside the per-instruction timing
    out = []
    for text in instructions:
        t0 = time.perf_counter()
        try:
            out.append(Parsed(text, parse(text, lexicon, config), (time.perf_counter() - t0) * 1e3))
        except Exception as e:                      # noqa: BLE001 - one bad line never ends the batch
            log.debug("parse of %r failed", text, exc_info=not isinstance(e, RobotAssistantError))
            out.append(Parsed(text, None, (time.perf_counter() - t0) * 1e3, error_json(e)))
    return out


def perceive_scene(scene: str, mode: str, config: Config) -> Percept:
    """Build the scene in a headless world and perceive it once (``full`` or ``oracle``)."""
    return perceive_scene_modes(scene, (mode,), config)[mode]


def perceive_scene_modes(scene: str, modes, config: Config) -> dict[str, Percept]:
    """Build the scene once and perceive it in each of ``modes`` ("oracle", "full")."""
    from robot.scene import load_scene
    from robot.sim.scene import build_scene
    from robot.sim.world import World

    spec = load_scene(scene)                      # names the file if it is missing or bad
    out: dict[str, Percept] = {}
    with World(config, gui=False) as world:
        build_scene(world, spec)
        if "oracle" in modes:
            from perception.oracle import oracle_percept
            from robot.sim.truth import SimTruth

            out["oracle"] = oracle_percept(SimTruth(world))
        if "full" in modes:
            from assistant.commands.output import note_model_training
            from perception.pipeline import Perceiver
            from robot.sim.kinect import Kinect

            note_model_training(config)
            t0 = time.perf_counter()
            frame = Kinect(world, config.camera).capture(world.rng)
            capture_ms = (time.perf_counter() - t0) * 1e3
            percept = Perceiver(config).perceive(frame)
            percept.timing_ms.setdefault("capture", capture_ms)
            out["full"] = percept
    return out


def ground_one(item: Parsed, percept: Percept, lexicon, config: Config) -> tuple[dict, bool]:
    """The JSON record of one instruction (``"schema": 1`` first) and whether it was grounded."""
    record: dict = {"schema": SCHEMA, "instruction": item.text}
    t0 = time.perf_counter()
    if item.error is not None:
        record.update({"annotation": None, "target": None, "error": item.error})
    else:
        try:
            record.update(_ground(item, percept, lexicon, config))
        except Exception as e:                      # noqa: BLE001 - one bad line never ends the batch
            log.debug("grounding of %r failed", item.text, exc_info=not isinstance(e, RobotAssistantError))
            ref = item.reference
            err = error_json(e)
            record.update({"annotation": getattr(ref, "annotation", None), "target": None, "probability": 0.0,
                           "ambiguous": False, "candidates": [], "references": [], "reason": err["message"],
                           "error": err})
    if record["target"] is None and "error" not in record:
        record["error"] = {"kind": "no_match", "message": record.get("reason") or "Nothing fits.", "word": None}
    stages = percept.timing_ms if percept is not None else {}
    record["timing_ms"] = {**{k: round(float(stages.get(k, 0.0)), 3) for k in PERCEPTION_STAGES},
                           "parse": round(item.parse_ms, 3),
                           "grounding": round((time.perf_counter() - t0) * 1e3, 3)}
    return record, record["target"] is not None


def _ground(item: Parsed, percept: Percept, lexicon, config: Config) -> dict:
    """The grounding fields of one parsed instruction (raises what the grounding raises)."""
    ref = item.reference
    out: dict = {"annotation": getattr(ref, "annotation", None)}
    if ref is None or ref.chain is None:
        what = "it" if ref is None else ref.annotation
        reason = f"'{what}' refers to nothing said before; name the object."
        out.update({"target": None, "probability": 0.0, "ambiguous": False, "candidates": [], "references": [],
                    "reason": reason, "error": {"kind": "no_referent", "message": reason, "word": None}})
    elif ref.plural:
        try:
            ids = [o.id for o in ground_plural(ref, percept, lexicon, config)]
        except GroundingError as e:
            err = error_json(e)
            out.update({"target": None, "targets": [], "plural": True, "probability": 0.0, "ambiguous": False,
                        "candidates": [], "references": [], "reason": err["message"], "error": err})
        else:
            out.update({"target": ids[0], "targets": ids, "plural": True, "probability": 1.0, "ambiguous": False,
                        "candidates": [{"id": i, "probability": 1.0} for i in ids], "references": []})
    else:
        g: Grounding = ground_chain(ref.chain, percept, lexicon, config, definite=ref.definite)
        out.update(g.to_json())
    fixes = getattr(item.command, "corrections", None) or []
    if fixes:                                      # "I read 'blok' as 'block'."
        out["corrections"] = [{"said": c.said, "read_as": c.read_as, "message": c.sentence()} for c in fixes]
    if getattr(ref, "viewpoint", None):
        out["viewpoint"] = ref.viewpoint           # "speaker": a direction was taken from the speaker's side
    if getattr(ref, "count", None):
        out["count"] = ref.count
    return out


def human_line(record: dict) -> str:
    """A short line for the terminal."""
    head = f"{record['instruction']!r} [{record.get('annotation')}] -> "
    if record["target"] is None:
        err = record.get("error") or {}
        return head + f"nothing: {err.get('message') or record.get('reason', '')}"
    if record.get("plural"):
        return head + ", ".join(record["targets"])
    line = head + f"{record['target']} (p={record['probability']:.2f})"
    for fix in record.get("corrections", []):
        line = fix["message"] + " " + line
    if record["ambiguous"] and len(record["candidates"]) > 1:
        second = record["candidates"][1]
        line += f", ambiguous with {second['id']} (p={second['probability']:.2f})"
    return line


def ground_batch(scene: str, instructions: list[str], config: Config, perception: str = "full"):
    """Yield ``(record, grounded)`` per instruction; a bad scene file raises (SceneError) before any."""
    from assistant.language.lexicon import load_lexicon

    percept = perceive_scene(scene, perception, config)       # a bad scene file: exit 2 before anything
    lexicon = load_lexicon(config)
    parsed = parse_all(list(instructions), lexicon, config)
    for item in parsed:
        yield ground_one(item, percept, lexicon, config)


def run(args, config: Config) -> int:
    all_grounded = True
    from robot.paths import scene_file

    for record, ok in ground_batch(str(scene_file(args.scene)), args.instructions, config, args.perception):
        all_grounded &= ok
        print(json.dumps(record) if args.json else human_line(record), flush=True)
    return 0 if all_grounded else 1
