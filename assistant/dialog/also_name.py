""""Is the green block also a keystone?": a taught name whose chosen object fits it only weakly.

When a command's target is named with a taught name and the object grounding chose has that
name's likelihood in ``[grounding.min_cue_probability, ASK_BELOW)``, the robot asks instead of
acting. "yes" adds the object as one more exemplar and does the command; "no" records nothing
and leaves everything where it is; anything else drops the question and is read as usual.

Why that band (user_words.TaughtLabel.likelihood is ``prod_k (w_k bc_k + 1 - w_k) ** 2``):
* below ``min_cue_probability`` (0.1) grounding already refuses the word ("I see no keystone"):
  an object of another kind has ``bc_name`` near 0, so it scores below 0.3 ** 2 = 0.09;
* an object of the taught kind in another colour, when the exemplars agreed on their colour,
  keeps every kind but colour (``bc`` ~ 1) and colour counts half for a name: ``(0.5 bc + 0.5)
  ** 2`` lies between 0.25 and 0.5 for ``bc`` from 0 to 0.41: exactly the case worth asking about;
* from 0.5 up the object shares most of what the exemplars share: the "Yes" of "is this a
  keystone?" (teach_words.py), so it is acted on as before.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from assistant.dialog.expect import TurnOutcome
from assistant.dialog.naming import Layout
from assistant.language.command import Command, Reference
from assistant.language.tokens import normalise
from assistant.language.user_words import UserWords
from perception.records import PerceivedObject, Percept

if TYPE_CHECKING:
    from assistant.dialog.manager import DialogManager

ASK_BELOW = 0.5          # the "Yes" of "is this a widget?": from here on a taught name is acted on


@dataclass
class UnsureName:
    """The question "is <the object> also a <word>?" and the command waiting for its answer."""

    word: str
    obj: PerceivedObject
    command: Command
    percept: Percept
    chosen: dict[str, list[PerceivedObject]] = field(default_factory=dict)


def unsure(p: float, floor: float) -> bool:
    """True when a taught name's likelihood is worth a question (see the module docstring)."""
    return floor <= p < ASK_BELOW


def taught_name(ref: Reference, words: UserWords) -> str | None:
    """The taught name a singular reference's head is, or None."""
    node = ref.chain.target_node if ref.chain is not None and not ref.plural else None
    word = node.name if node is not None else None
    return word if word is not None and words.kind_of(word) == "name" else None


def ask(words: UserWords, cmd: Command, ref: Reference, obj: PerceivedObject, percept: Percept,
        chosen: dict[str, list[PerceivedObject]], floor: float) -> UnsureName | None:
    """The question to ask before acting on ``obj`` for ``ref``, or None to act."""
    word = taught_name(ref, words)
    if word is None or not unsure(float(obj.labels.get("name", {}).get(word, 0.0)), floor):
        return None
    return UnsureName(word, obj, cmd, percept, dict(chosen))


def question(asking: UnsureName) -> str:
    return f"Is {Layout(asking.percept).refer(asking.obj)} also a {asking.word}?"


def reading(text: str, dm: "DialogManager") -> str | None:
    """"affirm" / "deny" when the turn starts with the lexicon's yes or no words, else None."""
    said = " ".join(normalise(text).split())
    for kind in ("affirm", "deny"):
        if any(said == p or said.startswith(p + " ") for p in dm.lexicon.list(kind)):
            return kind
    return None


def answer(asking: UnsureName, kind: str, dm: "DialogManager", words: UserWords, save) -> TurnOutcome:
    """Do the waiting command after "yes" (the object is one more exemplar), nothing after "no"."""
    name = Layout(asking.percept).refer(asking.obj)
    if kind == "deny":
        return TurnOutcome(reply=f"OK, {name} is not a {asking.word}: I leave it where it is and learn nothing "
                                 f"new. To show me a {asking.word}, say \"this is a {asking.word}\".")
    label = words.teach(asking.word, "name", asking.obj)
    taught = save(dm, f"OK, {name} is a {asking.word} too; I have seen {len(label.exemplars)} examples.")
    dm.said[asking.obj.segment] = f"the {asking.word}"
    out = dm._act(asking.command, asking.percept, {**asking.chosen, "target": [asking.obj]})
    out.reply = f"{taught.reply} {out.reply}"
    return out
