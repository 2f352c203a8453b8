"""The dialog manager: one utterance in, one short reply out, the world changed accordingly.

It perceives anew before grounding each command, maps the action frame to the skills
(pick up / put down; move = both; plurals act on each object), resolves "it" to the held or
last-moved object, asks which one when a reference is ambiguous and resolves the follow-up,
and refuses in a sentence (moving nothing) on unknown words, no match, empty or full hand.
Task words go to ``teaching.TaskDesk`` (teach, replay, describe).
"""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable, Protocol

import numpy as np

from assistant.dialog.expect import TurnOutcome
from assistant.dialog.pending import Pending
from assistant.dialog.resolve import Resolved, Resolver, head_words, means_held, misfit, name_of, said_label
from assistant.language.command import Command, Destination, Reference
from assistant.language.parser import parse
from perception.records import PerceivedObject, Percept
from robot.config import Config
from skills.rules import is_container, top_label
from assistant.language.errors import LanguageError


@dataclass
class Place:
    """Where a put goes: on / in a perceived object, or the ground (near a landmark, or a region)."""

    relation: str                               # "on" | "in" | "ground"
    landmark: PerceivedObject | None = None
    spatial: str | None = None                  # ground: left | right | in_front_of | behind
    region: str | None = None                   # ground without landmark: "leftmost" ...
    label: str | None = None                    # the user's words for the landmark


@dataclass
class ActResult:
    ok: bool
    sentence: str = ""
    place: np.ndarray | None = None             # where the object ended up (world xyz)
    acted: bool = False                         # the arm moved (a failure found during motion)


class Body(Protocol):
    """The robot as the dialog sees it (implemented in session.py over skills + perception).
    ``check_move`` decides with nothing moving; ``put_back`` returns the held object to where
    it was picked from."""

    held: PerceivedObject | None

    def perceive(self) -> Percept: ...
    def pick(self, obj: PerceivedObject, percept: Percept, label: str | None = None) -> ActResult: ...
    def put(self, place: Place, percept: Percept) -> ActResult: ...
    def check_move(self, obj: PerceivedObject, place: Place, percept: Percept, label: str | None = None) -> ActResult: ...
    def put_back(self, percept: Percept | None = None) -> ActResult: ...


StepHook = Callable[[str, PerceivedObject, Place | None, Percept, Percept], None]


