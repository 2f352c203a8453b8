"""Domain grammar over the token sequence: noun phrases (object references) and destinations.

A deterministic recursive grammar, not a reading of spaCy's dependency tree (which attaches
"to the brown box" under "right" and tags "leftmost" as a noun, NOTES.md):

  reference   := [quantifier] ( anaphora | [det] premod* [head] post* )
  premod      := colour | shape | material | group word ("leftmost", "left", "biggest") [and]
  head        := object name ("block", "soda can", "fruit") | nameless ("object", "thing", "one")
  post        := [and] [relative marker] ( binary phrase reference   "to the right of the block"
                                         | group phrase              "on the left", "nearest to you"
                                         | premod* [head] )          "that is red"
  destination := [down|back] ( [on|to|in] ground [rel] (binary reference | group phrase | near reference)?
                             | binary reference | group phrase | near reference
                             | on reference | in reference | to reference (in if a container, else on) )

A word that could be a name or a modifier ("orange", "bowl") is the head unless another
modifier or head follows it. Landmarks take their own post-modifiers (closest attachment).
"""
from __future__ import annotations

from assistant.language.annotation import Annotation
from assistant.language.chain import build_chain
from assistant.language.command import Destination, Reference
from assistant.language.lexicon import Lexicon, plural
from assistant.language.modifiers import Modifiers
from assistant.language.phrase import NounPhrase
from assistant.language.viewpoint import ROBOT_WORDS, has_speaker, to_speaker_frame
from assistant.language.tokens import match
from assistant.language.errors import LanguageError

_DEMONSTRATIVES = {"that", "this", "these", "those"}
_PARTICLES = {"down", "back", "up"}
_SIDE_GROUP = {"left": "leftmost", "right": "rightmost", "in_front_of": "foremost", "behind": "backmost"}
_INDEFINITE = {"a", "an", "any", "some"}
MAX_DEPTH = 8            # nested references ("the block left of the block left of ...") the grammar follows


