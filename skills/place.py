"""PutDown(dest): on top of an object, into a container, or onto the ground relative to a landmark.

The spot is chosen from perceived objects only (their footprints from points), checked to be
inside the workspace and free, and every pose is planned (IK verified) before the arm moves:
a destination with no free spot or no reachable spot fails with NO_PLACE / UNREACHABLE and
nothing moves. Then: descend until the held object's bottom is ``place_drop`` above the spot,
release and open, rise, park, and wait (capped) until the object is at rest.
"""
from __future__ import annotations

import math

from dataclasses import dataclass, field
from typing import Callable, Literal, Union

import numpy as np

from perception.records import PerceivedObject
from robot.body import WORKSPACE_X, WORKSPACE_Y, HoldInfo
from robot.errors import SimulationError, UnreachableError
from skills.base import PutRecord, Skill, SkillContext, SkillResult, Status
from skills.geometry import bottom_z, describe, footprint, top_point
from skills.motion import ColumnPlan, plan_column, run_down, run_up, settle_quietly

Relation = Literal["left", "right", "in_front_of", "behind"]
DIRECTIONS: dict[str, tuple[float, float]] = {
    "left": (-1.0, 0.0), "right": (1.0, 0.0), "in_front_of": (0.0, -1.0), "behind": (0.0, 1.0)}
PHRASES = {"left": "to the left of", "right": "to the right of", "in_front_of": "in front of", "behind": "behind"}
# ground regions named without a landmark ("put it on the left"): anchor points in the workspace
REGIONS: dict[str, tuple[float, float]] = {
    "left": (-0.22, 0.71), "leftmost": (-0.28, 0.71), "right": (0.22, 0.71), "rightmost": (0.28, 0.71),
    "front": (0.0, 0.54), "foremost": (0.0, 0.51), "in_front": (0.0, 0.54), "in_front_of": (0.0, 0.54),
    "back": (0.0, 0.88), "backmost": (0.0, 0.91), "behind": (0.0, 0.88),
    "center": (0.0, 0.71), "centre": (0.0, 0.71), "middle": (0.0, 0.71)}

REGION_PHRASES = {
    "left": "on the left", "leftmost": "on the far left", "right": "on the right", "rightmost": "on the far right",
    "front": "at the front", "foremost": "at the very front", "in_front": "at the front", "in_front_of": "at the front",
    "back": "at the back", "backmost": "at the very back", "behind": "at the back",
    "center": "in the middle", "centre": "in the middle", "middle": "in the middle"}


@dataclass
class OnObject:
    """Put the held object on top of ``target``."""

    target: PerceivedObject
    label: str | None = None          # how to name the target in the reply (default: its labels)


@dataclass
class InContainer:
    """Put the held object into an open container (box, bowl, bucket); ``others`` are the
    rest of the percept (objects already inside it are kept clear of)."""

    container: PerceivedObject
    label: str | None = None
    others: list[PerceivedObject] = field(default_factory=list)


@dataclass
class OnGround:
    """Put it on the ground: ``relation`` of ``landmark`` (any side if None), or in a named
    ``region`` of the workspace, clear of every object in ``others``."""

    landmark: PerceivedObject | None = None
    relation: Relation | None = None
    others: list[PerceivedObject] = field(default_factory=list)
    region: str | None = None
    label: str | None = None          # how to name the landmark in the reply


@dataclass
class AtSpot:
    """Put it back exactly where it was picked from: its bottom centre ``xyz`` (world)."""

    xyz: np.ndarray
    phrase: str = "back where it was"


Destination = Union[OnObject, InContainer, OnGround, AtSpot]


@dataclass(frozen=True)
class Spot:
    """Where the held object's bottom centre goes, and how to say it; ``keep_clear``: 2-D points
    (a container's walls and contents) the open fingers must not touch there."""

    xy: np.ndarray
    bottom: float
    phrase: str
    keep_clear: np.ndarray | None = None


SUPPORT_FORCE = 2.0     # N of upward contact force on the held object: it rests on something
                        # (more than a 5 cm wooden block weighs, so the arm is pressing it down)