class DialogManager:
    """Turns utterances into skill calls; ``on_step`` sees every executed move (for teaching)."""

    def __init__(self, config: Config, body: Body, lexicon, task_desk=None) -> None:
        self.config = config
        self.body = body
        self.lexicon = lexicon
        self.resolver = Resolver(config, lexicon)
        self.tasks = task_desk
        self.pending: Pending | None = None
        self.last_place: np.ndarray | None = None
        self.on_step: StepHook | None = None
        self.held_label: str | None = None          # the user's words for what we hold
        self.said: dict[int, str] = {}             # segment -> the user's words, this turn's percept
        self._pick_before: tuple[PerceivedObject, Percept] | None = None
        self.last_referent: np.ndarray | None = None  # where the object meant last stands (perceived)
        self.last_target: PerceivedObject | None = None  # the last command's target as chosen
        self.words = None                      # teach_words.WordDesk when words can be taught
        from assistant.dialog.conversation import Conversation
        self.talk = Conversation(self)

    def set_lexicon(self, lexicon) -> None:
        """A lexicon with newly taught (or forgotten) words, from the next word on."""
        self.lexicon = lexicon
        self.resolver = Resolver(self.config, lexicon)

    def reset(self) -> None:
        """Forget everything about the previous scene (a reload: new objects, empty hand)."""
        self.pending = None
        self.last_place = None
        self.held_label = None
        self.said = {}
        self._pick_before = None
        self.last_referent = None
        self.last_target = None
        self.talk.reset()
        if self.words is not None:
            self.words.asking = None             # "is ... also a widget?" was about the old scene

    # ------------------------------------------------------------------ entry point
    def handle(self, text: str) -> TurnOutcome:
        try:
            talk = self.talk.handle(text)            # greetings, questions, undo, compounds
            if talk is not None:
                return talk
            cmd = parse(text, self.lexicon)
        except LanguageError as e:
            return TurnOutcome(reply=str(e))
        out = self.talk.command(cmd, text, lambda c: self._handle(c, text))
        notes = [c.sentence() for c in cmd.corrections]             # "I read 'blok' as 'block'."
        if any(getattr(r, "viewpoint", None) == "speaker" for r in cmd.references):
            out.reply += " (I took the direction from your side of the table, facing me.)"
        if notes:
            out.reply = " ".join(notes) + " " + out.reply
        return out

    def _previous(self, percept: Percept) -> int | None:
        """The segment standing where the object meant last turn is now ("the other block" is not it)."""
        if self.last_referent is None:
            return None
        near = min(percept.objects, default=None,
                   key=lambda o: float(np.linalg.norm(o.centroid[:2] - self.last_referent[:2])))
        if near is None or float(np.linalg.norm(near.centroid[:2] - self.last_referent[:2])) > 0.06:
            return None
        return near.segment

    def _handle(self, cmd: Command, text: str) -> TurnOutcome:
        if self.pending is not None:
            if cmd.kind == "answer" or (cmd.kind in ("pick", "move", "put") and cmd.target is not None
                                        and cmd.destination is None and self.pending.role == "target"
                                        and cmd.kind == self.pending.command.kind):
                return self._answer(cmd)
            if cmd.kind == "cancel":
                self.pending = None
                return TurnOutcome(reply="OK, never mind.")
            self.pending = None
        if cmd.kind in ("pick", "put", "move"):
            return self._act(cmd, self.body.perceive(), {})
        if cmd.kind == "locate" and cmd.target is not None:
            return self._locate(cmd)
        if cmd.kind in ("task", "teach_end", "cancel", "query_task") and self.tasks is not None:
            return self.tasks.handle(cmd, self)
        if cmd.kind == "answer":
            return TurnOutcome(reply="I wasn't asking about anything; what should I do with it?")
        if cmd.kind in ("affirm", "deny"):
            return TurnOutcome(reply="OK.")
        return TurnOutcome(reply=f"Sorry, I don't understand \"{text.strip()}\".")

    def _locate(self, cmd: Command) -> TurnOutcome:
        """"Where is the red block?": ground it and say which one, moving nothing."""
        percept = self.body.perceive()
        r = self.resolver.resolve(cmd.target, percept, self.last_place, previous=self._previous(percept))
        if r.question:
            return TurnOutcome(reply=f"I see more than one. {r.question}")
        if not r.ok:
            return TurnOutcome(reply=r.refusal or "I can't find it.")
        obj = r.objects[0]
        self.last_referent = np.asarray(obj.centroid, float)
        x, y = (float(v) for v in obj.centroid[:2])
        side = "left" if x < -0.05 else "right" if x > 0.05 else "middle"
        return TurnOutcome(reply=f"That is {name_of(obj, {obj.segment: r.label} if r.label else None)} (object {obj.segment + 1}): on the {side}, "
                                 f"{y:.2f} m in front of me.", grounded=obj.id)

    # ------------------------------------------------------------------ clarification
    def _answer(self, cmd: Command) -> TurnOutcome:
        p = self.pending
        assert p is not None
        r = self.resolver.answer(cmd.target, p.candidates, p.percept)
        if r.question:
            return TurnOutcome(reply=r.question)
        if r.refusal:
            return TurnOutcome(reply=r.refusal)
        self.pending = None
        if p.names:
            self.said[r.objects[0].segment] = p.names[[c.segment for c in p.candidates].index(r.objects[0].segment)]
        elif p.role == "target" and p.command.target is not None:
            self.said[r.objects[0].segment] = "the " + head_words(p.command.target)
        chosen = dict(p.chosen)
        chosen[p.role] = r.objects
        return self._act(p.command, p.percept, chosen)

    def _ask(self, cmd: Command, role: str, r: Resolved, percept: Percept,
             chosen: dict[str, list[PerceivedObject]]) -> TurnOutcome:
        self.pending = Pending(cmd, role, r.candidates, percept, chosen)
        return TurnOutcome(reply=r.question or "Which one?")

    # ------------------------------------------------------------------ actions
    def _act(self, cmd: Command, percept: Percept, chosen: dict[str, list[PerceivedObject]]) -> TurnOutcome:
        held = self.body.held
        if not chosen:
            self.said = {}
        if cmd.target is None and cmd.kind in ("pick", "move"):     # "grab", "move": no object
            verb = cmd.verb if cmd.verb and cmd.verb not in ("pick", "get") else "pick up"
            return TurnOutcome(reply=f"What should I {verb}?")
        target = cmd.target
        if held is not None and target is not None and not target.anaphora and "target" not in chosen:
            if cmd.kind == "pick":
                return TurnOutcome(reply=f"I'm already holding {self._held_name()}; tell me where to put it first.")
            if target.plural or not means_held(self.resolver, target, self.body.held, percept):   # never swap the named object
                what = said_label(target) or "that"                      # for the one in the hand
                return TurnOutcome(reply=f"I'm holding {self._held_name()}, not {what}; "
                                         f"tell me where to put {self._held_name()} first.")
            target = None                                                # it names what we hold
        picking = held is None and (cmd.kind in ("pick", "move") or (
            cmd.kind == "put" and target is not None and not target.anaphora))
        if cmd.kind == "put" and not picking and held is None:
            return TurnOutcome(reply="I'm not holding anything; my hand is empty.")
        if cmd.kind == "pick" and held is not None:
            return TurnOutcome(reply=f"I'm already holding {self._held_name()}; tell me where to put it first.")
        targets: list[PerceivedObject] = []
        if picking:
            if "target" in chosen:
                targets = chosen["target"]
            else:
                r = self.resolver.resolve(target, percept, self.last_place, graspable=True,
                                          previous=self._previous(percept))
                if r.question:
                    return self._ask(cmd, "target", r, percept, chosen)
                if not r.ok:
                    return TurnOutcome(reply=r.refusal or "I can't find that.")
                targets = r.objects
                ask = self.words is not None and len(targets) == 1 and \
                    self.words.confirm(cmd, target, targets[0], percept, chosen, self)   # "also a widget?"
                if ask:
                    return ask
                self.last_referent = np.asarray(targets[0].centroid, float)
                if r.label and len(targets) == 1:
                    self.said[targets[0].segment] = r.label
        place = None
        if cmd.kind in ("put", "move"):
            dest = cmd.destination or Destination(relation="ground")
            exclude = {o.segment for o in targets}
            place_or_reply = self._place(cmd, dest, percept, chosen, exclude)
            if isinstance(place_or_reply, TurnOutcome):
                return place_or_reply
            place = place_or_reply
        if not picking:
            return self._put_held(place, percept)
        if place is not None:                    # every check that can be made before motion
            for obj in targets:
                ok = self.body.check_move(obj, place, percept, self.said.get(obj.segment))
                if not ok.ok:
                    return TurnOutcome(reply=ok.sentence, grounded=targets[0].id)
        return self._pick_and_place(targets, place, percept, cmd)

    def _place(self, cmd: Command, dest: Destination, percept: Percept, chosen, exclude: set[int]):
        if dest.landmark is None:
            if dest.relation != "ground":
                return TurnOutcome(reply="Where should I put it?")
            return Place("ground", region=dest.region)
        if "landmark" in chosen:
            landmark = chosen["landmark"][0]
        else:
            ref = dest.landmark
            if ref.plural:
                ref = Reference(ref.text, ref.annotation, ref.chain, plural=False)
            r = self.resolver.resolve(ref, percept, self.last_place, exclude=exclude)
            if r.question:
                return self._ask(cmd, "landmark", r, percept, chosen)
            # "put the box in the box": only itself fits; or the best of the rest is a poor fit
            # (one red block: the orange one is no second "red block", only a last resort)
            if exclude and (not r.ok or misfit(ref, r.objects[0], self.resolver.lexicon)):
                alone = self.resolver.resolve(ref, percept, self.last_place)
                if alone.ok and alone.objects[0].segment in exclude:
                    it = name_of(alone.objects[0], self.said)
                    return TurnOutcome(reply=f"I can't put {it} {dest.relation if dest.relation != 'ground' else 'by'} itself.")
            if not r.ok:
                return TurnOutcome(reply=r.refusal or "I can't find where to put it.")
            landmark = r.objects[0]
            if r.label:
                self.said[landmark.segment] = r.label
        return Place(dest.relation, landmark=landmark, spatial=dest.spatial, label=self.said.get(landmark.segment))

    def _put_held(self, place: Place, percept: Percept) -> TurnOutcome:
        held = self.body.held
        assert held is not None and place is not None
        what = self._held_name()
        res = self.body.put(place, percept)
        if not res.ok:
            if self.body.held is not None and res.acted:       # failed on the way: still in the hand
                return TurnOutcome(reply=f"{_clause(res.sentence)}; I'm still holding {self._held_name()}.")
            if self.body.held is None:
                self.held_label = None
            return TurnOutcome(reply=res.sentence)
        self.last_place = res.place
        self.last_referent = None if res.place is None else np.asarray(res.place, float)
        before = self._pick_before
        self._pick_before = None
        if self.on_step and before is not None:     # teaching: record with a fresh look
            self.on_step("put", before[0], place, before[1], self.body.perceive())
        self.held_label = None
        return TurnOutcome(reply=f"OK, I put {what} {self._where(place)}.",
                           moved=[held.id] if held.id else [], done=True)

    def _pick_and_place(self, targets: list[PerceivedObject], place: Place | None, percept: Percept,
                        cmd: Command) -> TurnOutcome:
        done: list[str] = []
        moved: list[str] = []
        current = percept
        self.last_target = targets[0] if targets else None
        for i, obj in enumerate(targets):
            if i > 0:   # re-perceive between objects; follow the object by position
                current = self.body.perceive()
                obj = _nearest(current, obj) or obj
                if place is not None and place.landmark is not None:
                    place = replace(place, landmark=_nearest(current, place.landmark) or place.landmark)
            res = self.body.pick(obj, current, self.said.get(obj.segment))
            if not res.ok:
                return TurnOutcome(reply=" ".join(done + [res.sentence]), grounded=targets[0].id, moved=moved)
            self.last_place = None
            name = name_of(obj, self.said)
            if place is None:
                self._pick_before = (obj, current)
                self.held_label = name
                return TurnOutcome(reply=f"OK, I picked up {self.held_label}.", grounded=obj.id, done=True)
            seen = current                          # the look before the pick (teaching records it)
            if place.landmark is not None:          # look again: did the destination move meanwhile?
                seen = self.body.perceive()
                found = _nearest(seen, place.landmark) or _relocate(seen, place.landmark)
                if found is None:
                    why = f"I can't see {place.label or name_of(place.landmark)} any more"
                    return self._give_back(done, name, why, targets, moved, seen)
                place = replace(place, landmark=found)
            res = self.body.put(place, seen)
            if not res.ok:
                if self.body.held is None:          # let go of it there, but it did not settle
                    return TurnOutcome(reply=" ".join(done + [res.sentence]), grounded=targets[0].id, moved=moved)
                return self._give_back(done, name, _clause(res.sentence, lower=True), targets, moved, seen)
            self.last_place = res.place
            self.last_referent = None if res.place is None else np.asarray(res.place, float)
            if obj.id:
                moved.append(obj.id)
            if self.on_step:
                self.on_step(cmd.verb or cmd.kind, obj, place, current, self.body.perceive())
            done.append(f"I put {name} {self._where(place)}.")
        if len(done) > 1:
            reply = f"OK, I put {len(done)} objects {self._where(place)}."
        else:
            reply = f"OK, {done[0]}" if done else "Done."
        return TurnOutcome(reply=reply, grounded=targets[0].id if targets else None, moved=moved, done=bool(done))

    def _give_back(self, done: list[str], name: str, why: str, targets, moved, percept: Percept) -> TurnOutcome:
        """A move that failed after the pick: put the object back where it came from, and say so."""
        back = self.body.put_back(percept)
        if back.ok:
            tail = f"I picked up {name}, but {why}, so {_clause(back.sentence, lower=True)}."
        else:
            self.held_label = name
            tail = f"I picked up {name}, but {why}, and I couldn't put it back: {_clause(back.sentence, lower=True)}."
        return TurnOutcome(reply=" ".join(done + [tail]), grounded=targets[0].id, moved=moved)

    def _held_name(self) -> str:
        held = self.body.held
        if held is None:
            return "nothing"
        return self.held_label or name_of(held)

    def _where(self, place: Place | None) -> str:
        return "" if place is None else where_phrase(place, lambda o: name_of(o, self.said))


