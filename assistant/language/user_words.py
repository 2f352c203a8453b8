"""Words taught in conversation: the user lexicon file, and the lexicon it extends.

Four kinds of entry (docs/CONTRACTS.md, "User lexicon"):
* ``names``: a new name label ("widget") backed by its exemplars, each the perceived attribute
  distributions of one object it was taught on; recognised later by ``recognise``;
* ``colors``: a new colour word ("teal") backed by the colour distributions of its exemplars;
* ``properties``: a new property word, an adjective ("wobbly": "the wobbly block", "the block that
  is wobbly"), backed by its exemplars like a name; recognised into the labels of kind
  ``property`` (``PROPERTY``), which grounding reads as a soft factor (grounding/wider.py);
* ``synonyms``: a new word for a label the lexicon knows ("crimson" -> color red).

The file is YAML with ``version``, the sections and a closing ``count`` (a file written before
``properties`` existed has no such section and loads unchanged); it is written
atomically under its lock (robot/files.py), and a file that cannot be read is moved aside with a
warning and the robot starts with no taught words, like the task library.
"""
from __future__ import annotations

import copy
import math
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from perception.records import ATTRIBUTE_KINDS, PerceivedObject
from robot.errors import RobotAssistantError
from robot.files import atomic_write, keep_aside, locked

VERSION = 1
SHARPNESS = 2.0          # exemplar similarity ** SHARPNESS is the label's likelihood (an object of
                         # another kind scores < 0.3 ** 2 < min_cue_probability: refused, not guessed)
NAME_COLOUR_WEIGHT = 0.5 # a taught name is what a thing is: its exemplars' colour counts half
                         # (three red apples: a green apple is still one, a red one more so)
MAX_EXEMPLARS = 20
PROPERTY = "property"    # the label kind a taught property word's likelihood is recognised into
SECTIONS = (("name", "names"), ("color", "colors"), (PROPERTY, "properties"))   # kind -> file section
FIX = "fix the file by hand or delete it (the robot then forgets its taught words)"


class UserWordsError(RobotAssistantError):
    """The user lexicon file is corrupt or unwritable, or a taught word clashes with a known one."""


Dist = dict[str, dict[str, float]]     # kind -> label -> p (an exemplar's perceived labels)


@dataclass
class TaughtLabel:
    """A new label (a name, a colour or a property) and the objects it was shown on."""

    word: str
    kind: str                                   # "name" | "color" | "property"
    exemplars: list[Dist] = field(default_factory=list)

    def to_dict(self) -> dict:
        return {"exemplars": [{k: {lab: round(float(p), 4) for lab, p in d.items()} for k, d in e.items()}
                              for e in self.exemplars]}

    def likelihood(self, labels: Dist) -> float:
        """p(this label | an object with perceived ``labels``). Per attribute kind, the object's
        distribution is compared with the exemplars' mean (Bhattacharyya coefficient ``bc``), and
        the kind counts as much as the exemplars agree on it (``w``: the share of exemplar pairs
        with the same top label): ``prod_k (w_k bc_k + 1 - w_k)``. Three red tapes make colour
        count; a red, a green and a yellow apple leave it out. For a name, colour counts half; a
        property counts every kind fully (a red can and a red block: "wobbly" is the red of them)."""
        kinds = ("color",) if self.kind == "color" else ATTRIBUTE_KINDS
        score = 1.0
        for k in kinds:
            dists = [e.get(k, {}) for e in self.exemplars if e.get(k)]
            if not dists:
                continue
            mean: dict[str, float] = {}
            for d in dists:
                for lab, p in d.items():
                    mean[lab] = mean.get(lab, 0.0) + float(p) / len(dists)
            total = sum(mean.values()) or 1.0
            got = labels.get(k, {})
            bc = min(1.0, sum(math.sqrt(max(0.0, float(got.get(lab, 0.0))) * p / total) for lab, p in mean.items()))
            w = agreement(dists) * (NAME_COLOUR_WEIGHT if self.kind == "name" and k == "color" else 1.0)
            score *= w * bc + 1.0 - w
        return score ** SHARPNESS


def agreement(dists: list[dict[str, float]]) -> float:
    """The share of pairs of distributions with the same top label (1 for a single one)."""
    tops = [max(d.items(), key=lambda kv: kv[1])[0] for d in dists]
    pairs = [(a, b) for i, a in enumerate(tops) for b in tops[i + 1:]]
    return 1.0 if not pairs else sum(a == b for a, b in pairs) / len(pairs)