def resting(arm, body: int | None) -> bool:
    """Is the held ``body`` pushed up by something other than the arm (it has touched down)?"""
    if body is None:
        return False
    return arm.support_force(body) > SUPPORT_FORCE


def _carried(arm, body: int | None) -> bool:
    """The released object still touches a pad after the hand rose: it is coming up with it."""
    touch = arm.grasp_report()
    return body is not None and (body in touch.left or body in touch.right)


def _clause_name(name: str) -> str:
    return name[:1].upper() + name[1:]


def finger_clearance(spot: Spot, yaw: float, opening: float, thickness: float) -> float:
    """Distance from the two finger centres (fingers ``thickness`` thick, jaws ``opening`` apart
    along ``yaw``) to the nearest point the spot must keep clear of (inf if none). Fingers pressed
    against a wall and a neighbour when they open would lift the container by friction."""
    if spot.keep_clear is None or not len(spot.keep_clear):
        return float("inf")
    u = np.array([math.cos(yaw), math.sin(yaw)])
    reach = 0.5 * opening + 0.5 * thickness
    tips = np.stack([spot.xy + reach * u, spot.xy - reach * u])
    return float(np.min(np.linalg.norm(spot.keep_clear[None, :, :] - tips[:, None, :], axis=2)))


class NoPlace(Exception):
    """No spot satisfies the destination; the message is the robot's sentence."""


def _circle(obj: PerceivedObject) -> tuple[np.ndarray, float]:
    fp = footprint(obj)
    return fp.centre, fp.radius


def _inside_workspace(xy: np.ndarray) -> bool:
    return WORKSPACE_X[0] <= xy[0] <= WORKSPACE_X[1] and WORKSPACE_Y[0] <= xy[1] <= WORKSPACE_Y[1]


def spots_on_object(dest: OnObject, held_radius: float, context: SkillContext) -> list[Spot]:
    top = top_point(dest.target)
    centre = top[:2] if dest.target.top is not None else footprint(dest.target).centre
    return [Spot(np.asarray(centre, float), float(top[2]), f"on {dest.label or describe(dest.target)}")]


WALL_MARGIN = 0.012        # m kept between a put-in object and the container's wall
RELEASE_OPENING = 0.01     # m the jaws open at least beyond the held object to let go of it
FINGER_MARGIN = 0.005      # m kept beyond half a finger's width between its centre and a wall or content
CONTENT_RISE = 0.015       # m above the inner floor: points higher than this are contents
SPOT_GRID = 9              # spots per side of the inner floor grid
CONTENT_GAP = 0.01         # m beyond the held object's half side a spot keeps from contents
PUT_SPAN = 0.71            # of a footprint radius: a square's half side (half diagonal x 1/sqrt 2)
ROUND_WALL = 0.015         # m inside a round container's footprint circle where its wall is


ROUND_SHAPES = ("cylinder", "bowl", "circular")


def is_round(container: PerceivedObject) -> bool:
    """A bowl or bucket (as its shape reads): spots and walls follow the circle its footprint
    rectangle inscribes, whose corners are outside the container."""
    shape = container.labels.get("shape") or {}
    return bool(shape) and max(shape, key=shape.get) in ROUND_SHAPES


