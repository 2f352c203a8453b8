"""The action frame a sentence parses to (paper §4.4: the verb picks a skill, the references its arguments).

``parse(text)`` (parser.py) returns a Command. Kinds:
  pick | put | move        action verbs; target is what to pick/put/move (None: the held object)
  locate                   "find / select / where is the red cup": ground the target, move nothing
  task                     an unknown leading verb ("sort the blocks by shape"): task word + quantified target
  teach_end | cancel       teaching closers ("now you achieve the sort action", "forget it")
  query_task               "what does sort mean?"
  answer                   a bare reference answering a clarification ("the one on the left")
  affirm | deny            "yes" / "no" (confirming what the robot heard)
  unknown                  nothing recognisable (no content word either)
"""
from __future__ import annotations

from dataclasses import asdict, dataclass, field

from assistant.language.chain import ReferenceChain

COMMAND_KINDS = ("pick", "put", "move", "locate", "task", "teach_end", "cancel", "query_task", "answer",
                 "affirm", "deny", "unknown")
DESTINATION_RELATIONS = ("on", "in", "ground")


@dataclass
class Reference:
    """A parsed noun phrase: its annotation and Alg. 3 chain, or a pronoun."""

    text: str                          # the words of the phrase as said (normalised)
    annotation: str                    # "cup(right(leftmost(block)))"; "it" / "them" for anaphora
    chain: ReferenceChain | None       # None for pure anaphora
    plural: bool = False               # "the green blocks", "them"
    anaphora: bool = False             # "it", "that one", "them"
    quantifier: str | None = None      # "all" | "each" | "both" | None
    count: int | None = None           # how many: "the two red blocks", "both cups", "three blocks"
    definite: bool = True              # False: "a big red block" (any that fits, no question)
    viewpoint: str | None = None       # "speaker": a direction was said in the speaker's frame ("my left")


@dataclass
class Destination:
    """Where to put something: on top of X, into container X, or on the ground (maybe relative to X)."""

    relation: str                      # "on" | "in" | "ground"
    spatial: str | None = None         # ground only: left | right | in_front_of | behind | None
    landmark: Reference | None = None  # X (None for plain "put it down" / "on the floor")
    region: str | None = None          # ground without landmark: "on the left" -> "leftmost" (workspace side)


@dataclass
class Command:
    """The action frame of one utterance."""

    kind: str                          # one of COMMAND_KINDS
    verb: str                          # verb lemma as said ("grab", "put down", "sort"); "" if none
    target: Reference | None = None
    destination: Destination | None = None
    task: str | None = None            # task word for task / teach_end / query_task
    criterion: str | None = None       # "by shape" -> "shape" (an attribute kind)
    text: str = ""                     # the utterance as given
    references: list[Reference] = field(default_factory=list)   # every reference, target first
    corrections: list = field(default_factory=list)   # spelling.Correction: "blok" read as "block"

    def to_dict(self) -> dict:
        """Plain data (JSON-ready) of the whole frame, chains included."""
        return asdict(self)

    def summary(self) -> str:
        """A compact canonical form for comparing frames (speech vs typed text, paraphrases)."""
        bits = [self.kind]
        if self.task:
            bits.append(f"task={self.task}")
        if self.criterion:
            bits.append(f"by={self.criterion}")
        if self.target is not None:
            t = self.target
            bits.append(f"target={t.annotation}{'[pl]' if t.plural else ''}")   # "all the X" = "the X"
        if self.destination is not None:
            d = self.destination
            where = d.relation + (f":{d.spatial}" if d.spatial else "") + (f":{d.region}" if d.region else "")
            bits.append(f"dest={where}" + (f"({d.landmark.annotation})" if d.landmark else ""))
        return " ".join(bits)
