"""The robot's vocabulary: catalogue labels, their synonyms/hypernyms and relation wordings.

Loaded from the YAML file named by ``config.language.lexicon`` (one file, validated at load).
The parser matches surface phrases from here; the grounding solver asks which catalogue labels a
word covers (``label_weights``); the speech recogniser builds its grammar from ``vocabulary()``.
"""
from __future__ import annotations

import functools
import itertools
import re
from dataclasses import dataclass, field
from pathlib import Path


from assistant.language.errors import LanguageError
from robot.errors import ConfigError

ATTRIBUTE_KINDS = ("name", "color", "shape", "material")
RELATION_KINDS = ("group", "binary")
KINDS = ATTRIBUTE_KINDS + RELATION_KINDS
# Canonical order of group relations (outermost first in an annotation).
GROUP_ORDER = ("leftmost", "rightmost", "foremost", "backmost", "highest", "lowest",
               "widest", "narrowest", "largest", "smallest")
BINARY_ORDER = ("left", "right", "in_front_of", "behind")
NAMELESS = "object"          # annotation word for a nameless head ("the red one" -> red(object))

_TOP_KEYS = {"labels", *ATTRIBUTE_KINDS, "group", "binary", "verbs", "task_particles", "nameless",
             "anaphora", "determiners", "quantifiers", "ground", "relative", "destination",
             "criterion", "fillers", "task_words", "receptacles", "cancel", "affirm", "deny", "teach_end", "query"}
# The wider typed language (rules.py, modifiers.py); optional so an older lexicon still loads.
_OPTIONAL_KEYS = {"ordinals", "ordinal_from", "middle", "negation", "other", "layout", "layout_side",
                  "layout_post", "speaker", "speaker_frame", "corners", "layout_end", "robot_frame", "robot_groups", "properties", "relations",
                  "support", "polite_verbs", "wants", "polite", "group_more", "nameless_more", "numbers",
                  "relative_more", "conversation", "questions", "question_prefixes",
                  "question_relations", "question_comparatives", "question_attributes", "teach_words"}
_ENTRY_KEYS = {"words", "covers", "phrases"}


def expand(pattern: str) -> list[str]:
    """All phrases of an alternation pattern: "{a|b} c" -> ["a c", "b c"] (lowercase, single spaces)."""
    parts = re.split(r"(\{[^}]*\})", pattern.lower())
    choices = [p[1:-1].split("|") if p.startswith("{") and p != "{task}" else [p] for p in parts]
    out = []
    for combo in itertools.product(*choices):
        phrase = " ".join("".join(combo).split())
        if phrase:
            out.append(phrase)
    return out


def plural(word: str) -> str:
    """English plural of a (last) word: box -> boxes, cherry -> cherries, block -> blocks."""
    if re.search(r"(s|x|z|ch|sh)$", word):
        return word + "es"
    if re.search(r"[^aeiou]y$", word):
        return word[:-1] + "ies"
    return word + "s"


@dataclass(frozen=True)
class Entry:
    """One canonical word of an attribute or relation kind."""

    kind: str
    canonical: str
    words: tuple[str, ...]                 # surface forms (before a head, for group relations)
    covers: dict[str, float]               # catalogue labels this word refers to, with weights
    phrases: tuple[str, ...] = ()          # group relations: forms after the head ("on the left")