def spots_in_container(dest: InContainer, held_radius: float, context: SkillContext) -> list[Spot]:
    """Spots on the container's inner floor, freest first.

    Contents are the perceived objects standing inside its footprint, plus any of the
    container's own points inside the walls that rise above its floor (an object segmented
    together with the box). A grid over the floor (inside the inscribed circle for a round
    container) is ranked by clearance from them, so a second object goes beside the first
    instead of onto it; among spots free enough the one nearest a wall comes first, and of those
    the one snuggest to what is there, which leaves room for the next object (a centred first
    block leaves a round bucket no room for a second). ``PutDown`` then prefers a heading whose
    jaws can open fully there (along the wall, not towards it).
    """
    fp = footprint(dest.container)
    name = dest.label or describe(dest.container)
    half_l = 0.5 * fp.length - WALL_MARGIN - held_radius
    half_w = 0.5 * fp.width - WALL_MARGIN - held_radius
    if min(0.5 * fp.length, 0.5 * fp.width) - 0.01 < held_radius + 0.01:
        raise NoPlace(f"It doesn't fit in {name}.")
    floor = bottom_z(dest.container) + 0.01
    u = np.array([math.cos(fp.yaw), math.sin(fp.yaw)])
    v = np.array([-u[1], u[0]])
    pts = np.asarray(dest.container.points, float).reshape(-1, 3)
    rel = pts[:, :2] - fp.centre
    round_ = is_round(dest.container)
    if round_:                                     # a round wall's inside face is no content
        inner = ((rel @ u) / (0.5 * fp.length - ROUND_WALL)) ** 2 + ((rel @ v) / (0.5 * fp.width - ROUND_WALL)) ** 2 < 1
    else:
        inner = (np.abs(rel @ u) < 0.5 * fp.length - 0.008) & (np.abs(rel @ v) < 0.5 * fp.width - 0.008)
    contents = pts[inner & (pts[:, 2] > floor + CONTENT_RISE), :2]
    for r in context.puts:                         # what it put there itself (a tall bucket hides it)
        rel_r = r.xy - fp.centre
        if abs(rel_r @ u) < 0.5 * fp.length and abs(rel_r @ v) < 0.5 * fp.width:
            t = np.linspace(0, 2 * math.pi, 12, endpoint=False)
            disk = r.xy + PUT_SPAN * r.radius * np.column_stack([np.cos(t), np.sin(t)])
            contents = np.vstack([contents, r.xy[None, :], disk])
    for o in dest.others:                          # objects perceived apart from the container
        if o.segment != dest.container.segment:
            rel_o = np.asarray(o.centroid, float)[:2] - fp.centre
            if abs(rel_o @ u) < 0.5 * fp.length and abs(rel_o @ v) < 0.5 * fp.width:
                contents = np.vstack([contents, np.asarray(o.points, float).reshape(-1, 3)[:, :2]])
    steps_l = np.linspace(-max(half_l, 0.0), max(half_l, 0.0), SPOT_GRID)
    steps_w = np.linspace(-max(half_w, 0.0), max(half_w, 0.0), SPOT_GRID)
    ab = [(a, b) for a in steps_l for b in steps_w
          if not round_ or (a / max(half_l, 1e-6)) ** 2 + (b / max(half_w, 1e-6)) ** 2 <= 1 + 1e-9]
    grid = np.array([fp.centre + a * u + b * v for a, b in ab])
    if len(contents):
        clearance = np.min(np.linalg.norm(grid[:, None, :] - contents[None, ::7, :], axis=2), axis=1)
    else:
        clearance = np.full(len(grid), np.inf)
    centrality = np.linalg.norm(grid - fp.centre, axis=1)
    enough = np.minimum(clearance, PUT_SPAN * held_radius + CONTENT_GAP)   # free enough, near a wall, snug:
    order = np.lexsort((np.round(clearance, 3), -np.round(centrality, 3), -enough))   # room for the next
    il, iw = 0.5 * fp.length - 0.008, 0.5 * fp.width - 0.008            # inner wall faces
    if round_:                                                          # a bowl's or bucket's wall
        ring = [fp.centre + il * math.cos(t) * u + iw * math.sin(t) * v for t in np.linspace(0, 2 * math.pi, 64)]
    else:
        ring = [fp.centre + a * u + b * v for a in np.arange(-il, il + 1e-9, 0.01) for b in (-iw, iw)]
        ring += [fp.centre + a * u + b * v for b in np.arange(-iw, iw + 1e-9, 0.01) for a in (-il, il)]
    keep = np.vstack([np.array(ring), contents[::3]]) if len(contents) else np.array(ring)
    return [Spot(grid[i], floor, f"in {name}", keep) for i in order]


