"""The wider referring language: ordinals, middle, negation, layout, viewpoint, support, more relations.

``Modifiers`` holds the phrase tables of the lexicon's optional sections and parses, at one
position of a word list, a pre-modifier (before the head: "second", "middle", "non red",
"other", "flat", "empty", "back row") or a post-modifier (after it: "from the left", "third
from the right", "in the middle", "in the back row", "on my left", "that is not red", "except
the blue one", "on the floor", "between the cup and the bowl", "next to the mug", "bigger than
the cup", "with the red block in it"). Each sets fields of the NounPhrase; the annotation
(annotation.py) and Alg. 3's chain (chain.py) carry them to grounding as soft factors.
"""
from __future__ import annotations

from typing import Protocol

from assistant.language.lexicon import Lexicon
from assistant.language.phrase import NounPhrase
from assistant.language.tokens import match
from perception.layout import SIDE_OF_GROUP, LayoutRef

LANDMARK_RELATIONS = ("on", "under", "in", "contains", "near", "far", "closest", "farthest", "bigger", "smaller",
                      "taller", "shorter", "wider", "narrower", "between")
_PREPS = {"in", "of", "from", "on", "at", "within", "along", "across", "inside", "down", "up", "through"}
_SURFACE_NOUNS = {"floor", "ground", "table"}     # "the floor block": standing on the surface
_SUPPORT_PREMODS = {"loose": "loose", "free": "loose", "stacked": "in_stack"}   # before the head ("the stacked blocks")
BARE_SIDES = {"front": "front", "back": "back", "rear": "back", "left": "left", "right": "right"}  # "the middle of the front"
PLACE_RELATIONS = ("on", "in", "near", "under")   # worded like destinations ("put it on / in / next to X")
_HAVE_NOT = {"have", "without", "no", "contain", "hold"}   # a negation ending so: what is not in it
_IT = {"in it", "inside it", "inside", "in there", "on it", "on top", "on top of it", "in them", "on them"}


def _table(lex: Lexicon, section: str) -> dict[str, str]:
    return {p: key for key, phrases in lex.table(section).items() for p in phrases}


class Grammar(Protocol):
    """What the modifier steps use of the grammar (assistant/language/rules.py's ``Grammar``, which owns
    a ``Modifiers``): its phrase tables and the steps they recurse into. A protocol, so this module
    does not import the grammar that imports it."""

    lex: Lexicon
    modifiers: dict[str, tuple[str, str]]
    group_phrases: dict
    binary: dict[str, str]
    nameless: dict[str, bool]
    determiners: set[str]
    numbers: dict[str, int]
    place_free: int | None

    def reference(self, w: list[str], i: int, end: int) -> NounPhrase | None: ...

    def binary_post(self, w: list[str], i: int, np: NounPhrase, predicate: bool = False) -> int | None: ...

    def _core(self, w: list[str], i: int, np: NounPhrase) -> int | None: ...

    def starts_np_core(self, w: list[str], i: int) -> bool: ...

    def partitive_set(self, w: list[str], i: int, np: NounPhrase, set_only: bool = True) -> NounPhrase | None: ...

    def merge_set(self, np: NounPhrase, inner: NounPhrase) -> int: ...


