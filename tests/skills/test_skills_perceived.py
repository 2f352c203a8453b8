"""The paper's Fig. 11 block sequence with the robot's own perception (Kinect render -> segments),
targets chosen by scene id as a grounding step would: every skill acts on perceived geometry."""
from __future__ import annotations

import numpy as np
import pytest

from perception.pipeline import Perceiver
from robot.kinect import Kinect
from robot.scene import load_scene
from robot.sim.scene import build_scene
from skill_helpers import pose_of
from skills import OnGround, OnObject, PickUp, PutDown


@pytest.mark.slow
def test_figure_11_sequence_on_perceived_objects(world, context, config):
    build_scene(world, load_scene(config.resolve("scenes/figure10b.yaml")))
    context.arm.home()
    kinect, perceiver = Kinect(world), Perceiver(config)

    def look():
        return perceiver.perceive(kinect.capture(world.rng), attributes=False)

    def obj(percept, sid):
        o = percept.by_id(sid)
        assert o is not None, f"{sid} not perceived"
        return o

    truth = {sid: pose_of(world, uid)[0] for sid, uid in world.objects.items()}
    pc = look()
    assert PickUp(obj(pc, "o1"), others=pc.objects).run(context).ok               # red block on the stack
    pc = look()
    assert PutDown(OnObject(obj(pc, "o2"))).run(context).ok                       # on the rightmost green
    pc = look()
    assert PickUp(obj(pc, "o3"), others=pc.objects).run(context).ok               # the yellow block
    pc = look()
    res = PutDown(OnGround(obj(pc, "o5"), "in_front_of", others=pc.objects)).run(context)
    assert res.ok                                                                 # ground in front of blue
    pc = look()
    assert PickUp(obj(pc, "o5"), others=pc.objects).run(context).ok               # the blue block
    pc = look()
    assert PutDown(OnObject(obj(pc, "o4"))).run(context).ok                       # on the leftmost red

    now = {sid: pose_of(world, uid)[0] for sid, uid in world.objects.items()}
    on = lambda a, b: np.linalg.norm(now[a][:2] - now[b][:2]) < 0.02 and now[a][2] == pytest.approx(now[b][2] + 0.05, abs=0.006)
    assert on("o1", "o2") and on("o5", "o4")
    assert now["o3"][2] == pytest.approx(0.025, abs=0.004) and now["o3"][1] < now["o4"][1] - 0.0
    assert now["o3"][1] < truth["o5"][1] - 0.05 and abs(now["o3"][0] - truth["o5"][0]) < 0.05
    for sid in ("o2", "o4", "o6"):                                                # the rest did not move
        assert np.linalg.norm(now[sid] - truth[sid]) < 0.01