@dataclass(eq=False)
class Lexicon:
    """Validated lexicon; see lexicon.yaml for the meaning of each section."""

    source: str
    labels: dict[str, tuple[str, ...]]                 # catalogue labels per attribute kind
    entries: dict[str, dict[str, Entry]]               # kind -> canonical -> entry
    lists: dict[str, object]                           # the other sections, phrases expanded
    surface: dict[str, dict[str, str]] = field(default_factory=dict)   # kind -> phrase -> canonical
    plurals: dict[str, dict[str, str]] = field(default_factory=dict)   # kind -> plural phrase -> canonical

    # -- queries used by the parser, the grounding solver and the speech grammar ----------------
    def kinds_of(self, word: str) -> list[str]:
        """Every kind a word (or phrase) can be, canonical labels first, in KINDS order."""
        w = " ".join(word.lower().replace("_", " ").split())
        found = [k for k in KINDS if w in self.entries[k] or w.replace(" ", "_") in self.entries[k]]
        for k in KINDS:
            if k not in found and (w in self.surface[k] or w in self.plurals.get(k, {})):
                found.append(k)
        return found

    def kind_of(self, word: str) -> str | None:
        """The kind of a word: "name" | "color" | "shape" | "material" | "group" | "binary" | None.

        A canonical label wins over a surface form ("left" is the binary label, although "the left
        one" uses it as a group word); among equals the order of KINDS decides ("orange" -> name).
        """
        kinds = self.kinds_of(word)
        return kinds[0] if kinds else None

    def canonical(self, kind: str, word: str) -> str:
        """The canonical label of a word of a kind: soda -> can, cube -> block, grey -> gray."""
        self._check_kind(kind)
        w = " ".join(word.lower().split())
        if w in self.entries[kind]:
            return w
        if kind == "binary" and w.replace(" ", "_") in self.entries[kind]:
            return w.replace(" ", "_")
        hit = self.surface[kind].get(w) or self.plurals.get(kind, {}).get(w)
        if hit is None:
            raise LanguageError(f"I don't know the {kind} word '{word}' (not in {self.source}).", word=word)
        return hit

    def label_weights(self, kind: str, word: str) -> dict[str, float]:
        """Catalogue labels a word covers with weights: fruit -> {apple: 1, banana: 1, ...}."""
        return dict(self.entries[kind][self.canonical(kind, word)].covers)

    def is_container(self, name: str | None) -> bool:
        """True when a canonical name is one of the containers ("put it to the box" = into it)."""
        return name is not None and name in self.lists["receptacles"]

    def vocabulary(self) -> set[str]:
        """Every single word the robot knows (for speech grammars and the unknown-word check)."""
        words: set[str] = set()
        for kind in KINDS:
            for table in (self.surface[kind], self.plurals.get(kind, {})):
                for phrase in table:
                    words.update(phrase.split())
        for value in self.lists.values():
            for phrase in _flatten(value):
                words.update(w for w in phrase.split() if w != "{task}")
        for phrase in self.group_phrases():
            words.update(phrase.split())
        words.update(GROUP_ORDER)
        return {w.replace("{task}", "").strip() for w in words if w.strip()} - {""}

    def reference_words(self) -> set[str]:
        """Words that can occur in an object reference (names, attributes, relations, pronouns)."""
        words: set[str] = set()
        for kind in KINDS:
            for table in (self.surface[kind], self.plurals.get(kind, {})):
                for phrase in table:
                    words.update(phrase.split())
        for phrase in self.group_phrases():
            words.update(phrase.split())
        for section in ("nameless", "determiners"):
            for phrase in self.list(section):
                words.update(phrase.split())
                words.add(plural(phrase))
        for section in ("anaphora", "quantifiers"):
            for phrase in _flatten(self.table(section)):
                words.update(phrase.split())
        return words

    def phrases(self, kind: str) -> dict[str, str]:
        """Surface phrase -> canonical label for one kind (plurals included)."""
        self._check_kind(kind)
        return {**self.surface[kind], **self.plurals.get(kind, {})}

    def group_phrases(self) -> dict[str, str]:
        """Post-head group wordings ("on the left", "nearest to you") -> group label."""
        return {p: e.canonical for e in self.entries["group"].values() for p in e.phrases}

    def list(self, section: str) -> list[str]:
        """An expanded phrase list section (fillers, ground, relative, cancel, ...)."""
        value = self.lists.get(section, []) if section in _OPTIONAL_KEYS else self.lists[section]
        if not isinstance(value, list):
            raise KeyError(section)
        return value

    def table(self, section: str) -> dict[str, list[str]]:
        """A mapping section (verbs, quantifiers, anaphora, destination, criterion)."""
        value = self.lists.get(section, {}) if section in _OPTIONAL_KEYS else self.lists[section]
        if not isinstance(value, dict):
            raise KeyError(section)
        return value

    def _check_kind(self, kind: str) -> None:
        if kind not in KINDS:
            raise ValueError(f"unknown lexicon kind {kind!r}; expected one of {KINDS}")


def _flatten(value: object) -> list[str]:
    if isinstance(value, dict):
        return [p for v in value.values() for p in _flatten(v)]
    if isinstance(value, list):
        return [p for v in value for p in _flatten(v)]
    return [str(value)]


def _check_strings(value: object, src: str, key: str) -> None:
    """Every key and word must be a string (YAML reads bare yes/no/on as booleans: quote them)."""
    if isinstance(value, dict):
        for k, v in value.items():
            if not isinstance(k, str):
                raise _fail(src, f"{key}.{k}", "not a string (quote yes/no/on/off in YAML)")
            _check_strings(v, src, f"{key}.{k}".lstrip("."))
    elif isinstance(value, list):
        for v in value:
            if not isinstance(v, (str, int, float)) or isinstance(v, bool):
                raise _fail(src, key, f"{v!r} is not a word (quote yes/no/on/off in YAML)")


def _fail(src: str, key: str, what: str) -> ConfigError:
    return ConfigError(f"{src}: key '{key}': {what}. Fix the lexicon file.")


def catalogue_labels() -> dict[str, tuple[str, ...]]:
    """The catalogue's labels per attribute kind (robot.catalogue is the source of truth)."""
    from robot import catalogue

    return {"name": tuple(catalogue.NAMES), "color": tuple(catalogue.COLORS),
            "shape": tuple(catalogue.SHAPES), "material": tuple(catalogue.MATERIALS)}


