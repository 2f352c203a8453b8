"""A dialog turn on the replay body with the simulator unavailable (issue 21 items 1 and 2).

The frame is recorded through the simulator first (robot.replay.record over a robot.sim body);
then a subprocess whose import system refuses pybullet imports the skills, perception, the tasks
and the dialog, and talks about the recorded frame: real perception (the trained attribute
models), grounding and the answerers, nothing simulated.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[3]
SCENE = REPO / "tests" / "dialogs" / "scenes" / "two_red.yaml"

# Everything the issue names as simulator-free; tasks.simrun is the tasks' sim level (it builds
# robot.sim bodies) and is left out on purpose.
MODULES = ["skills", "skills.pick", "skills.place", "skills.preflight", "perception.pipeline", "perception.training",
           "perception.attributes", "tasks", "tasks.replay", "tasks.generalisation", "tasks.library",
           "assistant.dialog.session", "assistant.dialog.manager", "assistant.dialog.conversation",
           "assistant.dialog.soak", "assistant.web.frames", "robot.body", "robot.replay.body"]

CHILD = r'''
import importlib, json, sys

class NoSimulator:
    """Refuses the physics engine: any import of it fails as on a machine without it."""
    def find_spec(self, name, path=None, target=None):
        if name.split(".")[0] in ("pybullet", "pybullet_data", "pybullet_utils"):
            raise ImportError(f"{name} is unavailable in this test")
        return None

sys.meta_path.insert(0, NoSimulator())
args = json.loads(sys.argv[1])
for m in args["modules"]:
    importlib.import_module(m)

from pathlib import Path
from assistant.dialog.session import Session
from robot.config import load_config
from robot.replay.body import ReplayBodyFactory

config = load_config()
out = {}
with Session(config, tasks_path=Path(args["tmp"]) / "tasks.yaml",
             body_factory=ReplayBodyFactory(config, Path(args["recording"]))) as s:
    s.load_spec(None)
    turn = s.handle("what is to the left of the green block in the front?")
    out["reply"] = turn.reply
    out["named"] = [o.centroid.tolist() for o in (turn.answer.objects if turn.answer else [])]
    out["percept"] = len(s.body.last_percept.objects)
    out["segmentation_ms"] = s.body.last_percept.timing_ms.get("segmentation", 0.0)
    out["command"] = s.handle("pick up the red block on the right").reply
    out["holding"] = s.holding()
out["engine_loaded"] = sorted(m for m in sys.modules if m.split(".")[0].startswith("pybullet"))
print("RESULT " + json.dumps(out))
'''


@pytest.mark.slow
def test_dialog_turn_on_a_recorded_frame_without_the_simulator(config, tmp_path):
    from robot.replay.record import record
    from robot.scene import load_scene
    from robot.sim.body import sim_body

    body = sim_body(config, load_scene(SCENE))
    try:
        truth = {k: v.position.copy() for k, v in body.truth.true_state().items()}
        record(body, tmp_path / "rec", frames=1)
    finally:
        body.close()
    args = {"modules": MODULES, "recording": str(tmp_path / "rec"), "tmp": str(tmp_path)}
    env = dict(os.environ, ROBOT_ASSISTANT_HOME=str(REPO), MPLBACKEND="Agg")
    proc = subprocess.run([sys.executable, "-c", CHILD, json.dumps(args)], cwd=REPO, env=env,
                          capture_output=True, text=True, timeout=900)
    assert proc.returncode == 0, proc.stderr[-3000:]
    line = next(x for x in proc.stdout.splitlines() if x.startswith("RESULT "))
    out = json.loads(line[len("RESULT "):])
    assert out["engine_loaded"] == []
    assert out["percept"] == 5 and out["segmentation_ms"] > 0          # real perception ran on the frame
    assert "red block" in out["reply"].lower(), out["reply"]
    # the object named is r1 (the red block on the left of g1), not r2 or anything else
    assert len(out["named"]) == 1, out
    named = np.asarray(out["named"][0])[:2]
    nearest = min(truth, key=lambda k: float(np.linalg.norm(truth[k][:2] - named)))
    assert nearest == "r1" and float(np.linalg.norm(truth["r1"][:2] - named)) < 0.03, (nearest, named)
    # a command is answered with the replay's reason; nothing pretends to move
    assert "cannot move" in out["command"] and out["holding"] is None, out["command"]
