"""A conversation with the robot: its body (robot.body), perception, dialog, task library.

``Session`` is what `chat`, `dialog` and `demo` drive: ``load_scene`` gets a fresh body from its
factory (the simulator's ``SimBodyFactory`` by default: a new world with the scene built; a
``ReplayBodyFactory`` plays a recording), learned tasks are kept; ``handle`` answers one
utterance. The robot only ever acts on what its camera sees; the body's truth (the simulator's,
when there is one) is read for scoring (``true_state``, ``holding``) and fault injection.
"""
from __future__ import annotations

from pathlib import Path
from typing import Callable

import numpy as np

from assistant.dialog.expect import TurnOutcome
from assistant.dialog.history import History
from assistant.dialog.teach_words import WordDesk
from assistant.language.user_words import UserWords
from assistant.dialog.manager import ActResult, DialogManager, Place, where_phrase
from assistant.dialog.teaching import TaskDesk
from assistant.dialog.usage import Usage
from perception.oracle import oracle_percept
from perception.pipeline import Perceiver
from perception.records import PerceivedObject, Percept
from robot.body import Body, BodyFactory, Camera, Manipulator, Workcell, WorldTruth
from robot.config import Config
from robot.errors import BodyError, SceneError
from robot.scene import SceneSpec, load_scene
from robot.state import ObjectState
from skills import (AtSpot, FaultPlan, InContainer, OnGround, OnObject, PickUp, PutDown, SkillContext, Status,
                    preflight_move)
from skills.base import PutRecord
from skills.geometry import describe, footprint
from skills.place import Destination
from skills.rules import is_container, refuse_in, refuse_on
from tasks.library import TaskLibrary


