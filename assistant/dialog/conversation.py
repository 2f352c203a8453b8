"""The conversational front of the dialog: what a turn is before it is a command.

``Conversation.handle(text)`` runs before the command grammar and answers, in this order: a
question the robot asked back ("which cup?") being answered; a task defined in words as steps
of known tasks ("tidy up means put away the blocks and then stack the cups", compose.py);
words taught (teach_words.py); conversation acts (greetings,
thanks, help, "what can you do?", "what did you do?", undo, put it back, again, "no, the other
one"); questions about the world (answers.py, no motion); compound commands ("pick up X and put
it on Y", "put X and Y in the box", "... then ..."). Anything else returns None and goes to
the command grammar as before; a question-shaped turn with an unknown verb is answered with a
question back, never a teaching episode.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any, Protocol

import numpy as np

from assistant.dialog.answers import Answer, AnswerContext, answer_question
from assistant.dialog.compound import OneHand, split_compound
from assistant.dialog.expect import TurnOutcome
from assistant.dialog.naming import Layout, short_name
from assistant.dialog.pending import Pending
from assistant.dialog.resolve import Resolver
from assistant.language.command import Command
from assistant.language.errors import LanguageError
from assistant.language.intents import Intent, parse_intent
from assistant.language.questions import Question, looks_like_question, parse_question
from assistant.language.tokens import normalise
from perception.records import PerceivedObject, Percept
from robot.config import Config

_ABOUT_ME = {"do", "help", "able", "capable", "skills", "abilities", "know", "learn", "learned", "learnt", "tasks"}


class _Sees(Protocol):
    held: PerceivedObject | None

    def perceive(self) -> Percept: ...


class DialogManager(Protocol):
    """What the conversation front uses of the dialog manager that owns it (manager.py's
    ``DialogManager``). A protocol, so this module does not import the manager that imports it."""

    config: Config
    body: _Sees
    lexicon: Any
    resolver: Resolver
    tasks: Any                               # the session's task desk, or None
    words: Any                               # teach_words.WordDesk, or None
    pending: Pending | None
    last_place: np.ndarray | None
    last_target: PerceivedObject | None
    held_label: str | None

    def _act(self, cmd: Command, percept: Percept, chosen: dict[str, list[PerceivedObject]]) -> TurnOutcome: ...

    def _handle(self, cmd: Command, text: str) -> TurnOutcome: ...

    def _held_name(self) -> str: ...


@dataclass
class LastAction:
    """The newest command that moved something, for "again" and "no, the other one"."""

    command: Command
    referent: np.ndarray | None      # where its target stood when it was chosen (perceived)
    moves_before: int                # history length before it


@dataclass
class AskedBack:
    """A question of the user's we could not answer without knowing which object was meant."""

    question: Question
    slot: str
    candidates: list
    percept: object