@dataclass
class UserWords:
    """The taught words of one user (one file)."""

    path: Path | None
    labels: dict[str, TaughtLabel] = field(default_factory=dict)       # word -> taught label
    synonyms: dict[str, tuple[str, str]] = field(default_factory=dict)  # word -> (kind, label)
    corrupt: bool = False

    # ---------------------------------------------------------------- file
    @classmethod
    def load(cls, path: str | Path) -> "UserWords":
        from robot.yamlio import read_yaml_file
        p = Path(path)
        words = cls(p)
        if not p.exists():
            return words
        data = read_yaml_file(p, UserWordsError, "user lexicon")
        if data is None:
            return words
        if not isinstance(data, dict) or data.get("version") != VERSION:
            raise UserWordsError(f"{p}: a user lexicon is a mapping with version: {VERSION}; {FIX}")
        if "count" not in data:
            raise UserWordsError(f"{p}: the file ends before its closing 'count:' line (truncated?); {FIX}")
        try:
            for kind, section in SECTIONS:
                for word, entry in (data.get(section) or {}).items():
                    ex = [{str(k): {str(lab): float(v) for lab, v in d.items()} for k, d in e.items()}
                          for e in entry["exemplars"]]
                    words.labels[str(word)] = TaughtLabel(str(word), kind, ex)
            for word, entry in (data.get("synonyms") or {}).items():
                words.synonyms[str(word)] = (str(entry["kind"]), str(entry["label"]))
        except (KeyError, TypeError, AttributeError, ValueError) as e:
            raise UserWordsError(f"{p}: malformed entry ({e}); {FIX}") from None
        if data["count"] != len(words.labels) + len(words.synonyms):
            raise UserWordsError(f"{p}: count is {data['count']} but the file holds "
                                 f"{len(words.labels) + len(words.synonyms)} words (truncated or edited?); {FIX}")
        return words

    @classmethod
    def load_or_empty(cls, path: str | Path) -> tuple["UserWords", str | None]:
        """Like ``load``, but a corrupt file is moved aside: no taught words, and a warning."""
        try:
            return cls.load(path), None
        except UserWordsError as e:
            p = Path(path)
            with locked(p):
                aside = keep_aside(p) if p.exists() else None
            words = cls(p, corrupt=True)
            return words, f"{e}. I start with no taught words; " + (f"the file is kept as {aside.name}." if aside
                                                                   else "the file is gone.")

    def to_yaml(self) -> str:
        data: dict = {"version": VERSION}
        for kind, section in SECTIONS:
            data[section] = {w: t.to_dict() for w, t in sorted(self.labels.items()) if t.kind == kind}
        data.update({"synonyms": {w: {"kind": k, "label": lab} for w, (k, lab) in sorted(self.synonyms.items())},
                     "count": len(self.labels) + len(self.synonyms)})
        return yaml.safe_dump(data, sort_keys=False, default_flow_style=None)

    def save(self) -> None:
        if self.path is None:
            return
        try:
            with locked(self.path):
                atomic_write(self.path, self.to_yaml())
        except OSError as e:
            raise UserWordsError(f"{self.path}: cannot write the user lexicon ({e.strerror or e}); "
                                 "check the directory or set language.user_words in config.yaml") from None
        self.corrupt = False

    # ---------------------------------------------------------------- teaching
    def teach(self, word: str, kind: str, obj: PerceivedObject) -> TaughtLabel:
        """Add ``obj``'s perceived labels as one more exemplar of ``word`` (a new word if unknown)."""
        if kind not in {k for k, _ in SECTIONS}:
            raise UserWordsError(f"cannot teach a {kind!r} word: the kinds are {[k for k, _ in SECTIONS]}")
        label = self.labels.get(word) or TaughtLabel(word, kind)
        if label.kind != kind:
            raise UserWordsError(f"'{word}' is already a taught {label.kind} word; forget it first")
        seen = {str(k): {str(lab): float(p) for lab, p in d.items() if str(lab) not in self.labels and p >= 0.005}
                for k, d in obj.labels.items() if k in ATTRIBUTE_KINDS}       # perception's own labels only
        label.exemplars = (label.exemplars + [seen])[-MAX_EXEMPLARS:]
        self.labels[word] = label
        return label

    def alias(self, word: str, kind: str, label: str) -> None:
        self.synonyms[word] = (kind, label)

    def forget(self, word: str) -> bool:
        return self.labels.pop(word, None) is not None or self.synonyms.pop(word, None) is not None

    def kind_of(self, word: str) -> str | None:
        """The kind of a taught label ("name", "color", "property"), None for a synonym or unknown."""
        t = self.labels.get(word)
        return t.kind if t is not None else None

    def known(self, word: str) -> bool:
        return word in self.labels or word in self.synonyms

    # ---------------------------------------------------------------- use
    def recognise(self, objects: list[PerceivedObject]) -> None:
        """Add each taught label's likelihood to every object's labels (in place)."""
        for t in self.labels.values():
            for o in objects:
                o.labels.setdefault(t.kind, {})[t.word] = t.likelihood(o.labels)

    def extend(self, data: dict) -> dict:
        """The base lexicon data (as read from YAML) with the taught words added."""
        out = copy.deepcopy(data)
        for w, t in self.labels.items():
            if t.kind == PROPERTY:           # a pre-modifier and predicate, like "flat" (modifiers.py)
                out["properties"] = {**(out.get("properties") or {}), w: [w]}
                continue
            out[t.kind][w] = {"words": [w]}
            out["labels"][t.kind] = list(out["labels"][t.kind]) + [w]
        for w, (kind, label) in self.synonyms.items():
            entry = out[kind].setdefault(label, {"words": [label]})
            entry["words"] = list(entry.get("words") or [label]) + [w]
        return out