def spots_on_ground(dest: OnGround, held_radius: float, context: SkillContext) -> list[Spot]:
    """Free ground spots in the asked direction, nearest first (raises NoPlace if none)."""
    gap = context.config.skills.place_gap
    far = context.config.skills.spot_search_radius
    obstacles = [_circle(o) for o in dest.others]
    objs = list(dest.others) + ([dest.landmark] if dest.landmark is not None else [])
    ground = min((bottom_z(o) for o in objs), default=0.0)
    ground = min(ground, 0.0) if abs(ground) < 0.02 else ground
    if dest.landmark is not None:
        obstacles.append(_circle(dest.landmark))
    candidates: list[tuple[np.ndarray, str]] = []
    if dest.landmark is not None:
        lc, lr = _circle(dest.landmark)
        lname = dest.label or describe(dest.landmark)
        relations = [dest.relation] if dest.relation else ["right", "left", "in_front_of", "behind"]
        for rel in relations:
            u = np.array(DIRECTIONS[rel])
            v = np.array([-u[1], u[0]])
            d0 = lr + held_radius + gap + 1e-6
            for d in np.arange(d0, d0 + far, 0.02):
                for lateral in (0.0, 0.03, -0.03, 0.06, -0.06):
                    if abs(lateral) <= 0.5 * d:
                        candidates.append((lc + u * d + v * lateral, f"{PHRASES[rel]} {lname}"))
        where = f"{PHRASES[dest.relation]} {lname}" if dest.relation else f"near {lname}"
    else:
        anchor = np.array(REGIONS.get(dest.region or "center", REGIONS["center"]))
        xs = np.arange(WORKSPACE_X[0], WORKSPACE_X[1] + 1e-9, 0.02)
        ys = np.arange(WORKSPACE_Y[0], WORKSPACE_Y[1] + 1e-9, 0.02)
        grid = np.array([(x, y) for x in xs for y in ys])
        grid = grid[np.argsort(np.linalg.norm(grid - anchor, axis=1), kind="stable")]
        phrase = REGION_PHRASES.get(dest.region or "", "on the ground")
        candidates = [(g, phrase) for g in grid]
        where = phrase
    spots = []
    for xy, phrase in candidates:
        if not _inside_workspace(xy):
            continue
        if all(np.linalg.norm(xy - c) >= r + held_radius + gap for c, r in obstacles):
            spots.append(Spot(np.asarray(xy, float), ground, phrase))
    if not spots:
        raise NoPlace(f"There is no free place {where}.")
    return spots


def spots_at(dest: AtSpot, held_radius: float, context: SkillContext) -> list[Spot]:
    xyz = np.asarray(dest.xyz, float)
    return [Spot(xyz[:2].copy(), float(xyz[2]), dest.phrase)]


DESTINATIONS: dict[type, Callable[..., list[Spot]]] = {
    OnObject: spots_on_object, InContainer: spots_in_container, OnGround: spots_on_ground, AtSpot: spots_at}


