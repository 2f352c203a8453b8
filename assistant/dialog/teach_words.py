"""Teaching words in the dialog: "this is a widget", "crimson means red", "forget the word widget".

The wordings are the lexicon's ``teach_words`` section, read on the words as typed (a new word
must not be "corrected" into a known one). A new name or colour is a ``TaughtLabel`` backed by
the perceived labels of the objects it was shown on; each teaching adds an exemplar, saves the
user lexicon file and rebuilds the dialog's lexicon, so the word works in the next turn, in
other scenes and in later sessions. A word the lexicon already knows is never re-taught.
Property words ("objects like this are wobbly") are teach_properties.py's turns; "is the green
block also a keystone?", asked before acting on a weak fit of a taught name, is also_name.py's.
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from assistant.dialog import also_name
from assistant.dialog.expect import TurnOutcome
from assistant.dialog.naming import Layout
from assistant.dialog.teach_properties import FORMS as PROPERTY_FORMS, PropertyDesk, in_view
from assistant.language.lexicon import extended_lexicon
from assistant.language.tokens import normalise
from assistant.language.user_words import PROPERTY, UserWords, UserWordsError
from assistant.language.wordings import DescriptionSlots, bindings, compile_wordings, strip_prefixes
from perception.records import PerceivedObject

if TYPE_CHECKING:
    from assistant.dialog.manager import DialogManager

NOT_WORDS = {"it", "this", "that", "one", "thing", "object", "the", "a", "an", "what", "which", "here", "there",
              "me", "you", "them", "something", "anything", "also", "too"}
PREFIXES = ["ok", "okay", "so", "now", "and", "look", "see", "hey", "robot", "please", "well", "listen"]


class WordDesk:
    """The taught words of a session and the turns that teach, read back or forget them."""

    def __init__(self, words: UserWords) -> None:
        self.words = words
        self._wordings = None
        self._known_for = None
        self.asking: also_name.UnsureName | None = None    # "is the green block also a keystone?"

    def lexicon_for(self, config):
        return extended_lexicon(config, self.words)

    def annotate(self, objects: list[PerceivedObject]) -> None:
        """Perception's labels plus each taught label's likelihood (called on every percept)."""
        self.words.recognise(objects)

    # ------------------------------------------------------------------ turns
    def confirm(self, cmd, ref, obj: PerceivedObject, percept, chosen, dm: "DialogManager") -> TurnOutcome | None:
        """Ask "is <obj> also a <word>?" instead of acting when a taught name fits ``obj`` only weakly."""
        self.asking = also_name.ask(self.words, cmd, ref, obj, percept, chosen, dm.config.grounding.min_cue_probability)
        return None if self.asking is None else TurnOutcome(reply=also_name.question(self.asking))

    def handle(self, text: str, dm: "DialogManager") -> TurnOutcome | None:
        if self.asking is not None:                 # the answer to "is ... also a keystone?", or not
            asking, self.asking = self.asking, None
            kind = also_name.reading(text, dm)
            if kind is not None:
                return also_name.answer(asking, kind, dm, self.words, self._saved)
        lex = dm.lexicon
        if self._known_for is not lex:
            self._wordings = compile_wordings(lex.table("teach_words"), {"<k>"})
            self._known = {w: k for k in ("name", "color", "shape", "material") for w in lex.surface.get(k, {})}
            own = lex.reference_words() | {p for sec in ("properties", "support") for ps in lex.table(sec).values()
                                           for p in ps} | set(self._known)
            self._properties = PropertyDesk(self.words, own)
            self._known_for = lex
        words = strip_prefixes(normalise(text).split(), PREFIXES, ("please", "robot", "thanks"))
        if not words or not self._wordings:
            return None
        from assistant.language.parser import _parser
        slots = DescriptionSlots(_parser(lex, dm.config.language.spacy_model))
        for w in self._wordings:
            for b in bindings(w.parts, words, {"<k>": self._known}):
                word = b.get("<w>")
                if word is not None and (word in NOT_WORDS or not word.isalpha() or len(word) < 2):
                    continue
                ref = slots.reference(b["<x>"]) if "<x>" in b else None
                if "<x>" in b and ref is None:
                    continue
                out = self._act(w.key, word, b.get("<k>"), ref, dm)
                if out is not None:
                    return out
        return None

    def _act(self, form: str, word: str | None, known: str | None, ref, dm: "DialogManager") -> TurnOutcome | None:
        taught = word in self.words.labels
        if form in PROPERTY_FORMS:
            return self._properties.act(form, word, ref, dm, self._objects, self._saved) if word else None
        if form == "query":
            return self._read_back(word, dm) if word and self.words.known(word) else None
        if form == "forget":
            if not word or not self.words.known(word):
                if word and word in self._known:
                    return TurnOutcome(reply=f"'{word}' is one of my own words, not one you taught me; I keep it.")
                return TurnOutcome(reply=f"I don't know the word '{word}', so there is nothing to forget.")
            self.words.forget(word)
            return self._saved(dm, f"OK, I forgot the word '{word}'.")
        if form in ("check_held", "check_ref"):
            if not taught or self.words.kind_of(word) == PROPERTY:
                return None
            obj = self._object(form, ref, dm)
            if isinstance(obj, TurnOutcome):
                return obj
            p = self.words.labels[word].likelihood(obj.labels)
            name = Layout(dm.body.perceive()).refer(obj) if form == "check_ref" else "this"
            verdict = "Yes" if p >= 0.5 else "Maybe" if p >= 0.2 else "No"
            tail = {"Yes": f"{name} looks like the {word}s you showed me",
                    "Maybe": f"{name} looks a bit like the {word}s you showed me, but I'm not sure",
                    "No": f"{name} doesn't look like the {word}s you showed me"}[verdict]
            return TurnOutcome(reply=f"{verdict}: {tail}. (If it is one, tell me \"this is a {word}\".)")
        if form == "synonym":
            if word in self._known and not self.words.known(word):
                return TurnOutcome(reply=f"I already know the word '{word}'; I won't change what it means.")
            kind = self._known.get(known or "")
            if kind is None:
                return None
            label = dm.lexicon.canonical(kind, known)
            self.words.alias(word, kind, label)
            return self._saved(dm, f"OK: '{word}' means {label} (a {kind} word).")
        if word in self._known and not taught:
            return TurnOutcome(reply=f"I already know '{word}' as one of my own words, so I can't teach it a new "
                                     f"meaning; please choose another word.")
        kind = "color" if form.startswith("color") else "name"
        obj = self._object("check_held" if form.endswith("held") else "check_ref", ref, dm)
        if isinstance(obj, TurnOutcome):
            return obj
        try:
            label = self.words.teach(word, kind, obj)
        except UserWordsError as e:
            return TurnOutcome(reply=str(e))
        n = len(label.exemplars)
        what = f"a {word}" if kind == "name" else f"the colour {word}"
        more = (" Show me one or two more, so I know what they have in common." if n < 3 else "")
        return self._saved(dm, f"OK, that is {what}; I have seen {n} example{'s' if n != 1 else ''}.{more}")

    def _objects(self, held: bool, ref, dm: "DialogManager") -> list[PerceivedObject] | TurnOutcome:
        """Every object meant: the held one (or the one named last), or all a plural description picks."""
        if held or ref is None or not ref.plural:
            obj = self._object("check_held" if held else "check_ref", ref, dm)
            return obj if isinstance(obj, TurnOutcome) else [obj]
        r = dm.resolver.resolve(ref, dm.body.perceive(), dm.last_place, previous=None)
        if not r.ok:
            return TurnOutcome(reply=r.question or r.refusal or "I can't find them.")
        dm.last_target = r.objects[0]
        return list(r.objects)

    def _object(self, form: str, ref, dm: "DialogManager") -> PerceivedObject | TurnOutcome:
        if form == "check_held":
            obj = dm.body.held or dm.last_target
            if obj is None:
                return TurnOutcome(reply="Which one do you mean? Hand it to me (\"pick up ...\") or name it: "
                                         "\"the thing on the left is called a ...\".")
            return obj
        percept = dm.body.perceive()
        r = dm.resolver.resolve(ref, percept, dm.last_place, previous=None)
        if r.question:
            return TurnOutcome(reply=f"{r.question} Say it again naming that one.")
        if not r.ok:
            return TurnOutcome(reply=r.refusal or "I can't find it.")
        dm.last_target = r.objects[0]
        return r.objects[0]

    def _saved(self, dm: "DialogManager", sentence: str) -> TurnOutcome:
        try:
            self.words.save()
        except UserWordsError as e:
            sentence += f" (but I could not save it: {e})"
        dm.set_lexicon(self.lexicon_for(dm.config))
        return TurnOutcome(reply=sentence)

    def _read_back(self, word: str, dm: "DialogManager") -> TurnOutcome:
        if word in self.words.synonyms:
            kind, label = self.words.synonyms[word]
            return TurnOutcome(reply=f"You taught me that '{word}' means {label} (a {kind} word).")
        t = self.words.labels[word]
        tops = []
        for k in (("color",) if t.kind == "color" else ("color", "name", "shape", "material")):
            votes: dict[str, float] = {}
            for e in t.exemplars:
                for lab, p in e.get(k, {}).items():
                    votes[lab] = votes.get(lab, 0.0) + p / len(t.exemplars)
            if votes:
                lab, p = max(votes.items(), key=lambda kv: kv[1])
                if p >= 0.6:
                    tops.append(lab)
        look = " ".join(tops) or "nothing in particular"
        n = len(t.exemplars)
        if t.kind == PROPERTY:
            return TurnOutcome(reply=f"'{word}' is a property you taught me on {n} object{'s' if n != 1 else ''}; "
                                     f"to me {'it looks' if n == 1 else 'what they share looks'} like: {look}."
                                     f"{in_view(word, dm)}")
        return TurnOutcome(reply=f"A {word} is a {'name' if t.kind == 'name' else 'colour'} you taught me on {n} "
                                 f"object{'s' if n != 1 else ''}; to me they look like: {look}.")