class RobotBody:
    """The robot's side: sees with its camera + perception, acts with the PickUp/PutDown skills.

    The parts come from ``factory`` (a ``robot.body.BodyFactory``; default: the simulator's)
    for every scene: ``world``, ``arm`` and ``kinect`` are its workcell, manipulator and camera.

    ``held`` is read from the arm (what its gripper really holds), so a reload or a dropped
    object can never leave a stale name behind. ``faults`` (a seeded FaultPlan) injects grasp
    slips, IK failures, lost objects in a frame and objects pushed while carrying.
    """

    def __init__(self, config: Config, gui: bool = False, perceiver: Perceiver | None = None,
                 faults: FaultPlan | None = None, perception: str = "full",
                 factory: BodyFactory | None = None) -> None:
        if perception not in ("full", "oracle"):
            raise ValueError(f"perception must be 'full' or 'oracle', not {perception!r}")
        self.config = config
        self.perception = perception             # "oracle": read the body's truth (evaluation only)
        self.history = History()                 # every move of this scene (undo, "what did you do?")
        self.annotators: list = []               # called on every percept's objects (taught words)
        self.gui = gui
        self.perceiver = perceiver or Perceiver(config)
        self.faults = faults
        if factory is None:
            from robot.sim.body import SimBodyFactory

            factory = SimBodyFactory(config, gui=gui)
        self.factory = factory
        self.parts: Body | None = None
        self.world: Workcell | None = None
        self.arm: Manipulator | None = None
        self.kinect: Camera | None = None
        self._held: PerceivedObject | None = None
        self._aim: str | None = None             # scene id of the next put's landmark (faults only)
        self.origin: np.ndarray | None = None    # where the held object was picked from (bottom centre)
        self.last_frame = None
        self.last_percept: Percept | None = None
        self.used = Usage()                  # running totals, see assistant.dialog.usage
        self.puts: list[PutRecord] = []      # what the robot put into containers in this scene
        self.on_perceive: Callable[[Percept], None] | None = None   # optional: sees every percept (a viewer)
        self.on_step: Callable[[], None] | None = None              # optional: after every arm motion step

    @property
    def held(self) -> PerceivedObject | None:
        if self.arm is None or self.arm.held_body is None:
            return None
        return self._held

    def load_scene(self, path: str | Path) -> None:
        self.load_spec(load_scene(path))         # validate before tearing anything down

    def load_spec(self, spec: SceneSpec | None) -> None:
        """A fresh body from the factory with ``spec`` set up (a replay ignores it); the hand is empty."""
        self.close()
        self.parts = self.factory(spec, on_step=self._stepped)
        self.world, self.arm, self.kinect = self.parts.workcell, self.parts.arm, self.parts.camera
        self._held = None
        self.origin = None
        self.history.clear()
        self.puts = []

    def _stepped(self) -> None:
        if self.on_step is not None:
            self.on_step()

    @property
    def truth(self) -> WorldTruth | None:
        """The body's truth (tests, scoring, fault injection), None without a body or for a replay."""
        return None if self.parts is None else self.parts.truth

    def _require_truth(self, what: str) -> WorldTruth:
        self._require()
        if self.truth is None:
            raise SceneError(f"{what} needs the world's truth, which this body (a recording or a real "
                             "robot) does not have; use the simulator")
        return self.truth

    def _require(self) -> Workcell:
        if self.world is None:
            raise SceneError("no scene is loaded; start with --scene FILE or a script's scene")
        return self.world

    def context(self) -> SkillContext:
        return SkillContext(world=self._require(), arm=self.arm, config=self.config, puts=self.puts,
                            faults=self.faults)

    def perceive(self) -> Percept:
        self._require()
        self.last_frame = self.kinect.capture()
        if self.perception == "oracle":          # evaluation only: the body's truth
            percept = oracle_percept(self._require_truth("--perception oracle"), exclude=self.holding())
        else:
            percept = self.perceiver.perceive(self.last_frame)
        if self.faults is not None:                  # injected: this frame misses an object
            gone = self.faults.lost([o.id for o in percept.objects if o.id])
            if gone is not None:
                percept = Percept([o for o in percept.objects if o.id != gone], percept.timing_ms, percept.plane)
        for annotate in self.annotators:
            annotate(percept.objects)
        self.last_percept = percept
        if self.on_perceive is not None:
            self.on_perceive(percept)
        t = percept.timing_ms
        self.used = self.used.add(perception_ms=t.get("segmentation", 0.0) + t.get("attributes", 0.0), frames=1)
        return percept

    def pick(self, obj: PerceivedObject, percept: Percept, label: str | None = None) -> ActResult:
        try:
            result = PickUp(obj, others=percept.objects, label=label).run(self.context())
        except BodyError as e:                   # a body that cannot do it (a replay): its reason
            return ActResult(False, str(e))
        self.used = self.used.add(picks=1, picks_ok=int(result.ok), sim_s=result.sim_seconds)
        if result.status is Status.SUCCESS:
            self._held = obj
            self.origin = None if result.position is None else np.asarray(result.position, float)
            self.history.picked(label or describe(obj), obj, self.origin, percept)
            self._push_after_pick()
            return ActResult(True, result.sentence)
        return ActResult(False, result.sentence)

    def _push_after_pick(self) -> None:
        """Injected: while the robot carries, something else is pushed aside."""
        if self.faults is None:
            return
        truth = self._require_truth("fault injection")
        held_uid = self.arm.held_body
        objects = truth.object_ids()
        ids = sorted(sid for sid, uid in objects.items() if uid != held_uid)
        aim = self._aim if self._aim in ids else (ids[int(self.faults.rng.integers(len(ids)))] if ids else None)
        hit = self.faults.push(aim)
        if hit is None or hit[0] not in objects:
            return
        truth.displace(hit[0], hit[1], hit[2], keep_still=held_uid)

    def destination(self, place: Place, others: list[PerceivedObject], held_radius: float,
                    held_name: str) -> Destination | str:
        """The skill destination for ``place``, or the rule's refusal (skills/rules.py)."""
        if place.relation in ("on", "in") and place.landmark is not None:
            if is_container(place.landmark):
                return InContainer(place.landmark, label=place.label, others=others)
            if place.relation == "in":
                return refuse_in(place.landmark, place.label)
            why = refuse_on(place.landmark, held_radius, others, place.label, held_name)
            return why if why is not None else OnObject(place.landmark, label=place.label)
        return OnGround(landmark=place.landmark, relation=place.spatial, others=others, region=place.region,
                        label=place.label)

    def check_move(self, obj: PerceivedObject, place: Place, percept: Percept, label: str | None = None) -> ActResult:
        """Would picking ``obj`` and putting it at ``place`` work? Decided with nothing moving."""
        context = self.context()
        self._aim = place.landmark.id if place.landmark is not None else None
        if context.arm.held_body is not None:
            return ActResult(False, "I'm already holding something.")
        others = [o for o in percept.objects if o.segment != obj.segment]
        dest = self.destination(place, others, footprint(obj).radius, label or describe(obj))
        if isinstance(dest, str):
            return ActResult(False, dest)
        try:
            failed = preflight_move(obj, percept.objects, dest, context, label)
        except BodyError as e:
            return ActResult(False, str(e))
        return ActResult(True) if failed is None else ActResult(False, failed.sentence)

    def put(self, place: Place, percept: Percept) -> ActResult:
        held = self.held
        others = [o for o in percept.objects if held is None or o.segment != held.segment]
        info = self.arm.held_info if self.arm is not None else None
        dest = self.destination(place, others, info.radius if info else 0.04, info.label if info else "it")
        if isinstance(dest, str):
            return ActResult(False, dest)
        return self._put(dest, phrase=where_phrase(place, describe))

    def put_at(self, xyz: np.ndarray, percept: Percept | None = None) -> ActResult:
        """Set the held object down with its bottom centre at ``xyz`` (undo: its old spot)."""
        return self._put(AtSpot(np.asarray(xyz, float)), stage="return")

    def put_back(self, percept: Percept | None = None) -> ActResult:
        """Put the held object back where it was picked from (or, failing that, on free ground)."""
        if self.held is None:
            return ActResult(True, "")
        res = self._put(AtSpot(self.origin), stage="return") if self.origin is not None else ActResult(False)
        if res.ok or self.held is None:
            return res
        others = [o for o in (percept or self.perceive()).objects]
        return self._put(OnGround(others=others, region=None), stage="return")

    def _put(self, dest: Destination, stage: str = "put", phrase: str = "") -> ActResult:
        try:
            result = PutDown(dest, stage=stage).run(self.context())
        except BodyError as e:
            return ActResult(False, str(e))
        self.used = self.used.add(puts=1, puts_ok=int(result.ok), sim_s=result.sim_seconds)
        if result.status is Status.SUCCESS:
            self._held = None
            self.origin = None
            spot = getattr(result, "position", None)
            if stage == "return":
                self.history.returned()
            else:
                self.history.put(None if spot is None else np.asarray(spot, float), phrase)
            return ActResult(True, result.sentence, None if spot is None else np.asarray(spot, float))
        if self.arm is not None and self.arm.held_body is None:      # let go, but it didn't settle
            self._held = None
        return ActResult(False, result.sentence, acted=result.sim_seconds > 0)

    def true_state(self) -> dict[str, ObjectState]:
        return self._require_truth("the true state").true_state()

    def holding(self) -> str | None:
        if self.truth is None or self.arm is None or self.arm.held_body is None:
            return None
        return self.truth.holding(self.arm.held_body)

    def close(self) -> None:
        if self.parts is not None:
            self.parts.close()
        self.parts = None
        self.world = self.arm = self.kinect = None


