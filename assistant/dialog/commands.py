"""Utterances for reliability runs, made from what is in a scene: refusals, valid commands, questions.

``things_from_percept`` names the objects as the robot reads them (top colour and name labels),
so a generated refusal is a refusal by the robot's own rule (skills/rules.py), not by a label
the camera happened to misread. Every draw takes an explicit ``numpy`` generator.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from perception.records import Percept
from robot.catalogue import NAMES
from skills.geometry import grasp_axis
from skills.rules import flat_topped, is_container, top_label

GRIPPER_OPENS = 0.063       # m: a little under the PG70's 69 mm stroke (PickUp keeps 6 mm spare)


@dataclass(frozen=True)
class Thing:
    """One object as a sentence may name it."""

    words: str                  # "red block"
    name: str
    container: bool
    flat: bool
    graspable: bool
    scene_id: str | None = None


def things_from_percept(percept: Percept) -> list[Thing]:
    out = []
    for o in percept.objects:
        name, color = top_label(o, "name") or "object", top_label(o, "color")
        words = f"{color} {name}" if color else name
        out.append(Thing(words, name, is_container(o), flat_topped(o), grasp_axis(o)[1] < GRIPPER_OPENS, o.id))
    return out


def _unique(things: list[Thing]) -> list[Thing]:
    """Things whose words name only them (no clarification question needed)."""
    return [t for t in things if sum(u.words == t.words for u in things) == 1]


def refusals(things: list[Thing], holding: bool, rng: np.random.Generator, k: int) -> list[str]:
    """``k`` commands the robot must refuse (or ask about) without moving anything."""
    uniq = _unique(things)
    absent = [n for n in NAMES if all(t.name != n for t in things)]
    pool = ["grab", "pick up", "move", "take", "lift"]
    pool += [f"pick up the {n}" for n in absent] + [f"move the purple {n} to the ground" for n in absent[:3]]
    not_in = [t for t in uniq if not t.container]
    not_on = [t for t in uniq if not t.container and not t.flat]
    containers = [t for t in uniq if t.container]
    if holding:
        pool += [f"pick up the {t.words}" for t in uniq] + [f"grab the {t.words}" for t in uniq[:3]]
        pool += [f"put it in the {t.words}" for t in not_in] + [f"put it on the {t.words}" for t in not_on]
        pool += [f"move the {t.words} to the ground" for t in uniq]
        pool += [f"put the {t.words} in the {c.words}" for t in uniq for c in containers if t is not c]
        pool += [f"put the {c.words} in the {c.words}" for c in containers]
    else:
        pool += ["put it down", "put it on the ground", "drop it"]
        pool += [f"put it in the {t.words}" for t in containers] + [f"put it on the {t.words}" for t in uniq[:3]]
        movable = [t for t in uniq if t.graspable and not t.container]
        pool += [f"put the {t.words} in the {d.words}" for t in movable for d in not_in if d is not t]
        pool += [f"move the {t.words} into the {d.words}" for t in movable for d in not_in if d is not t]
        pool += [f"put the {t.words} on the {d.words}" for t in movable for d in not_on if d is not t]
        pool += [f"put the {c.words} in the {c.words}" for c in containers]
        pool += [f"put the {t.words} on the {t.words}" for t in movable]
        pool += [f"pick up the {c.words}" for c in uniq if not c.graspable]
    pool = sorted(set(pool))
    idx = rng.choice(len(pool), size=min(k, len(pool)), replace=False)
    return [pool[int(i)] for i in idx]


def valid(things: list[Thing], holding: bool, rng: np.random.Generator) -> str:
    """A command that should normally succeed (it may still be refused: that is allowed)."""
    uniq = _unique(things)
    movable = [t for t in uniq if t.graspable and not t.container] or uniq
    containers = [t for t in uniq if t.container]
    flats = [t for t in uniq if t.flat and not t.container]
    if holding:
        opts = ["put it down", "put it on the ground on the left", "put it on the ground on the right"]
        opts += [f"put it in the {c.words}" for c in containers] + [f"put it on the {t.words}" for t in flats]
        opts += [f"put it on the ground in front of the {t.words}" for t in uniq]
    else:
        opts = [f"pick up the {t.words}" for t in movable]
        opts += [f"move the {t.words} into the {c.words}" for t in movable for c in containers]
        opts += [f"put the {t.words} on the ground to the left of the {d.words}" for t in movable[:2] for d in uniq
                 if d is not t]
    return opts[int(rng.integers(len(opts)))] if opts else "where is the red block"


def question(things: list[Thing], rng: np.random.Generator) -> str:
    """A turn that moves nothing by design: where-is, task questions, stray answers, yes/no."""
    opts = [f"where is the {t.words}" for t in things]
    opts += ["what does sort mean", "the one on the left", "yes", "no", "never mind", "hello", "",
             "the red one", "sort the blocks", "forget it", "is it?"]
    return opts[int(rng.integers(len(opts)))]
