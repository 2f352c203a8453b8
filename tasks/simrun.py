"""The generalisation test's simulator level: real scenes, the Kinect model, perception, skills.

``SimTaskWorld`` builds one setup in a fresh headless World, perceives it through the camera
(full perception, or the oracle percept to isolate planning from perception), carries out each
``Move`` as PickUp + PutDown, and judges the goal on the simulator's true state
(``robot.state``), which the robot itself never reads.
"""
from __future__ import annotations

from collections import defaultdict

from perception.oracle import oracle_percept
from perception.records import Percept
from robot.config import Config
from robot.scene import parse_scene
from robot.sim.body import sim_body
from robot.state import container_of, on_ground, on_top_of
from skills import InContainer, OnGround, OnObject, PickUp, PutDown, SkillContext
from tasks.facts import WorldFacts
from tasks.planner import Move
from tasks.replay import StepOutcome
from tasks.sizes import size_distribution, split_width


class SimTaskWorld:
    """One setup in the simulator (a ``robot.sim`` body), driven through perception and the
    skills; its truth judges the goal."""

    def __init__(self, config: Config, scene: dict, seed: int, perceiver=None) -> None:
        self.config = config
        self.perceiver = perceiver
        self.body = sim_body(config, parse_scene(scene, f"<generalisation setup {seed}>"), seed=seed)
        self.world, self.arm, self.kinect = self.body.workcell, self.body.arm, self.body.camera
        self.context = SkillContext(self.world, self.arm, config)
        self.last: Percept | None = None

    def percept(self) -> Percept:
        if self.perceiver is None:
            self.last = oracle_percept(self.body.truth)
        else:
            self.last = self.perceiver.perceive(self.kinect.capture())
        return self.last

    def apply(self, move: Move, facts: WorldFacts) -> StepOutcome:
        obj = facts.perceived(move.obj)
        picked = PickUp(obj).run(self.context)
        if not picked.ok:
            return StepOutcome(False, picked.sentence)
        others = [o for o in facts.percept.objects if o.segment != obj.segment] if facts.percept else []
        if move.dest_kind == "in":
            dest = InContainer(facts.perceived(move.dest), others=others)
        elif move.dest_kind == "on":
            dest = OnObject(facts.perceived(move.dest))
        else:
            landmark = facts.perceived(move.dest) if move.dest else None
            dest = OnGround(landmark=landmark, others=others)
        placed = PutDown(dest).run(self.context)
        if not placed.ok and self.arm.held_body is not None:
            PutDown(OnGround(others=others)).run(self.context)      # never keep holding it
        return StepOutcome(placed.ok, placed.sentence)

    def truth_check(self, task_type: str) -> tuple[bool, str]:
        """The goal on the simulator's truth (docs/CONTRACTS.md ``sorted_by`` / ``all_in`` semantics, towers)."""
        state = self.body.truth.true_state()
        blocks = [s for s in state.values() if s.name == "block"]
        if task_type == "clear_table":
            return _one_home([s for s in state.values() if s.name not in CONTAINERS], state)
        if task_type == "tidy_up":
            away = _one_home([b for b in blocks if b.color == "red"], state)
            tower = _tower([b for b in blocks if b.color == "green"])
            return away[0] and tower[0], f"{away[1]}; {tower[1]}"
        if task_type in ("sort_color", "sort_shape", "sort_size"):
            home = {b.id: container_of(b, state) for b in blocks}
            loose = [b.id for b in blocks if home[b.id] is None]
            if loose:
                return False, f"not in a container: {', '.join(loose)}"
            value = _attribute(task_type, blocks)
            per_box: dict[str, set[str]] = defaultdict(set)
            per_value: dict[str, set[str]] = defaultdict(set)
            for b in blocks:
                per_box[home[b.id]].add(value[b.id])
                per_value[value[b.id]].add(home[b.id])
            mixed = [c for c, v in per_box.items() if len(v) > 1]
            split = [v for v, c in per_value.items() if len(c) > 1]
            if mixed or split:
                return False, f"mixed containers {mixed}, split values {split}"
            return True, "sorted"
        if task_type == "put_away":
            return _one_home(blocks, state)
        return _tower(blocks)

    def close(self) -> None:
        self.body.close()


CONTAINERS = ("box", "bowl", "bucket")


def _attribute(task_type: str, blocks: list) -> dict[str, str]:
    """Each block's true value of the sort's attribute (size: the class ``tasks.sizes`` splits by)."""
    if task_type != "sort_size":
        attr = "color" if task_type == "sort_color" else "shape"
        return {b.id: str(getattr(b, attr)) for b in blocks}
    split = split_width([max(b.size[:2]) for b in blocks])
    out = {}
    for b in blocks:
        dist = size_distribution(max(b.size[:2]), split)
        out[b.id] = max(dist, key=dist.get)
    return out


def _one_home(objs: list, state: dict) -> tuple[bool, str]:
    home = {o.id: container_of(o, state) for o in objs}
    loose = [i for i, c in home.items() if c is None]
    homes = set(home.values())
    return bool(objs) and not loose and len(homes) == 1, f"loose {loose}, containers {sorted(map(str, homes))}"


def _tower(blocks: list) -> tuple[bool, str]:
    bases = [b for b in blocks if on_ground(b)]
    above = {b.id: [a.id for a in blocks if on_top_of(a, b)] for b in blocks}
    if len(bases) != 1:
        return False, f"{len(bases)} blocks on the ground"
    chain, k = [bases[0].id], bases[0].id
    while above[k] and len(chain) <= len(blocks):
        k = above[k][0]
        chain.append(k)
    return len(chain) == len(blocks), f"tower {chain} of {len(blocks)} blocks"


class SimWorldFactory:
    """Makes a SimTaskWorld per setup (closing the previous one) and shares one Perceiver."""

    def __init__(self, config: Config, perception: str = "full") -> None:
        self.config = config
        self.perceiver = None
        if perception == "full":
            from perception.pipeline import Perceiver

            self.perceiver = Perceiver(config)
        self.current: SimTaskWorld | None = None

    def __call__(self, scene: dict, seed: int) -> SimTaskWorld:
        self.close()
        self.current = SimTaskWorld(self.config, scene, seed, self.perceiver)
        return self.current

    def close(self) -> None:
        if self.current is not None:
            self.current.close()
            self.current = None


def sim_world_factory(config: Config, perception: str = "full") -> SimWorldFactory:
    return SimWorldFactory(config, perception)