class PutDown(Skill):
    """Put the held object at ``dest``."""

    max_spot_trials = 6        # candidate spots planned before giving up as unreachable

    def __init__(self, dest: Destination, stage: str = "put") -> None:
        """``stage`` names this put for fault injection ("put", or "return" putting it back)."""
        if type(dest) not in DESTINATIONS:
            raise TypeError(f"PutDown needs one of {', '.join(t.__name__ for t in DESTINATIONS)}, got {dest!r}")
        self.dest = dest
        self.stage = stage
        self.plan: ColumnPlan | None = None
        self.spot: Spot | None = None
        self.release: float | None = None    # jaw opening (m) that lets go at the spot (None: fully)

    def check(self, context: SkillContext) -> SkillResult | None:
        arm = context.arm
        if arm.held_body is None:
            return SkillResult(Status.EMPTY_HAND, "My hand is empty.")
        return self.plan_for(context, arm.held_info, arm.opening())

    def plan_for(self, context: SkillContext, info: HoldInfo | None, held_width: float) -> SkillResult | None:
        """Choose the spot and plan every pose for an object held as ``info`` with the jaws
        ``held_width`` apart; used by ``check`` and, before a pick, by ``preflight_move``."""
        arm, cfg = context.arm, context.config
        below = info.below_tcp if info is not None else 0.03
        radius = info.radius if info is not None else 0.04
        try:
            spots = DESTINATIONS[type(self.dest)](self.dest, radius, context)
        except NoPlace as e:
            why = str(e)
            if why.startswith("It ") and info is not None and info.label not in ("", "it"):
                why = f"{info.label[0].upper()}{info.label[1:]} {why[3:]}"
            return SkillResult(Status.NO_PLACE, why)
        yaw0 = info.yaw if info is not None else 0.0    # keep the heading it was picked up with,
        narrow = held_width + RELEASE_OPENING           # or turn it a quarter if the fingers fit better
        g = arm.geometry
        full, thick, need = 2 * g.finger_stroke, g.finger_size[0], 0.5 * g.finger_size[1] + FINGER_MARGIN

        def clear(spot: Spot, yaw: float, opening: float) -> bool:
            return finger_clearance(spot, yaw, opening, thick) >= need

        pairs = [(sp, yaw0 + t) for sp in spots
                 for t in ((0.0, 0.5 * math.pi) if sp.keep_clear is not None else (0.0,))]
        pairs = [pr for pr in pairs if clear(pr[0], pr[1], narrow)] or \
            sorted(pairs, key=lambda pr: -finger_clearance(pr[0], pr[1], narrow, thick))
        pairs.sort(key=lambda pr: not clear(pr[0], pr[1], full))   # stable: jaws that can open wide first
        # (a finger opened only a little next to a wall pinched the block against it and carried it off)
        for spot, yaw in pairs[: self.max_spot_trials]:
            self.release = max((w for w in (full, narrow + 0.03, narrow) if clear(spot, yaw, w)), default=narrow)
            z_tcp = spot.bottom + below + cfg.skills.place_drop
            z_via = max(cfg.skills.transit_height, z_tcp + cfg.skills.approach_height)
            try:
                self.plan = plan_column(arm, spot.xy, z_tcp, z_via, yaw)
                self.spot = spot
                return None
            except UnreachableError:
                continue
        return SkillResult(Status.UNREACHABLE, f"I can't reach the place {spots[0].phrase}.")

    def execute(self, context: SkillContext) -> SkillResult:
        arm, world = context.arm, context.world
        plan, spot = self.plan, self.spot
        assert plan is not None and spot is not None, "check() plans before execute()"
        body = arm.held_body
        name = arm.held_info.label if arm.held_info is not None else "it"
        radius = arm.held_info.radius if arm.held_info is not None else 0.04
        try:
            try:
                reached = run_down(arm, plan, lambda: resting(arm, body), context.faults, self.stage)
            except UnreachableError:                  # a plan that failed on the way: still holding it
                arm.home()
                return SkillResult(Status.UNREACHABLE, f"I found no way down to the place {spot.phrase}.", body=body)
            arm.open_gripper(self.release)          # releases the constraint first; as wide as the
            touch = arm.grasp_report()              # walls and contents allow, wider if a pad still
            if body in touch.left or body in touch.right:   # touches it (pinched against a wall by
                arm.open_gripper()                  # one finger, it would be carried up)
            run_up(arm, plan, reached)
            if _carried(arm, body):                 # wedged on a pad as the hand rose: take it back
                try:                                # down, open fully, rise again
                    reached = run_down(arm, plan, lambda: resting(arm, body), context.faults, self.stage)
                    arm.open_gripper()
                    run_up(arm, plan, reached)
                except UnreachableError:
                    pass                            # reported below: it is still on a pad
                if _carried(arm, body):
                    arm.home()
                    return SkillResult(Status.FAILURE, f"{_clause_name(name)} stuck to my fingers as I let go of it "
                                       f"{spot.phrase}.", body=body)
            arm.home()
            arm.open_gripper()
            if not settle_quietly(world, body):
                return SkillResult(Status.FAILURE, f"I put {name} {spot.phrase}, but it was still moving "
                                   f"{world.config.world.settle_max_steps * world.config.world.time_step:.0f} s later.",
                                   body=body, position=np.array([spot.xy[0], spot.xy[1], spot.bottom]))
        except SimulationError as e:
            return SkillResult(Status.FAILURE, f"Something went wrong while putting {name} down: {e}.", body=body)
        where = np.array([spot.xy[0], spot.xy[1], spot.bottom])
        if isinstance(self.dest, InContainer):
            context.puts.append(PutRecord(np.array(spot.xy, float), radius))
        return SkillResult(Status.SUCCESS, f"I put {name} {spot.phrase}.", body=body, position=where)
