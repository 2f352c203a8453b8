"""Task words in the dialog: open a teaching episode, close it into a learned goal, replay it.

"Sort the blocks." with no "sort" in the library → "What do you mean by this sort?" and every
executed instruction is recorded until "Now you achieve the sort action" (learn) or "cancel"
(forget). A known task is planned on the current percept and executed with the skills; a task
defined in words as a sequence of known tasks ("tidy up means put away the blocks and then
stack the cups", ``compose.py``) runs its steps in order (``tasks.composite``).
"""
from __future__ import annotations

from typing import TYPE_CHECKING

from assistant.dialog.expect import TurnOutcome
from assistant.language.command import Command
from perception.records import PerceivedObject, Percept
from robot.config import Config
from dataclasses import replace

from assistant.dialog.compose import object_filter, read_definition
from tasks.composite import compose, run_sequence
from tasks.errors import TaskCompositionError, TaskLibraryError
from tasks.definition import SEQUENCE, TaskDefinition
from tasks.episode import TeachingEpisode
from tasks.facts import WorldFacts, facts_from_percept
from tasks.goals import describe
from tasks.library import TaskLibrary
from tasks.planner import Move, plan
from tasks.replay import StepOutcome, execute

if TYPE_CHECKING:
    from assistant.dialog.manager import DialogManager, Place


