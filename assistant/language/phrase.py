"""The noun phrase the grammar builds and the wider-language modifiers fill in, and its annotation parts.

Its own module so that both assistant/language/rules.py (the grammar) and
assistant/language/modifiers.py (the modifier steps) import it, and neither imports the other
for it.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from assistant.language.annotation import Annotation, Part
from assistant.language.errors import LanguageError
from assistant.language.lexicon import GROUP_ORDER


@dataclass
class NounPhrase:
    """A parsed reference before it becomes an annotation."""

    start: int
    end: int = 0
    quantifier: str | None = None
    plural: bool = False
    anaphora: str | None = None          # "it" | "them"
    head: str | None = None              # canonical name; None = nameless
    colors: list[str] = field(default_factory=list)
    shapes: list[str] = field(default_factory=list)
    materials: list[str] = field(default_factory=list)
    groups: list[str] = field(default_factory=list)
    relation: str | None = None
    landmark: "NounPhrase | None" = None
    # the wider language (modifiers.py)
    ordinal: int | None = None
    ordinal_at: int = 0                  # index in ``groups`` of the superlative the ordinal ranks by
    ordinal_from: str | None = None      # "from the left" -> leftmost
    middle: bool = False
    negations: list[tuple] = field(default_factory=list)
    other: bool = False
    props: list[str] = field(default_factory=list)
    support: list[str] = field(default_factory=list)
    layouts: list = field(default_factory=list)
    speaker_groups: list[str] = field(default_factory=list)
    robot_said: list[str] = field(default_factory=list)
    firsts: list[tuple[int, str]] = field(default_factory=list)   # "of the three at the back": (3, backmost)   # groups said in the robot's frame ("nearest you")
    landmark2: "NounPhrase | None" = None
    relation_negated: bool = False
    count: int | None = None             # "the two red blocks", "both cups", "three blocks"
    definite: bool = True                # "a big red block": any that fits, no question

    def parts(self) -> list[Part]:
        """Annotation parts outermost first (order documented in annotation.py)."""
        if self.anaphora:
            raise LanguageError(f"I can't use '{self.anaphora}' as a landmark: please name the object.")
        groups = list(self.groups)
        ordinal = None
        if self.ordinal is not None:
            by = self.ordinal_from
            rank = self.ordinal
            if by is None and self.ordinal_at < len(groups):
                by = groups.pop(self.ordinal_at)       # "the second largest": the ordinal ranks by it
                rank = abs(rank)                       # "the last block on the right" is the rightmost
            elif by is None and groups:
                by = groups.pop(0)
                rank = abs(rank)
            ordinal = Part("ordinal", f"{rank}:{by or ''}")
        layouts = list(self.layouts)
        if ordinal is not None or self.middle or self.speaker_groups:   # "the second from the left at the front"
            by = ordinal.label.partition(":")[2] if ordinal is not None else None
            groups, layouts = _regions_as_layouts(groups, layouts, by or (self.speaker_groups or [None])[0])
        groups = sorted(dict.fromkeys(groups), key=GROUP_ORDER.index)
        out = [Part("group", g) for g in groups]
        out += [ordinal] if ordinal is not None else []
        out += [Part("middle", "middle")] if self.middle else []
        out += [Part("speaker", g) for g in dict.fromkeys(self.speaker_groups)]
        out += [Part("not", "not", args=tuple(n)) for n in self.negations]   # after the layout: the line's
        out += [Part("layout", lay.label(), args=(lay,)) for lay in layouts]       # objects but the cup
        out += [Part("first", f"{n}:{g}") for n, g in self.firsts]
        out += [Part("property", p) for p in dict.fromkeys(self.props)]
        out += [Part("support", s) for s in dict.fromkeys(self.support)]
        out += [Part("other", "other")] if self.other else []
        out += [Part("color", c) for c in dict.fromkeys(self.colors)]
        out += [Part("shape", s) for s in dict.fromkeys(self.shapes)]
        out += [Part("material", m) for m in dict.fromkeys(self.materials)]
        out.append(Part("name", self.head))
        if self.relation is not None and self.landmark is not None:
            second = (Annotation(tuple(self.landmark2.parts())),) if self.landmark2 is not None else ()
            out.append(Part("binary", self.relation, negated=self.relation_negated, args=second))
            out += self.landmark.parts()
        return out


_ACROSS = {"foremost": ("row", "front"), "backmost": ("row", "back"),
           "leftmost": ("column", "left"), "rightmost": ("column", "right")}
_AXIS = {"foremost": "y", "backmost": "y", "leftmost": "x", "rightmost": "x"}


def _regions_as_layouts(groups: list[str], layouts: list, by: str | None) -> tuple[list[str], list]:
    """Beside a rank along one axis, a side on the other axis names a region, not a rival rank:
    "the second block from the left at the front" counts within the front row."""
    from perception.layout import LayoutRef

    axis = _AXIS.get((by or "").replace("speaker_", ""))
    keep, layouts = [], list(layouts)
    for g in groups:
        if g in _ACROSS and _AXIS[g] != axis:
            kind, side = _ACROSS[g]
            bare = [k for k, lay in enumerate(layouts) if lay.kind == kind and lay.side is None]
            if bare:                                   # "in the row nearest you": that row's side
                layouts[bare[0]] = LayoutRef(kind, side)
            else:
                layouts.append(LayoutRef(kind, side))
        else:
            keep.append(g)
    return keep, layouts