def parse_lexicon(data: dict, source: str, catalogue: dict[str, tuple[str, ...]] | None = None) -> Lexicon:
    """Validate a lexicon mapping (as read from YAML) and index its phrases.

    ``catalogue``: the labels the YAML's ``labels`` section must list exactly (robot.catalogue)."""
    if not isinstance(data, dict):
        raise _fail(source, "<top>", "expected a mapping")
    _check_strings(data, source, "")
    unknown = set(data) - _TOP_KEYS - _OPTIONAL_KEYS
    if unknown:
        known = ", ".join(sorted(_TOP_KEYS | _OPTIONAL_KEYS))
        raise _fail(source, sorted(unknown)[0], f"unknown key (known: {known})")
    missing = _TOP_KEYS - set(data)
    if missing:
        raise _fail(source, sorted(missing)[0], "missing section")
    labels = {k: tuple(str(x) for x in data["labels"].get(k, [])) for k in ATTRIBUTE_KINDS}
    for kind, expected in (catalogue or {}).items():
        if set(labels[kind]) != set(expected):
            diff = sorted(set(labels[kind]) ^ set(expected))
            raise _fail(source, f"labels.{kind}", f"differs from robot.catalogue in {diff}")
    entries: dict[str, dict[str, Entry]] = {k: {} for k in KINDS}
    for kind in ATTRIBUTE_KINDS + ("group",):
        for canon, spec in (data[kind] or {}).items():
            canon = str(canon)
            key = f"{kind}.{canon}"
            if not isinstance(spec, dict) or set(spec) - _ENTRY_KEYS:
                raise _fail(source, key, f"expected a mapping with keys {sorted(_ENTRY_KEYS)}")
            covers = {str(a): float(b) for a, b in (spec.get("covers") or {canon: 1.0}).items()}
            pool = labels[kind] if kind in labels else GROUP_ORDER
            for label in covers:
                if label not in pool:
                    raise _fail(source, key, f"covers '{label}', which is not a {kind} label")
            words = tuple(p for w in spec.get("words", []) for p in expand(str(w)))
            phrases = tuple(p for w in spec.get("phrases", []) for p in expand(str(w)))
            entries[kind][canon] = Entry(kind, canon, words, covers, phrases)
    for canon, pats in (data["binary"] or {}).items():
        if canon not in BINARY_ORDER:
            raise _fail(source, f"binary.{canon}", f"not a binary relation (expected {BINARY_ORDER})")
        entries["binary"][canon] = Entry("binary", canon, tuple(p for w in pats for p in expand(str(w))),
                                         {canon: 1.0})
    for kind in ATTRIBUTE_KINDS:
        for label in labels[kind]:
            if label not in entries[kind]:
                raise _fail(source, f"{kind}.{label}", "catalogue label has no entry")
    if set(entries["group"]) != set(GROUP_ORDER):
        raise _fail(source, "group", f"must define exactly {GROUP_ORDER}")
    if "container" not in entries["name"]:
        raise _fail(source, "name.container", "the container hypernym is required")

    lists: dict[str, object] = {}
    for key in sorted((_TOP_KEYS | (_OPTIONAL_KEYS & set(data))) - {"labels", *KINDS}):
        value = data[key]
        if isinstance(value, dict):
            lists[key] = {str(k): [p for w in (v or []) for p in expand(str(w))] for k, v in value.items()}
        elif isinstance(value, list):
            lists[key] = [p for w in value for p in expand(str(w))]
        else:
            raise _fail(source, key, "expected a list or a mapping of lists")

    lex = Lexicon(source, labels, entries, lists)
    for kind in KINDS:
        surf: dict[str, str] = {}
        plur: dict[str, str] = {}
        for entry in entries[kind].values():
            for word in entry.words:
                surf.setdefault(word, entry.canonical)
                if kind == "name" and " of " not in word:
                    head, _, last = word.rpartition(" ")
                    plur.setdefault((head + " " + plural(last)).strip(), entry.canonical)
            if kind != "binary":
                surf.setdefault(entry.canonical, entry.canonical)
        lex.surface[kind] = surf
        lex.plurals[kind] = {p: c for p, c in plur.items() if p not in surf}
    return lex


@functools.lru_cache(maxsize=8)
def _load_path(path: str) -> Lexicon:
    from robot.yamlio import read_yaml_file

    p = Path(path)
    if not p.is_file():
        raise ConfigError(f"lexicon file {p} not found: set language.lexicon in config.yaml")
    data = read_yaml_file(p, ConfigError, "lexicon file", strict_bools=False)   # size, UTF-8, depth, alias limits
    return parse_lexicon(data, str(p), catalogue_labels())


def load_lexicon(config=None) -> Lexicon:
    """The lexicon named by ``config.language.lexicon`` (repository config when None), cached per path."""
    if config is None:
        from robot.config import load_config

        config = load_config()
    return _load_path(str(config.resolve(config.language.lexicon)))


@functools.lru_cache(maxsize=8)
def _raw_data(path: str) -> dict:
    from robot.yamlio import read_yaml_file

    return read_yaml_file(Path(path), ConfigError, "lexicon file", strict_bools=False)


def extended_lexicon(config, words) -> Lexicon:
    """The configured lexicon with a user's taught words (assistant.language.user_words) added."""
    if not words.labels and not words.synonyms:
        return load_lexicon(config)
    path = str(config.resolve(config.language.lexicon))
    catalogue = {k: tuple(v) + tuple(w for w, t in words.labels.items() if t.kind == k)
                 for k, v in catalogue_labels().items()}
    return parse_lexicon(words.extend(_raw_data(path)), f"{path} + {words.path}", catalogue)