class Conversation:
    """Greetings, help, questions, history, undo, corrections and compounds for one dialog manager."""

    def __init__(self, dm: DialogManager) -> None:
        self.dm = dm
        self.last: LastAction | None = None
        self.asked: AskedBack | None = None

    def reset(self) -> None:
        self.last = None
        self.asked = None

    @property
    def history(self):
        return getattr(self.dm.body, "history", None)

    # ------------------------------------------------------------------ entry point
    def handle(self, text: str) -> TurnOutcome | None:
        dm = self.dm
        if self.asked is not None:
            out = self._asked_back(text)
            if out is not None:
                return out
        if dm.tasks is not None:                 # "tidy up means put away the blocks and then ..."
            out = dm.tasks.define(text, dm)
            if out is not None:
                return out
        if dm.words is not None:
            out = dm.words.handle(text, dm)
            if out is not None:
                return out
        try:
            intent = parse_intent(text, dm.lexicon, dm.config)
        except LanguageError:                    # a typo only the question words resolve ("what colr is it")
            intent = None
        if intent is not None and not (intent.act == "other" and (dm.pending is not None or self.last is None)):
            return self._intent(intent)
        q = parse_question(text, dm.lexicon, dm.config)
        if q is not None:
            return self._question(q)
        if dm.pending is None:
            parts = split_compound(text, dm.lexicon, dm.config)
            if parts is not None:
                return self._sequence(parts)
        return self._unread_question(text)

    def _unread_question(self, text: str) -> TurnOutcome | None:
        """A question no wording reads and no command grammar parses: about the robot itself
        ("what are you able to do?") it is answered with what it can do; otherwise it is asked
        back with examples. Never a teaching episode, never an "unknown word" about a question word."""
        if self.dm.pending is not None or not looks_like_question(text):
            return None                          # "the left one?" answers the robot's question
        from assistant.language.parser import parse
        from assistant.language.errors import LanguageError
        try:
            cmd = parse(text, self.dm.lexicon, self.dm.config)
            if cmd.kind not in ("unknown", "answer"):      # a task word: command() asks back
                return None
        except LanguageError as e:
            if "don't know the word" in str(e):
                return None                      # "what is a florp?": the word is the news
        words = set(normalise(text).split())
        if "you" in words and words & _ABOUT_ME:
            said = self.abilities()
            return TurnOutcome(reply=said, answer=Answer("abilities", said, value="abilities"))
        return TurnOutcome(reply="I'm not sure what you are asking. You can ask me what is in a box, where "
                                 "something is, how many there are, what colour something is, or what I can do.")

    def command(self, cmd: Command, text: str, run) -> TurnOutcome:
        """Run one parsed command through ``run`` and remember it if it moved something."""
        dm = self.dm
        if cmd.kind == "task" and looks_like_question(text) and dm.tasks is not None \
                and cmd.task not in dm.tasks.known():
            word = cmd.task or cmd.verb
            return TurnOutcome(reply=f"I don't know how to {word} yet. If you want to teach me, say "
                                     f"\"{word} the blocks\" and then show me, one step at a time.")
        hist = self.history
        before = len(hist.moves) if hist is not None else 0
        held_before = dm.body.held is not None
        dm.last_target = None
        out = run(cmd)
        acted = out.done or (dm.body.held is not None) != held_before
        if cmd.kind in ("pick", "put", "move") and acted:
            target = dm.last_target
            self.last = LastAction(cmd, None if target is None else np.array(target.centroid, float), before)
        return out

    # ------------------------------------------------------------------ conversation acts
    def _intent(self, it: Intent) -> TurnOutcome:
        dm = self.dm
        if it.act == "greet":
            return TurnOutcome(reply="Hello! " + self._examples())
        if it.act == "thanks":
            return TurnOutcome(reply="You're welcome.")
        if it.act in ("help", "abilities"):
            said = self.abilities() + (" " + self._examples() if it.act == "help" else "")
            return TurnOutcome(reply=said, answer=Answer("abilities", said, value="abilities"))
        if it.act == "history":
            held = dm._held_name() if dm.body.held is not None else None
            return TurnOutcome(reply=self.history.summary(held) if self.history is not None
                               else "I don't keep a history here.")
        if it.act in ("undo", "put_back"):
            return self._undo(1 if it.count is None else it.count)
        if it.act == "again":
            return self._again(it)
        return self._other(it)

    def abilities(self) -> str:
        tasks = sorted(self.dm.tasks.known()) if self.dm.tasks is not None else []
        learned = (f" I have learned to {', '.join(tasks)}." if tasks else " I haven't learned any tasks yet.")
        return ("I can pick things up, put them down on the table, on other things or into boxes, and move them; "
                "I can answer questions about what I see (what is in a box, where something is, how many there are), "
                "undo what I did, and learn new tasks: say a task like \"sort the blocks\" and show me the steps, "
                "then say \"done\"." + learned)

    def _examples(self) -> str:
        """Two or three things to say about the scene in front of the robot."""
        dm = self.dm
        try:
            objs = dm.body.perceive().objects
        except Exception:                            # no scene loaded: general examples
            objs = []
        from skills.rules import is_container
        things = [o for o in objs if not is_container(o)]
        boxes = [o for o in objs if is_container(o)]
        ex = []
        if things:
            ex.append(f"\"pick up the {short_name(things[0])}\"")
        if things and boxes:
            ex.append(f"\"put the {short_name(things[-1])} in the {short_name(boxes[0])}\"")
            ex.append(f"\"what is in the {short_name(boxes[0])}?\"")
        elif len(things) > 1:
            ex.append(f"\"put the {short_name(things[0])} on the {short_name(things[1])}\"")
            ex.append("\"what can you see?\"")
        if not ex:
            ex = ["\"pick up the red block\"", "\"what can you see?\""]
        return "Try for example " + ", ".join(ex[:-1]) + (" or " if len(ex) > 1 else "") + ex[-1] + "."

    def _undo(self, n: int) -> TurnOutcome:
        dm = self.dm
        if self.history is None:
            return TurnOutcome(reply="I can't undo here.")
        res = self.history.undo(dm.body, n)
        dm.pending = None
        dm.held_label = None if dm.body.held is None else dm.held_label
        dm.last_place = None
        self.last = None
        return TurnOutcome(reply=res.sentence, moved=res.moved, done=res.ok)

    def _again(self, it: Intent) -> TurnOutcome:
        dm = self.dm
        if self.last is None:
            return TurnOutcome(reply="I haven't done anything yet that I could do again.")
        cmd = self.last.command
        if it.reference is not None:
            cmd = replace(cmd, target=it.reference, references=[it.reference] + cmd.references[1:])
        return self.command(cmd, it.text, lambda c: dm._act(c, dm.body.perceive(), {}))

    def _other(self, it: Intent) -> TurnOutcome:
        """ "No, the other one" / "no, the left one" right after an action: undo it, do the corrected one."""
        dm = self.dm
        last = self.last
        assert last is not None
        undone = self.history.undo(dm.body, max(1, len(self.history.moves) - last.moves_before)) \
            if self.history is not None and (len(self.history.moves) > last.moves_before or dm.body.held is not None) \
            else None
        if undone is not None and not undone.ok:
            return TurnOutcome(reply=f"I wanted to take that back first, but {undone.sentence[0].lower()}{undone.sentence[1:]}")
        dm.held_label = None
        percept = dm.body.perceive()
        cmd = last.command
        wrong = _at(percept, last.referent)
        pool = self._alike(cmd.target, percept)
        pool = [o for o in pool if wrong is None or o.segment != wrong.segment]
        if it.reference is None:
            chosen = pool
        elif it.reference.chain is not None and it.reference.chain.target_node.name in (None, "object") and len(pool) > 1:
            r = dm.resolver.answer(it.reference, pool, percept)
            chosen = r.objects
        else:
            r = dm.resolver.resolve(it.reference, percept, None, graspable=True)
            chosen = r.objects if r.ok else r.candidates
        head = "OK, I put it back. " if undone is not None else ""
        if not chosen:
            return TurnOutcome(reply=head + "I don't see another one that fits; which one do you mean?")
        if len(chosen) > 1:
            from assistant.grounding.describe import clarification_question
            dm.pending = Pending(cmd, "target", chosen, percept)
            return TurnOutcome(reply=head + clarification_question("one", chosen, percept, dm.config))
        out = self.command(cmd, it.text, lambda c: dm._act(c, percept, {"target": chosen[:1]}))
        out.reply = head + out.reply
        return out

    def _alike(self, ref, percept) -> list:
        """Every object fitting the head of ``ref`` ("red block" of "the red block on the left"):
        the ones "the other one" can mean."""
        if ref is None or ref.chain is None:
            return []
        from assistant.dialog.resolve import head_words
        from assistant.language.parser import parse
        try:
            head = parse(f"the {head_words(ref)}", self.dm.lexicon, self.dm.config).target
        except Exception:                       # a head the grammar reads only in context
            head = ref
        return AnswerContext(percept, self.dm.resolver).many(head)

    # ------------------------------------------------------------------ questions
    def context(self, percept=None, fixed=None) -> AnswerContext:
        dm = self.dm
        held = dm.body.held
        return AnswerContext(percept if percept is not None else dm.body.perceive(), dm.resolver, held=held,
                             held_name=dm._held_name() if held is not None else None, last_place=dm.last_place,
                             fixed=fixed or {}, abilities=self.abilities)

    def _question(self, q: Question, ctx: AnswerContext | None = None) -> TurnOutcome:
        ctx = ctx or self.context()
        ans = answer_question(q, ctx)
        if ans.question:
            slot = ans.asked_slot or ("x" if q.x is not None and "x" not in ctx.fixed and q.form not in (
                "contents", "exists_in", "on_top", "under", "relation") else "y")
            self.asked = AskedBack(q, slot, ans.candidates, ctx.percept)
        notes = " ".join(c.sentence() for c in q.corrections)
        return TurnOutcome(reply=(notes + " " + ans.sentence).strip(), answer=ans,
                           grounded=ans.about.id if ans.about is not None else None)

    def _asked_back(self, text: str) -> TurnOutcome | None:
        asked, self.asked = self.asked, None
        from assistant.language.parser import parse
        try:
            cmd = parse(text, self.dm.lexicon, self.dm.config)
        except Exception:
            return None
        if cmd.kind != "answer" or cmd.target is None:
            return None
        r = self.dm.resolver.answer(cmd.target, asked.candidates, asked.percept)
        if not r.objects:
            self.asked = asked
            return TurnOutcome(reply=r.question or r.refusal or "Which one?")
        ctx = self.context(asked.percept, {asked.slot: r.objects[0]})
        return self._question(asked.question, ctx)

    # ------------------------------------------------------------------ compounds
    def _sequence(self, parts: list[Command] | OneHand) -> TurnOutcome:
        dm = self.dm
        if isinstance(parts, OneHand):
            return self._one_hand(parts)
        replies: list[str] = []
        moved: list[str] = []
        ok = True
        for k, cmd in enumerate(parts):
            out = self.command(cmd, cmd.text, lambda c: dm._handle(c, c.text))
            moved += out.moved
            ok = (out.done or cmd.kind not in ("pick", "put", "move")) and dm.pending is None
            replies.append(out.reply)
            if not ok:
                if k + 1 < len(parts):
                    state = (f" I'm holding {dm._held_name()}." if dm.body.held is not None else "")
                    rest = len(parts) - k - 1
                    replies.append(f"I stopped at step {k + 1} of {len(parts)} and did not do the "
                                   f"{'next step' if rest == 1 else f'{rest} steps after it'}.{state}")
                break
        return TurnOutcome(reply=" ".join(replies), moved=moved, done=ok)

    def _one_hand(self, two: OneHand) -> TurnOutcome:
        """"Pick up X and Y": one gripper; ask which first (the answer picks it up)."""
        dm = self.dm
        if dm.body.held is not None:
            return TurnOutcome(reply=f"I'm holding {dm._held_name()} already, and I have only one hand.")
        percept = dm.body.perceive()
        found = []
        for cmd in (two.first, two.second):
            r = dm.resolver.resolve(cmd.target, percept, dm.last_place, graspable=True)
            if not r.ok:
                return TurnOutcome(reply=r.question or r.refusal or "I can't find that.")
            found.append(r.objects[0])
        if found[0].segment == found[1].segment:
            return self.command(two.first, two.first.text, lambda c: dm._act(c, percept, {"target": found[:1]}))
        from assistant.grounding.describe import clarification_question
        names = [Layout(percept).refer(o) for o in found]
        dm.pending = Pending(two.first, "target", found, percept, names=names)
        return TurnOutcome(reply=f"I have only one hand, so I can hold one thing at a time. "
                                 f"Which first: {names[0]} or {names[1]}? (Or tell me where to put them.)")


def _at(percept, xy: np.ndarray | None, within: float = 0.06):
    if xy is None:
        return None
    best = min(percept.objects, default=None, key=lambda o: float(np.linalg.norm(o.centroid[:2] - xy[:2])))
    if best is None or float(np.linalg.norm(best.centroid[:2] - xy[:2])) > within:
        return None
    return best
