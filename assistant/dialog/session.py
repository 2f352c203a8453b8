"""A conversation with the simulated robot: world, arm, camera, perception, dialog, task library.

``Session`` is what `chat`, `dialog` and `demo` drive: ``load_scene`` builds a fresh world
(learned tasks are kept), ``handle`` answers one utterance. The robot only ever acts on what
its camera sees; the simulator's true state is read for scoring (``true_state``, ``holding``).
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from assistant.dialog.expect import TurnOutcome
from assistant.dialog.manager import ActResult, DialogManager, Place
from assistant.dialog.teaching import TaskDesk
from assistant.dialog.usage import Usage
from assistant.language.lexicon import load_lexicon
from perception.pipeline import Perceiver
from perception.records import PerceivedObject, Percept
from robot.arm import Arm
from robot.config import Config
from robot.errors import SceneError
from robot.kinect import Kinect
from robot.scene import build_scene, load_scene
from robot.state import ObjectState, true_state
from robot.world import World
from skills import InContainer, OnGround, OnObject, PickUp, PutDown, SkillContext, Status
from skills.base import PutRecord
from tasks.library import TaskLibrary


class RobotBody:
    """The robot's side: sees with the Kinect + perception, acts with the PickUp/PutDown skills."""

    def __init__(self, config: Config, gui: bool = False, perceiver: Perceiver | None = None) -> None:
        self.config = config
        self.gui = gui
        self.perceiver = perceiver or Perceiver(config)
        self.world: World | None = None
        self.arm: Arm | None = None
        self.kinect: Kinect | None = None
        self.held: PerceivedObject | None = None
        self.last_frame = None
        self.last_percept: Percept | None = None
        self.used = Usage()                  # running totals, see assistant.dialog.usage
        self.puts: list[PutRecord] = []      # what the robot put into containers in this scene

    def load_scene(self, path: str | Path) -> None:
        spec = load_scene(path)                  # validate before tearing anything down
        self.close()
        self.world = World(self.config, gui=self.gui)
        self.arm = Arm(self.world, self.config)
        build_scene(self.world, spec)
        self.arm.home()
        self.kinect = Kinect(self.world, self.config.camera)
        self.held = None
        self.puts = []

    def _require(self) -> World:
        if self.world is None:
            raise SceneError("no scene is loaded; start with --scene FILE or a script's scene")
        return self.world

    def context(self) -> SkillContext:
        return SkillContext(world=self._require(), arm=self.arm, config=self.config, puts=self.puts)

    def perceive(self) -> Percept:
        world = self._require()
        self.last_frame = self.kinect.capture(world.rng)
        self.last_percept = self.perceiver.perceive(self.last_frame)
        t = self.last_percept.timing_ms
        self.used = self.used.add(perception_ms=t.get("segmentation", 0.0) + t.get("attributes", 0.0), frames=1)
        return self.last_percept

    def pick(self, obj: PerceivedObject, percept: Percept, label: str | None = None) -> ActResult:
        result = PickUp(obj, others=percept.objects, label=label).run(self.context())
        self.used = self.used.add(picks=1, picks_ok=int(result.ok), sim_s=result.sim_seconds)
        if result.status is Status.SUCCESS:
            self.held = obj
            return ActResult(True, result.sentence)
        return ActResult(False, result.sentence)

    def put(self, place: Place, percept: Percept) -> ActResult:
        others = [o for o in percept.objects if self.held is None or o.segment != self.held.segment]
        if place.relation == "on":
            dest = OnObject(place.landmark)
        elif place.relation == "in":
            dest = InContainer(place.landmark, others=others)
        else:
            dest = OnGround(landmark=place.landmark, relation=place.spatial, others=others, region=place.region)
        result = PutDown(dest).run(self.context())
        self.used = self.used.add(puts=1, puts_ok=int(result.ok), sim_s=result.sim_seconds)
        if result.status is Status.SUCCESS:
            self.held = None
            spot = getattr(result, "position", None)
            return ActResult(True, result.sentence, None if spot is None else np.asarray(spot, float))
        return ActResult(False, result.sentence)

    def true_state(self) -> dict[str, ObjectState]:
        return true_state(self._require())

    def holding(self) -> str | None:
        if self.world is None or self.arm is None or self.arm.held_body is None:
            return None
        return next((sid for sid, uid in self.world.objects.items() if uid == self.arm.held_body), None)

    def close(self) -> None:
        if self.world is not None:
            self.world.close()
        self.world = self.arm = self.kinect = None


class Session:
    """Dialog manager + robot body + task library; implements the dialog-script protocol."""

    def __init__(self, config: Config, scene: str | Path | None = None, tasks_path: str | Path | None = None,
                 gui: bool = False) -> None:
        self.config = config
        self.warnings: list[str] = []
        path = Path(tasks_path) if tasks_path else config.resolve(config.tasks.library)
        library, warning = TaskLibrary.load_or_empty(path)
        if warning:
            self.warnings.append(warning)
        self.body = RobotBody(config, gui=gui)
        self.desk = TaskDesk(config, library)
        self.manager = DialogManager(config, self.body, load_lexicon(config), self.desk)
        if scene is not None:
            self.load_scene(Path(scene))

    def load_scene(self, path: Path) -> None:
        self.body.load_scene(path)
        self.manager.pending = None
        self.manager.last_place = None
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