class TaskDesk:
    """Owns the task library and the open teaching episode (at most one)."""

    def __init__(self, config: Config, library: TaskLibrary) -> None:
        self.config = config
        self.library = library
        self.episode: TeachingEpisode | None = None
        self._percept: Percept | None = None

    def known(self) -> set[str]:
        return set(self.library.names())

    def handle(self, cmd: Command, dm: "DialogManager") -> TurnOutcome:
        if cmd.kind == "task":
            return self._task(cmd, dm)
        if cmd.kind == "teach_end":
            return self._close(dm)
        if cmd.kind == "cancel":
            if self.episode is None:
                return TurnOutcome(reply="OK.")
            word = self.episode.task
            self.episode.cancel()
            self._stop(dm)
            return TurnOutcome(reply=f"OK, I forgot what you showed me about {word}.")
        word = cmd.task or ""
        task = self.library.get(word)
        if task is None:
            return TurnOutcome(reply=f"I don't know how to {word} yet. Tell me to {word} something and show me.")
        return TurnOutcome(reply=f"To {word}: {_lower(describe(task))}")

    # ---------------------------------------------------------------- defined in words
    def define(self, text: str, dm: "DialogManager") -> TurnOutcome | None:
        """"tidy up means put away the blocks and then stack the cups": store a task made of
        tasks (None when ``text`` defines no task). Nothing moves; a refusal stores nothing."""
        said = read_definition(text, dm.lexicon, dm.config)
        if said is None:
            return None
        if self.episode is not None:
            return TurnOutcome(reply=f"We are still teaching {self.episode.task}; say \"done\" when it is "
                                     "finished, or \"cancel\", then tell me what it means.")
        if said.refusal is not None:
            return TurnOutcome(reply=said.refusal + " I have not stored anything.")
        try:
            task = compose(said.word, list(said.steps), self.library.get)
        except TaskCompositionError as e:
            return TurnOutcome(reply=f"{e} I have not stored anything.")
        before = self.library.get(said.word)
        self.library.add(task)
        sentence = f"I see. To {task.word}: {_lower(describe(task))}"
        if before is not None and before != task:
            sentence += f" (This replaces what {task.word} meant before.)"
        try:
            self.library.save()
        except TaskLibraryError as e:
            return TurnOutcome(reply=f"{sentence} (but I could not save it: {e})")
        return TurnOutcome(reply=sentence)

    # ---------------------------------------------------------------- teaching
    def _task(self, cmd: Command, dm: "DialogManager") -> TurnOutcome:
        word = cmd.task or cmd.verb
        task = self.library.get(word)
        if task is not None:
            return self._replay(task, cmd, dm)
        if self.episode is not None:
            return TurnOutcome(reply=f"We are still teaching {self.episode.task}; say \"done\" when it is "
                                     "finished, or \"cancel\".")
        self.episode = TeachingEpisode(word, object_filter(cmd), cmd.criterion, self.config.tasks)
        dm.on_step = self._record
        return TurnOutcome(reply=f"What do you mean by this {word}?")

    def _record(self, verb: str, obj: PerceivedObject, place: "Place | None", before: Percept,
                after: Percept) -> None:
        if self.episode is None:
            return
        relation = None if place is None else place.relation
        dest = place.landmark if place is not None and relation in ("in", "on") else None
        self.episode.record(verb, obj, relation, dest, before, after)

    def _close(self, dm: "DialogManager") -> TurnOutcome:
        if self.episode is None:
            return TurnOutcome(reply="I wasn't learning anything; tell me a task word first, like \"sort the blocks\".")
        inference = self.episode.close(final=dm.body.perceive())
        self._stop(dm)
        if inference.task is None:
            return TurnOutcome(reply=inference.sentence)
        self.library.add(inference.task)
        try:
            self.library.save()
        except TaskLibraryError as e:
            return TurnOutcome(reply=f"{inference.sentence} (but I could not save it: {e})")
        return TurnOutcome(reply=inference.sentence)

    def abandon(self, dm: "DialogManager") -> None:
        """A new world was loaded: an open teaching is dropped (its steps were in the old one)."""
        if self.episode is not None:
            self.episode.cancel()
            self._stop(dm)

    def _stop(self, dm: "DialogManager") -> None:
        self.episode = None
        dm.on_step = None

    # ---------------------------------------------------------------- replay
    def _replay(self, task: TaskDefinition, cmd: Command, dm: "DialogManager") -> TurnOutcome:
        if dm.body.held is not None:
            return TurnOutcome(reply="I'm holding something; tell me where to put it first.")

        def perceive() -> Percept:
            self._percept = dm.body.perceive()
            return self._percept

        def step(move: Move, f: WorldFacts) -> StepOutcome:
            return self._step(move, f, dm)

        if task.goal == SEQUENCE:
            try:
                done = run_sequence(task, self.library.get, step, perceive, self.config.tasks)
            except TaskCompositionError as e:
                return TurnOutcome(reply=str(e))
            return TurnOutcome(reply=done.sentence, done=done.moves > 0)
        facts = facts_from_percept(perceive(), self.config.tasks)
        first = plan(task, facts, cmd.criterion, settings=self.config.tasks)
        said = ""
        if cmd.criterion is not None and task.goal == "partition" and cmd.criterion != task.group_by:
            said = describe(replace(task, group_by=cmd.criterion)) + " "    # the new criterion read back
        if first.impossible:
            return TurnOutcome(reply=first.sentence)
        if not first.moves:
            return TurnOutcome(reply=said + (first.sentence or "It is already done."))
        result = execute(task, first, step, perceive, self.config.tasks)
        return TurnOutcome(reply=said + result.sentence, done=bool(result.moves))

    def _step(self, move: Move, facts: WorldFacts, dm: "DialogManager") -> StepOutcome:
        from assistant.dialog.manager import Place

        percept = self._percept
        obj = facts.perceived(move.obj)
        landmark = facts.perceived(move.dest) if move.dest is not None else None
        place = Place(move.dest_kind, landmark=landmark)
        res = dm.body.pick(obj, percept)
        if not res.ok:
            return StepOutcome(False, res.sentence)
        res = dm.body.put(place, percept)
        dm.last_place = res.place if res.ok else None
        if not res.ok and dm.body.held is not None:
            dm.body.put(Place("ground"), percept)        # never go on holding it
        return StepOutcome(res.ok, res.sentence)


def _lower(sentence: str) -> str:
    return sentence[:1].lower() + sentence[1:]
