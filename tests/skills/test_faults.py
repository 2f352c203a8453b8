"""Injected faults through the whole robot (dialog, full perception, skills, pybullet): a grasp
that slips, an IK failure mid-plan, a perception frame that loses an object, and a put whose
destination was pushed while the robot carried. Each checks the reply and the final state.

Faults come from an explicit, seeded ``FaultPlan`` passed to the session (skills/faults.py)."""
from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from assistant.dialog.session import Session
from robot.state import inside, on_ground
from skills import FaultPlan

SCENE = Path(__file__).resolve().parents[2] / "tests" / "dialogs" / "scenes" / "two_red.yaml"


def _session(config, tmp_path, faults: FaultPlan) -> Session:
    s = Session(config, tasks_path=tmp_path / "tasks.yaml", faults=faults)
    s.load_scene(SCENE)
    return s


def _shift(before, after, sid) -> float:
    return float(np.linalg.norm(after[sid].position - before[sid].position))


@pytest.mark.slow
def test_a_grasp_that_slips_leaves_the_block_where_it_was(config, tmp_path):
    faults = FaultPlan(slip={0})
    with _session(config, tmp_path, faults) as s:
        before = s.true_state()
        reply = s.handle("pick up the red block on the left").reply
        assert "slipped out of my gripper" in reply and faults.fired == ["slip: pick 0"]
        after = s.true_state()
        assert s.holding() is None and s.body.held is None
        assert _shift(before, after, "r1") < 0.01 and on_ground(after["r1"])
        assert all(_shift(before, after, k) < 0.002 for k in before if k != "r1")
        assert s.handle("pick up the red block on the left").reply.startswith("OK")   # the next try works
        assert s.holding() == "r1"


@pytest.mark.slow
def test_an_ik_failure_mid_plan_puts_the_block_back(config, tmp_path):
    faults = FaultPlan(ik={"put": {0}})
    with _session(config, tmp_path, faults) as s:
        before = s.true_state()
        reply = s.handle("move the red block on the left into the white box").reply
        assert faults.fired == ["ik: put plan 0"]
        assert reply.startswith("I picked up the leftmost red block, but I found no way down to the place in the white box") \
            and reply.endswith("so I put the leftmost red block back where it was."), reply
        after = s.true_state()
        assert s.holding() is None and s.body.held is None
        assert _shift(before, after, "r1") < 0.01 and on_ground(after["r1"])
        assert all(_shift(before, after, k) < 0.002 for k in before if k != "r1")


@pytest.mark.slow
def test_a_frame_that_loses_an_object(config, tmp_path):
    faults = FaultPlan(lose={0: "b1", 2: "b1"})
    with _session(config, tmp_path, faults) as s:
        before = s.true_state()
        reply = s.handle("where is the white box").reply                  # frame 0: no box in it
        assert "box" in reply and "see no" in reply, reply
        reply = s.handle("move the red block on the left into the white box").reply   # frame 2: after the pick
        assert faults.fired == ["lose: b1 in frame 0", "lose: b1 in frame 2"]
        assert reply == ("I picked up the leftmost red block, but I can't see the white box any more, "
                         "so I put the leftmost red block back where it was."), reply
        after = s.true_state()
        assert s.holding() is None and _shift(before, after, "r1") < 0.01 and on_ground(after["r1"])


@pytest.mark.slow
def test_a_put_whose_destination_was_pushed_follows_it(config, tmp_path):
    faults = FaultPlan(displace={0: ("b1", -0.10, 0.0)})
    with _session(config, tmp_path, faults) as s:
        reply = s.handle("move the red block on the left into the white box").reply
        assert faults.fired == ["displace: b1 by (-0.10, +0.00) m after pick 0"]
        assert reply == "OK, I put the leftmost red block in the white box.", reply
        after = s.true_state()
        assert after["b1"].position[0] == pytest.approx(-0.15, abs=0.01)
        assert s.holding() is None and inside(after["r1"], after["b1"])