class Grammar:
    """Phrase tables from one lexicon and the recursive-descent rules over a word list."""

    def __init__(self, lexicon: Lexicon) -> None:
        self.lex = lexicon
        self.names = lexicon.phrases("name")
        self.plural_names = set(lexicon.plurals["name"])
        self.modifiers: dict[str, tuple[str, str]] = {}
        for kind in ("group", "material", "shape", "color"):       # later kinds win a tie
            for phrase, canon in lexicon.phrases(kind).items():
                self.modifiers[phrase] = (kind, canon)
        self.group_phrases = lexicon.group_phrases()
        self.binary = {p: e.canonical for e in lexicon.entries["binary"].values() for p in e.words}
        self.nameless = {w: False for w in lexicon.list("nameless")}
        self.nameless.update({plural(w): True for w in lexicon.list("nameless")})
        ana = lexicon.table("anaphora")
        self.anaphora = {**{p: "it" for p in ana["singular"]}, **{p: "them" for p in ana["plural"]}}
        self.determiners = set(lexicon.list("determiners"))
        self.quantifiers = {p: q for q, ps in lexicon.table("quantifiers").items() for p in ps}
        self.relative = set(lexicon.list("relative"))
        self.ground = set(lexicon.list("ground"))
        dest = lexicon.table("destination")
        self.dest = {p: rel for rel, ps in dest.items() for p in ps}
        self.ext = Modifiers(lexicon, self)
        self.place_free: int | None = None   # set by the parser: the target starting here leaves places alone
        self.speaker_frame = False           # set by the parser: "from my side, ..." (every direction the speaker's)
        self._depth = 0                      # nesting of reference() calls (MAX_DEPTH)
        for phrase, key in self.ext.properties.items():   # "flat" is a form, not the rectangle shape
            self.modifiers.pop(phrase, None)
        for group, phrases in lexicon.table("group_more").items():   # "the top block", "at the bottom"
            for phrase in phrases:
                (self.group_phrases if " " in phrase else self.modifiers).setdefault(
                    phrase, group if " " in phrase else ("group", group))
        self.nameless.update({w: False for w in lexicon.list("nameless_more")})
        self.relative_more = set(lexicon.list("relative_more"))
        self.numbers = {p: int(k) for k, ps in lexicon.table("numbers").items() for p in ps}

    # -- noun phrases ------------------------------------------------------------------------
    def starts_np_core(self, w: list[str], i: int) -> bool:
        """True when a modifier or a head starts at w[i]."""
        return i < len(w) and bool(match(w, i, self.modifiers) or match(w, i, self.names)
                                   or match(w, i, self.nameless) or match(w, i, self.ext.ordinals)
                                   or match(w, i, self.ext.properties) or w[i] in self.ext.middle)

    def _starts_post(self, w: list[str], i: int) -> bool:
        return i < len(w) and bool(match(w, i, self.relative) or match(w, i, self.binary)
                                   or match(w, i, self.group_phrases))

    def reference(self, w: list[str], i: int, end: int) -> NounPhrase | None:
        """The longest noun phrase starting at w[i] and ending by ``end`` (None: no reference).

        Landmarks nest at most MAX_DEPTH deep; deeper is a LanguageError (never a RecursionError)."""
        if self._depth >= MAX_DEPTH:
            raise LanguageError(f"That description nests more than {MAX_DEPTH} objects inside each other; "
                                "please describe the object with fewer landmarks.", kind="too_deep")
        self._depth += 1
        try:
            return self._reference(w, i, end)
        finally:
            self._depth -= 1

    def _count(self, quantifier: str) -> int | None:
        """How many a quantifier asks for: "both" 2, "two" 2 (the numbers section), "all" None."""
        return 2 if quantifier == "both" else self.numbers.get(quantifier)

    def _reference(self, w: list[str], i: int, end: int) -> NounPhrase | None:
        w = w[:end]
        np = NounPhrase(start=i)
        hit = match(w, i, self.quantifiers)
        if hit:
            np.quantifier = hit[1]
            np.count = self._count(hit[1])
            np.definite = hit[0].startswith(("the ", "both")) or np.count is None
            i += hit[2]
        if i < len(w) and w[i] in self.numbers and self.numbers[w[i]] > 1 and self.starts_np_core(w, i + 1):
            np.count = self.numbers[w[i]]                   # "all four blocks", "five blocks"
            np.definite = np.quantifier is not None or (i > 0 and w[i - 1] == "the")
            np.quantifier = np.quantifier or str(np.count)
            i += 1
        hit = match(w, i, self.anaphora)
        if hit:
            phrase, kind, n = hit
            j = i + n
            if phrase in _DEMONSTRATIVES and self.starts_np_core(w, j):
                i = j                                           # "that block": a determiner
            elif phrase.endswith(" one") and phrase.split()[0] in _DEMONSTRATIVES and self._starts_post(w, j):
                i = j - 1                                       # "that one on the left": det + "one"
            elif phrase.endswith(" ones") and self._starts_post(w, j):
                i = j - 1
            else:
                np.anaphora, np.plural, np.end = kind, kind == "them", j
                return np
        if i < len(w) and w[i] in self.determiners:
            np.definite = w[i] not in _INDEFINITE
            i += 1
            hit = match(w, i, self.quantifiers)           # "the two red blocks"
            if hit and self._count(hit[1]) and np.quantifier is None:
                np.quantifier, np.count = hit[1], self._count(hit[1])
                i += hit[2]
            elif i < len(w) and w[i] in self.numbers and self.numbers[w[i]] > 1 and np.quantifier is None \
                    and self.starts_np_core(w, i + 1):    # "the five blocks", "the 6 cups"
                np.count = self.numbers[w[i]]
                np.quantifier = str(np.count)
                i += 1
        if i < len(w) and w[i] == "one" and match(w, i + 1, self.names):
            i += 1                                              # "one block": a number
        i = self._core(w, i, np)
        if i is None:
            return None
        i = self._partitive(w, i, np)
        i = self._posts(w, i, np)
        np.end = i
        if np.quantifier:
            np.plural = True
        return np

    def _core(self, w: list[str], i: int, np: NounPhrase) -> int | None:
        """premod* [head]; None when neither a modifier nor a head is there."""
        seen = False
        while i < len(w):
            if w[i] in ("and", "or", "nor") and seen and self.starts_np_core(w, i + 1):
                i += 1
                continue
            ext = self.ext.premod(w, i, np)
            if ext is not None:
                seen = True
                i = ext
                if np.head is not None or (np.plural and np.layouts and not self.starts_np_core(w, i)):
                    return i                                # "the back row (of blocks)" is the head
                if np.layouts and np.quantifier is None:
                    np.plural = False                       # "the front row block": a modifier
                continue
            mod = match(w, i, self.modifiers)
            name = match(w, i, self.names)
            nameless = match(w, i, self.nameless)
            mlen = mod[2] if mod else 0
            nlen = max(name[2] if name else 0, nameless[2] if nameless else 0)
            if nlen and nlen >= mlen and not (nlen == mlen and self._head_follows(w, i + nlen)):
                if name and name[2] == nlen:
                    np.head = name[1]
                    np.plural = np.plural or name[0] in self.plural_names
                else:
                    np.plural = np.plural or self.nameless[nameless[0]]
                return i + nlen
            if not mod:
                break
            kind, canon = mod[1]
            {"color": np.colors, "shape": np.shapes, "material": np.materials, "group": np.groups}[kind].append(canon)
            seen = True
            i += mlen
        return i if (seen or np.quantifier) else None

    def _head_follows(self, w: list[str], i: int) -> bool:
        """True when modifiers at w[i:] end in a head: "orange [block]" vs "orange [closest to you]"."""
        if not self.starts_np_core(w, i):
            return False
        probe = NounPhrase(start=i)
        end = self._core(w, i, probe)
        return end is not None and (probe.head is not None or bool(match(w, end - 1, self.nameless)))

    def _partitive(self, w: list[str], i: int, np: NounPhrase) -> int:
        """"the leftmost (one) of the red blocks", "the middle one of the three cups", "the second
        block of the four at the front": the rank words apply to the inner phrase's set."""
        if not (np.groups or np.middle or np.ordinal is not None):
            return i
        inner = self.partitive_set(w, i, np, set_only=np.head is not None)
        return i if inner is None else self.merge_set(np, inner)

    def partitive_set(self, w: list[str], i: int, np: NounPhrase, set_only: bool = True) -> NounPhrase | None:
        """The set "of the three at the back" names for a rank word at w[i] ("of"), or None
        (``set_only``: a singular inner phrase is no set; "the leftmost one of the red block" passes)."""
        if not (i < len(w) and w[i] == "of"):
            return None
        inner = self.reference(w, i + 1, len(w))
        if inner is None or inner.anaphora or inner.relation and np.relation \
                or np.head is not None and inner.head not in (None, np.head) \
                or set_only and not (inner.plural or inner.count):
            return None
        return inner

    @staticmethod
    def merge_set(np: NounPhrase, inner: NounPhrase) -> int:
        """np ranks among ``inner``'s set: its description joins np's; the index after it."""
        np.head = np.head or inner.head
        if inner.count and inner.groups:               # "of the three at the back": the three backmost
            np.firsts += [(inner.count, g) for g in inner.groups]
            inner.groups = []
        for attr in ("colors", "shapes", "materials", "groups", "layouts", "support", "props", "negations",
                     "speaker_groups", "firsts"):
            getattr(np, attr).extend(getattr(inner, attr))
        if inner.relation is not None:
            np.relation, np.landmark, np.landmark2 = inner.relation, inner.landmark, inner.landmark2
            np.relation_negated = inner.relation_negated
        np.plural = False
        return inner.end

    def _posts(self, w: list[str], i: int, np: NounPhrase) -> int:
        """Post-modifiers: relative clauses, binary relations with landmarks, group phrases."""
        while i < len(w):
            j = i + 1 if w[i] == "and" and i + 1 < len(w) else i
            if w[j:j + 2] in (["the", "one"], ["the", "ones"]) and j + 2 < len(w) and j > np.start \
                    and not np.anaphora:
                j += 2                                     # "the last block of the back row, the one on your right"
            rel = match(w, j, self.relative)
            if not rel and np.head is None and not np.colors:
                rel = match(w, j, self.relative_more)      # "whatever is between ..."
            if rel:
                j += rel[2]
            got = self._post(w, j, np, predicate=bool(rel))
            if got is None:
                break
            i = got
        return i

    def _post(self, w: list[str], i: int, np: NounPhrase, predicate: bool) -> int | None:
        if i >= len(w):
            return None
        if predicate and w[i] in self.determiners:     # "that is the furthest to the right"
            group = match(w, i + 1, self.group_phrases)
            if group and not (i + 1 + group[2] < len(w) and w[i + 1 + group[2]] == "of"):
                np.groups.append(group[1])
                return i + 1 + group[2]
        ext = self.ext.post(w, i, np, predicate)
        if ext is not None:
            return ext
        return self.binary_post(w, i, np, predicate)

    def binary_post(self, w: list[str], i: int, np: NounPhrase, predicate: bool = False) -> int | None:
        """The paper's post-modifiers: binary relation + landmark, group phrase, attributes."""
        if i >= len(w):
            return None
        if w[i] == "right" and match(w, i + 1, self.binary) and not match(w, i, self.binary):
            i += 1                                      # "right behind the cup": an intensifier
        binary = match(w, i, self.binary)
        if binary:                                      # "on the left side of the table": a region
            j = i + binary[2] + (1 if i + binary[2] < len(w) and w[i + binary[2]] in self.determiners else 0)
            ground = match(w, j, self.ground)
            if ground:
                np.groups.append(_SIDE_GROUP[binary[1]])
                return j + ground[2]
        if binary and np.relation is None:
            landmark = self.reference(w, i + binary[2], len(w))
            if landmark is not None:
                np.relation, np.landmark = binary[1], landmark
                return landmark.end
        group = match(w, i, self.group_phrases)
        if group and not (i + group[2] < len(w) and w[i + group[2]] == "of"):
            np.groups.append(group[1])
            if ROBOT_WORDS & set(group[0].split()):
                np.robot_said.append(group[1])           # "nearest you": the robot's side whatever the frame
            return i + group[2]
        if predicate:                                   # "that is red", "which is the biggest one"
            j = i + 1 if w[i] in self.determiners else i
            sub = NounPhrase(start=j)
            k = self._core(w, j, sub)
            if k is not None and (sub.head is None or np.head in (None, sub.head)):
                np.head = np.head or sub.head
                np.colors += sub.colors
                np.shapes += sub.shapes
                np.materials += sub.materials
                np.groups += sub.groups
                np.props += sub.props                   # "that is flat", "that is wobbly"
                return k
        return None

    def bare_group(self, w: list[str]) -> NounPhrase | None:
        """A lone group phrase as a clarification answer: "on the left" -> leftmost(object)."""
        group = match(w, 0, self.group_phrases)
        if group and group[2] == len(w):
            return NounPhrase(start=0, end=len(w), groups=[group[1]])
        return None

    def to_reference(self, w: list[str], np: NounPhrase) -> Reference:
        """A Reference (annotation + Alg. 3 chain) from a parsed noun phrase."""
        text = " ".join(w[np.start:np.end])
        if np.anaphora:
            return Reference(text, np.anaphora, None, plural=np.plural, anaphora=True, quantifier=np.quantifier)
        if self.speaker_frame:
            to_speaker_frame(np)
        ann = Annotation(tuple(np.parts()))
        return Reference(text, str(ann), build_chain(ann), plural=np.plural or bool(np.count and np.count > 1),
                         quantifier=np.quantifier, count=np.count, definite=np.definite,
                         viewpoint="speaker" if has_speaker(np) else None)

    def full_reference(self, w: list[str], i: int, end: int) -> NounPhrase | None:
        """A noun phrase covering exactly w[i:end], or None."""
        if i >= end:
            return None
        np = self.reference(w, i, end)
        return np if np is not None and np.end == end else None

    # -- destinations ------------------------------------------------------------------------
    def destination(self, w: list[str], i: int, end: int):
        """Parse w[i:end] as a destination: (Destination | None, particles) or None when it is not one."""
        particles: list[str] = []
        while i < end and w[i] in _PARTICLES:
            particles.append(w[i])
            i += 1
        if i == end:
            return (Destination("ground") if "down" in particles else None), particles
        dest = self._place(w, i, end)
        return (dest, particles) if dest is not None else None

    def _place(self, w: list[str], i: int, end: int) -> Destination | None:
        ground = self._ground(w, i, end)
        if ground is not None:
            j = ground
            if j == end:
                return Destination("ground")
            rel = match(w[:end], j, self.relative)
            if rel:
                j += rel[2]
            return self._relative_place(w, j, end)
        spatial = self._relative_place(w, i, end)
        if spatial is not None:
            return spatial
        prep = match(w[:end], i, self.dest)
        if prep and prep[1] in ("on", "in", "to"):
            np = self.full_reference(w, i + prep[2], end)
            if np is None:
                return None
            ref = self.to_reference(w, np)
            relation = prep[1]
            if relation == "to":
                relation = "in" if self.lex.is_container(np.head) else "on"
            return Destination(relation, None, ref)
        return None

    def _relative_place(self, w: list[str], i: int, end: int) -> Destination | None:
        """Ground places: binary phrase + landmark, group phrase (region), near + landmark."""
        if i < end and w[i] == "right" and match(w[:end], i + 1, self.binary) and not match(w[:end], i, self.binary):
            i += 1                                      # "right in front of the cup"
        binary = match(w[:end], i, self.binary)
        if binary and self._ground(w, i + binary[2], end) == end:      # "on the left side of the table"
            return Destination("ground", None, None, region=_SIDE_GROUP[binary[1]])
        if binary:
            np = self.full_reference(w, i + binary[2], end)
            if np is not None:
                return Destination("ground", binary[1], self.to_reference(w, np))
        group = match(w[:end], i, self.group_phrases)
        if group and i + group[2] == end:
            return Destination("ground", None, None, region=group[1])
        near = match(w[:end], i, self.dest)
        if near and near[1] == "near":
            np = self.full_reference(w, i + near[2], end)
            if np is not None:
                return Destination("ground", None, self.to_reference(w, np))
        return None

    def _ground(self, w: list[str], i: int, end: int) -> int | None:
        """End of "[on|onto|to|in] [the] ground/floor/table" at w[i], or None."""
        prep = match(w[:end], i, self.dest)
        j = i + prep[2] if prep and prep[1] in ("on", "in", "to") else i
        if j < end and w[j] in self.determiners:
            j += 1
        hit = match(w[:end], j, self.ground)
        return j + hit[2] if hit else None
