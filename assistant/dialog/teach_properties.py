"""Property words taught in the dialog: "objects like this are wobbly", "the red block is wobbly".

A property word is an adjective backed by its exemplars' perceived labels, like a taught name
(assistant/language/user_words.py, kind ``property``), but used as a modifier: the lexicon lists
it with the ``properties`` ("flat"), so "the wobbly block" and "the block that is wobbly" parse,
and grounding multiplies in its recognised likelihood (assistant/grounding/wider.py). The
``teach_words`` forms read here are ``property_held`` / ``property_ref`` (teach, or add one more
example), ``property_more_*`` ("this one is wobbly too": a word already taught only) and
``check_property_*`` ("is the cup wobbly?"); read-back and forgetting are teach_words.py's.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from assistant.dialog.expect import TurnOutcome
from assistant.dialog.naming import Layout
from assistant.language.user_words import PROPERTY, UserWords, UserWordsError
from perception.records import PerceivedObject, Percept
from robot.errors import RobotAssistantError

if TYPE_CHECKING:
    from assistant.dialog.manager import DialogManager

FORMS = ("property_held", "property_ref", "property_more_held", "property_more_ref",
         "check_property_held", "check_property_ref")
YES, MAYBE = 0.5, 0.2       # the verdict thresholds of "is this a widget?" (teach_words.py), for one scale


def refused_word(word: str, taught_kind: str | None, lexicon_words: set[str]) -> str | None:
    """Why ``word`` cannot become a property word (None: it can): a lexicon word, or a taught word
    of another kind."""
    if taught_kind not in (None, PROPERTY):
        return f"'{word}' is already a taught {taught_kind} word; forget it first (\"forget the word {word}\")."
    if taught_kind is None and word in lexicon_words:
        return (f"I already know '{word}' as one of my own words, so I can't teach it a new meaning; "
                f"please choose another word.")
    return None


def verdict(p: float, name: str, word: str) -> str:
    """The reply to "is <name> <word>?" from the word's likelihood ``p`` (same thresholds as names)."""
    if p >= YES:
        return f"Yes: {name} looks like the things you told me are {word}."
    if p >= MAYBE:
        return (f"Maybe: {name} looks a bit like the things you told me are {word}, but I'm not sure. "
                f"(If it is, tell me \"{name} is {word} too\".)")
    return f"No: {name} doesn't look like the things you told me are {word}."


def fitting(percept: Percept, word: str) -> list[PerceivedObject]:
    """The objects of a percept a property word fits (likelihood >= YES), best first."""
    scored = [(float(o.labels.get(PROPERTY, {}).get(word, 0.0)), k, o) for k, o in enumerate(percept.objects)]
    return [o for p, _, o in sorted(scored, key=lambda t: (-t[0], t[1])) if p >= YES]


def in_view(word: str, dm: "DialogManager") -> str:
    """A sentence naming what the robot sees now that ``word`` fits ("" when there is no scene)."""
    try:
        percept = dm.body.perceive()
    except RobotAssistantError:
        return ""
    objs = fitting(percept, word)
    if not objs:
        return f" Nothing I see now looks {word}."
    layout = Layout(percept)
    names = [layout.refer(o) for o in objs]
    said = names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]
    return f" Here, {said} {'looks' if len(names) == 1 else 'look'} {word}."


class PropertyDesk:
    """The turns that teach a property word or ask whether one fits an object."""

    def __init__(self, words: UserWords, lexicon_words: set[str]) -> None:
        self.words = words
        self.lexicon_words = lexicon_words      # the lexicon's own reference words (never re-taught)

    def act(self, form: str, word: str, ref, dm: "DialogManager", objects, save) -> TurnOutcome | None:
        """One property turn; ``objects(held, ref, dm)`` finds the object(s) meant (or a reply),
        ``save(dm, sentence)`` stores the user lexicon. None when the turn is not about a property
        word after all (the next reader takes it)."""
        taught = self.words.kind_of(word)
        if ref is not None and (ref.anaphora or ref.annotation == "object"):
            return None                           # "that is great", "everything is fine": not a description
        if form.startswith("check_") or "_more_" in form:
            if taught != PROPERTY:
                return None
        else:
            why = refused_word(word, taught, self.lexicon_words)
            if why is not None:
                return TurnOutcome(reply=why)
        held = form.endswith("_held")
        found = objects(held, ref, dm)
        if isinstance(found, TurnOutcome):
            return found
        if form.startswith("check_"):
            obj = found[0]
            name = "this" if held else Layout(dm.body.perceive()).refer(obj)
            return TurnOutcome(reply=verdict(self.words.labels[word].likelihood(obj.labels), name, word))
        try:
            for obj in found:
                label = self.words.teach(word, PROPERTY, obj)
        except UserWordsError as e:
            return TurnOutcome(reply=str(e))
        n = len(label.exemplars)
        more = " Show me one or two more, so I know what they have in common." if n < 3 else ""
        what = "that is" if len(found) == 1 else f"those {len(found)} are"
        return save(dm, f"OK, {what} {word}; I have seen {n} {word} thing{'s' if n != 1 else ''}.{more}")