def where_phrase(place: Place, name: Callable[[PerceivedObject], str]) -> str:
    """"in the brown box" / "on the green block" / "on the ground to the left of the cup": where a
    put goes, the landmark called by its label or ``name``."""
    land = place.label or (name(place.landmark) if place.landmark is not None else "")
    if place.relation in ("on", "in") and place.landmark is not None:
        into = place.relation == "in" or is_container(place.landmark)
        return f"{'in' if into else 'on'} {land}"
    if place.landmark is not None and place.spatial:
        phrase = {"left": "to the left of", "right": "to the right of",
                  "in_front_of": "in front of", "behind": "behind"}[place.spatial]
        return f"on the ground {phrase} {land}"
    return "on the ground"


def _nearest(percept: Percept, obj: PerceivedObject, within: float = 0.06) -> PerceivedObject | None:
    """The object in a new percept that is ``obj`` from an earlier one: close, and alike in size
    (a block just put into a box has the box's position but not its width or height)."""
    best, cost = None, float("inf")
    for o in percept.objects:
        d = float(np.linalg.norm(o.centroid[:2] - obj.centroid[:2]))
        if d > within:
            continue
        c = d + abs(o.width - obj.width) + abs(o.height - obj.height)
        if c < cost:
            best, cost = o, c
    return best


def _relocate(percept: Percept, obj: PerceivedObject, within: float = 0.3) -> PerceivedObject | None:
    """``obj`` moved further than ``_nearest`` follows: the nearest object with the same top name
    and colour labels and a similar size (within 3 cm), not more than ``within`` away."""
    want = {k: top_label(obj, k) for k in ("name", "color")}
    best, dist = None, within
    for o in percept.objects:
        if any(top_label(o, k) != v for k, v in want.items()) or abs(o.width - obj.width) > 0.03:
            continue
        d = float(np.linalg.norm(o.centroid[:2] - obj.centroid[:2]))
        if d < dist:
            best, dist = o, d
    return best


def _clause(sentence: str, lower: bool = False) -> str:
    """A sentence as a clause: no final full stop, first letter lowered if ``lower`` (not "I")."""
    s = sentence.strip().rstrip(".")
    if lower and s and not s.startswith("I ") and not s.startswith("I'"):
        s = s[0].lower() + s[1:]
    return s