class Modifiers:
    """Phrase tables of the wider language and the parse steps that use them."""

    def __init__(self, lexicon: Lexicon, grammar: Grammar) -> None:
        self.g = grammar
        self.ordinals = {p: int(k) for p, k in _table(lexicon, "ordinals").items()}
        self.ordinal_from = _table(lexicon, "ordinal_from")
        self.middle = set(lexicon.list("middle"))
        neg = lexicon.table("negation")
        self.neg_prefix = set(neg.get("prefix", []))
        self.neg_predicate = set(neg.get("predicate", []))
        self.neg_except = set(neg.get("except", []))
        self.other = set(lexicon.list("other"))
        self.layout = _table(lexicon, "layout")
        self.layout_side = _table(lexicon, "layout_side")
        self.layout_post = _table(lexicon, "layout_post")
        self.speaker = _table(lexicon, "speaker")
        self.robot_frame = set(lexicon.list("robot_frame"))
        self.robot_groups = _table(lexicon, "robot_groups")
        self.corners = _table(lexicon, "corners")
        self.layout_end = _table(lexicon, "layout_end")
        self.properties = _table(lexicon, "properties")
        self.relations = _table(lexicon, "relations")
        self.support = _table(lexicon, "support")

    # -- before the head ---------------------------------------------------------------------
    def premod(self, w: list[str], i: int, np: NounPhrase) -> int | None:
        """Parse one pre-modifier at w[i]; the index after it, or None."""
        lay = self._layout(w, i, np, bare=True)
        if lay is not None:
            return lay
        hit = match(w, i, self.ordinals)
        if hit and np.ordinal is None:
            np.ordinal, np.ordinal_at = hit[1], len(np.groups)
            return i + hit[2]
        hit = match(w, i, self.middle)
        if hit and " " not in hit[0]:
            np.middle = True
            return i + hit[2]
        if w[i] in self.neg_prefix and i + 1 < len(w):
            mod = match(w, i + 1, self.g.modifiers)
            if mod and mod[1][0] in ("color", "shape", "material"):
                np.negations.append(((mod[1][0], mod[1][1]),))
                return i + 1 + mod[2]
        hit = match(w, i, self.other)
        if hit and " " not in hit[0] and hit[0] != "else":
            np.other = True
            return i + hit[2]
        hit = match(w, i, self.properties)
        if hit:
            np.props.append(hit[1])
            return i + hit[2]
        hit = match(w, i, self.support)
        if hit and hit[1] in ("empty", "full") and " " not in hit[0]:
            np.support.append(hit[1])
            return i + hit[2]
        if w[i] in _SUPPORT_PREMODS:
            np.support.append(_SUPPORT_PREMODS[w[i]])
            return i + 1
        if w[i] in _SURFACE_NOUNS and np.head is None and self.g.starts_np_core(w, i + 1):
            np.support.append("on_surface")
            return i + 1
        return None

    # -- after the head ----------------------------------------------------------------------
    def post(self, w: list[str], i: int, np: NounPhrase, predicate: bool) -> int | None:
        """Parse one post-modifier at w[i]; the index after it, or None."""
        if w[i] == "right" and i + 1 < len(w) and (match(w, i + 1, self.robot_groups) or match(w, i + 1, self.speaker)
                                                   or match(w, i + 1, self.g.group_phrases)
                                                   or match(w, i + 1, self.middle)):
            i += 1                                             # "right in front of the robot": an intensifier
        lay_after = match(w, i, self.g.group_phrases)
        if lay_after and i + lay_after[2] < len(w) and w[i + lay_after[2]] == "of":
            probe = self._layout(w, i + lay_after[2], np, bare=False)   # "at the bottom of the tall stack"
            if probe is not None:
                np.groups.append(lay_after[1])
                return probe
        for table, kind in ((self.speaker, "speaker"), (self.robot_groups, "robot")):
            hit = match(w, i, table, max_len=9)
            if hit and not (i + hit[2] < len(w) and w[i + hit[2]] == "of"):
                if kind == "speaker":
                    np.speaker_groups.append(hit[1])
                else:
                    np.groups.append(hit[1])
                    np.robot_said.append(hit[1])
                return i + hit[2]
        hit = match(w, i, self.robot_frame, max_len=9)
        if hit:
            return i + hit[2]
        hit = match(w, i, self.layout_end, max_len=7)
        if hit:                                                 # "at the far end of the column"
            lay = self._layout(w, i + hit[2] - 1, np, bare=False)
            if lay is not None:
                if hit[1] != "any" and hit[1] not in np.groups:
                    np.groups.append(hit[1])
                return lay
        hit = match(w, i, self.corners, max_len=7)
        if hit and not (i + hit[2] < len(w) and w[i + hit[2]] == "of"):
            np.groups += [g for g in hit[1].split() if g not in np.groups]   # "in the back left corner"
            return i + hit[2]
        hit = match(w, i, self.ordinal_from)
        if hit and np.ordinal is not None and np.ordinal_from is None:
            np.ordinal_from = hit[1]
            return i + hit[2]
        if hit and np.ordinal is None and hit[0].startswith("from the ") and hit[1] not in np.groups \
                and not (i + hit[2] < len(w) and (w[i + hit[2]] == "of" or match(w, i + hit[2], self.layout))):
            np.groups.append(hit[1])                           # "the green block from the front"
            return i + hit[2]
        hit = match(w, i, self.ordinals)
        if hit and np.ordinal is None:
            frm = match(w, i + hit[2], self.ordinal_from)
            if frm:
                np.ordinal, np.ordinal_from = hit[1], frm[1]
                return i + hit[2] + frm[2]
        placing = self.g.place_free is not None and np.start == self.g.place_free and not predicate
        hit = match(w, i, self.support, max_len=8)
        if hit and not (i + hit[2] < len(w) and w[i + hit[2]] == "of") and not (placing and hit[1] == "on_surface"):
            np.support.append(hit[1])
            return i + hit[2]
        got = self._layout(w, i, np, bare=False)
        if got is not None:
            return got
        got = self._middle_post(w, i, np)
        if got is not None:
            return got
        got = self._negation(w, i, np)
        if got is not None:
            return got
        return self.relation(w, i, np, skip=PLACE_RELATIONS if placing else ())

    def _middle_post(self, w: list[str], i: int, np: NounPhrase) -> int | None:
        hit = match(w, i, self.middle)
        if not hit or " " not in hit[0] and not (i > 0 and w[i - 1] in ("the", "is")) and hit[0] != "halfway":
            return None
        np.middle = True
        j = i + hit[2]
        if j < len(w) and w[j] == "of":                     # "in the middle of the back row"
            lay = self._layout(w, j, np, bare=False)
            if lay is not None:
                return lay
            inner = self.g.partitive_set(w, j, np)          # "in the centre of the three at the back"
            if inner is not None:
                return self.g.merge_set(np, inner)
            return self._middle_of_side(w, j + 1, np, j)
        return j

    def _middle_of_side(self, w: list[str], k: int, np: NounPhrase, j: int) -> int:
        """"in the middle of the front": the middle of the row at that side (of the group at the
        left or right), as "in the middle of the front row" says it; else the phrase ends at ``j``."""
        k += 1 if k < len(w) and w[k] in self.g.determiners else 0
        if k < len(w) and w[k] in BARE_SIDES and not match(w, k + 1, self.layout):
            side = BARE_SIDES[w[k]]
            np.layouts.append(LayoutRef("row" if side in ("front", "back") else "group", side))
            return k + 1
        return j

    def _layout(self, w: list[str], i: int, np: NounPhrase, bare: bool) -> int | None:
        """"[in|of] [the] [side|ordinal] row|column|group [of <reference>] [in front of you]"."""
        j = i
        if not bare:
            if j < len(w) and w[j] in _PREPS:
                j += 1
            else:
                return None
            if j < len(w) and w[j] in self.g.determiners:
                j += 1
        side: str | int | None = None
        hit = match(w, j, self.layout_side)
        if hit and match(w, j + hit[2], self.layout):
            side, j = hit[1], j + hit[2]
        else:
            hit = match(w, j, self.ordinals)
            if hit and match(w, j + hit[2], self.layout):
                side, j = hit[1], j + hit[2]
        kind = match(w, j, self.layout)
        if not kind:
            return None
        j += kind[2]
        if bare and side is None and not (j < len(w) and (w[j] == "of" or match(w, j, self.layout_post)
                                                          or self._side_phrase(w, j))):
            return None                                      # a lone "row" is no modifier
        if j < len(w) and w[j] == "of":                      # "the row of blocks", "the stack of three"
            inner = type(np)(start=j + 1)
            k = j + 1 + (1 if j + 1 < len(w) and w[j + 1] in self.g.determiners else 0)
            if k < len(w) and w[k] in self.g.numbers:
                k += 1
            end = self.g._core(w, k, inner) if k < len(w) else None
            if end is not None and (inner.head is not None or match(w, end - 1, self.g.nameless)):
                if bare:
                    np.head = inner.head
                    np.colors += inner.colors
                    np.shapes += inner.shapes
                    np.plural = True
                j = end
            elif k > j + 1 and k <= len(w) and w[k - 1] in self.g.numbers:
                j = k
        post = match(w, j, self.layout_post)
        speaker = robot_said = False
        if post and side is None:
            side, j = post[1], j + post[2]
            robot_said = bool({"you", "robot", "camera"} & set(post[0].split()))
        elif side is None and self._side_phrase(w, j):        # "the group on my left", "the row nearest you"
            side, speaker, n = self._side_phrase(w, j)
            robot_said = not speaker
            j += n
        if kind[1] == "row" and side in ("left", "right"):
            kind = (kind[0], "group", kind[2])
        np.layouts.append(LayoutRef(kind[1], side, speaker=speaker, robot_said=robot_said))
        if bare and np.head is None:
            np.plural = True
        return j

    def _side_phrase(self, w: list[str], j: int) -> tuple[str, bool, int] | None:
        """(side, said in the speaker's frame, words) of "on my left" / "nearest you" at w[j]."""
        for table, said_by_speaker in ((self.speaker, True), (self.robot_groups, False)):
            hit = match(w, j, table, max_len=9)
            if hit and hit[1] in SIDE_OF_GROUP:
                return SIDE_OF_GROUP[hit[1]], said_by_speaker, hit[2]
        return None

    def _negation(self, w: list[str], i: int, np: NounPhrase) -> int | None:
        hit = match(w, i, self.neg_except)
        if hit:
            sub = self.g.reference(w, i + hit[2], len(w))
            if sub is None or sub.anaphora:
                return None
            end = self.negate(sub, np)
            while end is not None and end < len(w) and w[end] == "and":     # "except the cup and the mug"
                more = self.g.reference(w, end + 1, len(w))
                if more is None or more.anaphora or more.relation is not None:
                    break
                got = self.negate(more, np)
                if got is None:
                    break
                end = got
            return end
        hit = match(w, i, self.neg_predicate)
        if not hit:
            return None
        j = i + hit[2]
        if j < len(w) and w[j] in self.g.determiners and not match(w, j, self.g.modifiers):
            j += 1
        if hit[0].split()[-1] in _HAVE_NOT:                  # "without a red block in it", "that has no cup"
            probe = type(np)(start=j)
            got = self._landmarks(w, j, "contains", probe)
            if got is not None and np.relation is None:
                np.relation, np.landmark, np.relation_negated = probe.relation, probe.landmark, True
                return got
        sup = match(w, j, self.support)
        if sup:
            np.support.append("not_" + sup[1])
            return j + sup[2]
        probe = type(np)(start=j)
        lay = self._layout(w, j, probe, bare=False)
        if lay is not None and probe.layouts:
            np.negations.append((("layout", probe.layouts[-1]),))   # "not in the left group"
            return lay
        grp = match(w, j, self.g.group_phrases) or match(w, j, self.robot_groups)
        if grp and not (j + grp[2] < len(w) and w[j + grp[2]] == "of"):
            np.negations.append((("group", grp[1]),))          # "not on the left", "not closest to you"
            return j + grp[2]
        spk = match(w, j, self.speaker)
        if spk:
            np.negations.append((("speaker", spk[1]),))
            return j + spk[2]
        probe = type(np)(start=j)
        got = self.relation(w, j, probe)
        if got is None:
            got = self.g.binary_post(w, j, probe)
        if got is not None and probe.relation is not None and np.relation is None:
            np.relation, np.landmark, np.landmark2 = probe.relation, probe.landmark, probe.landmark2
            np.relation_negated = True
            return got
        sub = type(np)(start=j)
        k = self.g._core(w, j, sub)
        if k is None:
            return None
        return k if self.negate(sub, np) is not None else None

    @staticmethod
    def negate(sub: NounPhrase, np: NounPhrase) -> int | None:
        """np excludes what ``sub`` describes: its attributes (and groups) as one negated conjunction."""
        parts = tuple([("color", c) for c in sub.colors] + [("shape", s) for s in sub.shapes]
                      + [("material", m) for m in sub.materials] + [("group", g) for g in sub.groups])
        if sub.head is not None and sub.head != np.head:
            parts += (("name", sub.head),)
        if sub.relation is not None and np.relation is None:
            np.relation, np.landmark, np.landmark2 = sub.relation, sub.landmark, sub.landmark2
            np.relation_negated = True
        elif parts:
            np.negations.append(parts)
        else:
            return None
        return sub.end

    def relation(self, w: list[str], i: int, np: NounPhrase, skip: tuple[str, ...] = ()) -> int | None:
        """A wider binary (or three-place) relation with its landmark(s) at w[i] (not those in ``skip``)."""
        if np.relation is not None:
            return None
        paper = match(w, i, self.g.binary) or match(w, i, self.g.group_phrases)
        for n in range(min(6, len(w) - i), 0, -1):
            if paper and n <= paper[2]:
                return None                              # "on the right", "in front of": the paper's phrases
            phrase = " ".join(w[i:i + n])
            rel = self.relations.get(phrase)
            if rel is None or rel in skip:
                continue
            got = self._landmarks(w, i + n, rel, np)
            if got is not None:
                return got
        return None

    def _landmarks(self, w: list[str], j: int, rel: str, np: NounPhrase) -> int | None:
        if rel == "between":
            first = self.g.reference(w, j, len(w))
            if first is None or first.anaphora:
                return None
            if first.end < len(w) and w[first.end] == "and":
                second = self.g.reference(w, first.end + 1, len(w))
                if second is None or second.anaphora:
                    return None
                np.relation, np.landmark, np.landmark2 = rel, first, second
                return second.end
            if first.plural or first.count == 2:            # "between the two boxes"
                one = type(np)(start=first.start, end=first.end, head=first.head, colors=list(first.colors),
                               shapes=list(first.shapes), materials=list(first.materials))
                two = type(np)(start=first.start, end=first.end, head=first.head, colors=list(first.colors),
                               shapes=list(first.shapes), materials=list(first.materials))
                np.relation, np.landmark, np.landmark2 = rel, one, two
                return first.end
            return None
        land = self.g.reference(w, j, len(w))
        if land is None or land.anaphora and rel != "contains":
            return None
        if not land.anaphora and land.head is None and not (land.colors or land.shapes or land.materials
                                                            or land.layouts):
            return None                                      # "on your far left" is a place, not a landmark
        end = land.end
        if rel == "contains":
            it = match(w, end, _IT)
            if it:
                end += it[2]
                if it[0].startswith("on"):
                    rel = "under"
        if rel == "on" and self.g.lex.is_container(land.head) and land.head not in ("cup", "mug", "jar"):
            rel = "in"
        np.relation, np.landmark = rel, land
        return end