class Session:
    """Dialog manager + robot body + task library; implements the dialog-script protocol."""

    def __init__(self, config: Config, scene: str | Path | None = None, tasks_path: str | Path | None = None,
                 gui: bool = False, faults: FaultPlan | None = None, perceiver: Perceiver | None = None,
                 perception: str = "full", words_path: str | Path | None = None,
                 body_factory: BodyFactory | None = None) -> None:
        """``words_path``: the user lexicon (default: next to ``tasks_path`` when that is given, so
        a session's state files stay together; else ``language.user_words``). ``body_factory``:
        where the robot's body comes from (default: the simulator)."""
        self.config = config
        self.warnings: list[str] = []
        path = Path(tasks_path) if tasks_path else config.resolve(config.tasks.library)
        library, warning = TaskLibrary.load_or_empty(path)
        if warning:
            self.warnings.append(warning)
        words_file = Path(words_path) if words_path else (path.with_name("words.yaml") if tasks_path
                                                          else config.resolve(config.language.user_words))
        words, warning = UserWords.load_or_empty(words_file)
        if warning:
            self.warnings.append(warning)
        self.words = WordDesk(words)
        self.body = RobotBody(config, gui=gui, perceiver=perceiver, faults=faults, perception=perception,
                              factory=body_factory)
        self.body.annotators.append(self.words.annotate)
        self.desk = TaskDesk(config, library)
        self.manager = DialogManager(config, self.body, self.words.lexicon_for(config), self.desk)
        self.manager.words = self.words
        if scene is not None:
            self.load_scene(Path(scene))

    def load_scene(self, path: Path) -> None:
        self.body.load_scene(path)
        self._reloaded()

    def load_spec(self, spec: SceneSpec | None) -> None:
        """A scene given as a spec (e.g. ``robot.scene_gen.random_scene``); None for a body that
        brings its own scene (a replay)."""
        self.body.load_spec(spec)
        self._reloaded()

    def _reloaded(self) -> None:
        self.manager.reset()                    # what it holds, "it", pending questions: all new
        self.desk.abandon(self.manager)

    def handle(self, text: str) -> TurnOutcome:
        return self.manager.handle(text)

    def true_state(self) -> dict[str, ObjectState]:
        return self.body.true_state()

    def holding(self) -> str | None:
        return self.body.holding()

    def known_tasks(self) -> set[str]:
        return self.desk.known()

    def usage(self) -> Usage:
        return self.body.used

    def close(self) -> None:
        self.body.close()

    def __enter__(self) -> "Session":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()
