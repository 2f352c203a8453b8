"""What may go on or into what: the rule behind refusals a person would expect.

The rule, judged on what perception reports (top name and shape labels, footprints):

* **on** needs a flat, closed top: a block whose shape reads cuboid, rectangle, cylinder,
  circular or arch (an arch's top is flat; cubes are often read as arches), or a can or a jar
  (closed lids). Nothing is stacked on fruit, bags, bottles, cups, mugs, tape or triangular
  blocks (a ridge), though physics might balance it there.
* The top must be free (nothing resting on it) and big enough: the object's footprint radius
  at most ``MAX_OVERHANG`` times the supporter's.
* **on** an open container (box, bowl, bucket) means **in** it.
* **in** needs an open container, and the object must fit its opening (``spots_in_container``
  checks the footprint against the walls).

Every refusal is one sentence naming the object and the reason.
"""
from __future__ import annotations

from perception.records import PerceivedObject
from skills.geometry import describe, footprint, stacked_on

FLAT_BLOCK_SHAPES = ("cuboid", "rectangle", "cylinder", "circular", "arch")
CLOSED_TOPS = ("can", "jar")
CONTAINERS = ("box", "bowl", "bucket")
MAX_OVERHANG = 1.5        # held footprint radius / supporter footprint radius


def top_label(obj: PerceivedObject, kind: str) -> str | None:
    dist = obj.labels.get(kind) or {}
    return max(dist, key=dist.get) if dist else None


def is_container(obj: PerceivedObject) -> bool:
    """An open container, by the perceived name."""
    return top_label(obj, "name") in CONTAINERS


def flat_topped(obj: PerceivedObject) -> bool:
    """A flat closed top (see the module rule); unlabelled objects count as flat."""
    name = top_label(obj, "name")
    if name is None:
        return True
    if name in CLOSED_TOPS:
        return True
    return name == "block" and (top_label(obj, "shape") or "cuboid") in FLAT_BLOCK_SHAPES


def refuse_on(target: PerceivedObject, held_radius: float, others: list[PerceivedObject],
              label: str | None = None, held_name: str = "it") -> str | None:
    """Why nothing (of ``held_radius``) should be put on ``target``, or None if it may."""
    name = label or describe(target)
    if not flat_topped(target):
        return (f"I won't put anything on {name}: only a flat closed top (a block that is not "
                f"triangular, a can or a jar) holds an object steadily.")
    if any(o.segment != target.segment and stacked_on(o, target) for o in others):
        return f"Something is already on {name}; its top is not free."
    if held_radius > MAX_OVERHANG * footprint(target).radius:
        return f"{held_name[0].upper()}{held_name[1:]} is too big to stand on {name}: it would overhang its top."
    return None


def refuse_in(container: PerceivedObject, label: str | None = None) -> str | None:
    """Why nothing can be put into ``container``, or None if it is an open container."""
    if is_container(container):
        return None
    name = label or describe(container)
    return f"{name[0].upper()}{name[1:]} is not a container; I only put things into a box, a bowl or a bucket."
