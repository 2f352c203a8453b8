"""Annotations (paper §4.4): the formal form of an object reference, e.g. ``cup(right(leftmost(block)))``.

An annotation is a list of typed parts written outermost first; the paper indexes them from the
inside out and Algorithm 3 (chain.py) reads them in that order. Each part knows its kind, so the
chain never has to guess whether "orange" is a fruit or a colour.

Order we write (outermost first) for one node: group relations (GROUP_ORDER), colours, shapes,
materials, then the head (name or "object"), then the binary relation and its landmark's parts:
"the leftmost and foremost object" -> ``leftmost(foremost(object))``,
"the red block on the right" -> ``rightmost(red(block))``.
"""
from __future__ import annotations

from dataclasses import dataclass

from assistant.language.errors import LanguageError

PART_KINDS = ("name", "color", "shape", "material", "group", "binary",
              # the wider language (modifiers.py): ranks, layout, viewpoint, support, negation
              "ordinal", "middle", "speaker", "layout", "property", "support", "not", "other", "first")


@dataclass(frozen=True)
class Part:
    """One annotation part: a canonical label and its kind; label None = nameless head ("object")."""

    kind: str
    label: str | None
    negated: bool = False                  # "not in the box": the relation's complement
    args: tuple = ()                       # "between": (second landmark Annotation,); "not": (kind, label) pairs;
                                           # "layout": (LayoutRef,)

    def text(self) -> str:
        if self.kind == "not":
            return "not_" + "_".join(getattr(label, "label", lambda: str(label))().replace(" ", "_")
                                     for _, label in self.args)
        if self.kind == "first":                       # "the three at the back": first3_backmost
            n, _, group = str(self.label).partition(":")
            return f"first{n}_{group}"
        if self.kind == "binary" and self.args:
            return f"{'not_' if self.negated else ''}{self.label}[{self.args[0]}]"
        base = "object" if self.label is None else self.label
        if self.kind == "speaker":
            base = "speaker_" + base
        return ("not_" + base) if self.negated else base


@dataclass(frozen=True)
class Annotation:
    """Parts outermost first, exactly as the annotation string reads left to right."""

    parts: tuple[Part, ...]

    def __str__(self) -> str:
        texts = [p.text() for p in self.parts]
        return "(".join(texts) + ")" * (len(texts) - 1)

    def inside_out(self) -> list[Part]:
        """Parts sorted ascendingly by their paper index (innermost first), Alg. 3's input order."""
        return list(reversed(self.parts))


def split_annotation(text: str) -> list[str]:
    """``cup(right(leftmost(block)))`` -> ["cup", "right", "leftmost", "block"] (outermost first)."""
    s = text.strip()
    opened = s.count("(")
    if opened != s.count(")") or not s.endswith(")" * opened) or ")" in s[: len(s) - opened]:
        raise LanguageError(f"Malformed annotation '{text}': expected nested parts like cup(right(block)).")
    words = [w.strip() for w in s[: len(s) - opened].split("(")]
    if not all(words):
        raise LanguageError(f"Malformed annotation '{text}': an empty part.")
    return words


def parse_annotation(text: str, lexicon) -> Annotation:
    """Type the parts of an annotation string with the lexicon.

    A part right inside a binary relation's parent, or the innermost part, is a head (name, or
    "object"); any other part is an attribute or relation, so "orange(block)" is a colour.
    """
    words = split_annotation(text)
    parts: list[Part] = []
    for i, word in enumerate(words):
        inner = words[i + 1] if i + 1 < len(words) else None
        head = inner is None or lexicon.kind_of(inner) == "binary"
        kinds = lexicon.kinds_of(word)
        if word == "object":
            parts.append(Part("name", None))
        elif head and "name" in kinds:
            parts.append(Part("name", lexicon.canonical("name", word)))
        else:
            order = [k for k in ("binary", "color", "shape", "material", "group", "name") if k in kinds]
            if not order:
                raise LanguageError(f"I don't know the word '{word}' in annotation '{text}'.", word=word)
            parts.append(Part(order[0], lexicon.canonical(order[0], word)))
    return Annotation(tuple(parts))
