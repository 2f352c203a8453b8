"""Write questions.yaml of the tuning question corpus and check every hand-written answer.

Every entry below is written by hand: the question as a person would type it and the expected
answer. Next to each answer (``chk=``) the same answer is computed from the scene coordinates
by ../qgeometry.py (positions, sizes, stacks, contents, volumes, angles); the build stops on a
disagreement or a near tie. Run from the repository root:

    .venv/bin/python tests/data/questions/tune/build_corpus.py

Nothing here reads or runs the robot's question answering.
"""
from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from qgeometry import (attribute, between, bigger, closer, container_of, contents, everything,  # noqa: E402
                       is_related, load_scenes, next_to, none_of, on_top, related, same_color, sel,
                       stacks, taller, the, top_of_stack)
from qwriter import Corpus  # noqa: E402

SC = load_scenes(HERE / "scenes")
C = Corpus(SC, "t", "Tuning question corpus")
q = C.q


def size_of_stack(S, bottom):
    return len([j for j in S if S[j]["root"] == bottom])


# ---------------------------------------------------------------------------------- lunch
s = "lunch.yaml"
S = SC[s]
q(s, "contents", "what is in the green bowl", objects=["w1a", "w1b"], chk=contents(S, the(S, "bowl")))
q(s, "contents", "what's been put in the brown box?", objects=["x1a"], chk=contents(S, the(S, "box")))
q(s, "which_container", "which container holds the pear?", object="w1", chk=container_of(S, the(S, "pear")))
q(s, "which_container", "what is the orange inside of", object="x1", chk=container_of(S, the(S, "orange")))
q(s, "where", "where can i find the apple?", object="w1a", chk=the(S, "apple"))
q(s, "attribute", "tell me the color of the mug", value="red", chk=attribute(S, the(S, "mug"), "color"))
q(s, "attribute", "what material is the mug", value="metal", chk=attribute(S, the(S, "mug"), "material"))
q(s, "attribute", "what is the white object called?", value="cup", chk=attribute(S, the(S, color="white"), "name"))
q(s, "compare", "does the bottle stand taller than the mug", yes=True, chk=taller(S, the(S, "bottle"), the(S, "mug")))
q(s, "compare", "is the pear larger than the apple?", yes=True, chk=bigger(S, the(S, "pear"), the(S, "apple")))
q(s, "count", "how many containers can you see?", count=2, chk=len(sel(S, where=lambda o: o["container"])))
q(s, "count", "how many things does the green bowl hold", count=2, chk=len(contents(S, the(S, "bowl"))))
q(s, "relation", "what is left of the can?", some_of=["c1", "m1", "t1", "w1", "w1a", "w1b"],
  chk=related(S, the(S, "can"), "left"))
q(s, "exists", "is there an orange in the bowl?", yes=False,
  chk=any(S[i]["name"] == "orange" for i in contents(S, the(S, "bowl"))))
q(s, "see", "list all the objects you can see", objects=everything(S), chk=everything(S))
q(s, "holding", "what's in your gripper?", holding="m1", objects=["m1"], chk=["m1"])
q(s, "abilities", "what are you capable of?", kind="abilities")

# --------------------------------------------------------------------------------- towers
s = "towers.yaml"
S = SC[s]
blk = lambda c: the(S, "block", color=c)  # noqa: E731
q(s, "on_top", "what is on the green block?", objects=["r1"], chk=on_top(S, blk("green")))
q(s, "on_top", "which block is on the red block", objects=["y1"], chk=on_top(S, blk("red")))
q(s, "on_top", "what rests on the black block?", objects=[], chk=on_top(S, blk("black")))
q(s, "on_top", "what's on top of the stack of two", objects=["e1"],
  chk=[top_of_stack(S, next(b for b in stacks(S) if size_of_stack(S, b) == 2))])
q(s, "on_top", "what is on the brown block", refuse=True, chk=none_of(S, "block", color="brown"))
q(s, "exists", "is there something on the blue block", yes=True, chk=bool(on_top(S, blk("blue"))))
q(s, "exists", "does the yellow block have a block on it?", yes=False, chk=bool(on_top(S, blk("yellow"))))
q(s, "count", "how many towers are there?", count=2, chk=len(stacks(S)))
q(s, "where", "the red block, where is it?", object="r1", chk=blk("red"))
q(s, "where", "can you tell me where the pink cup is", object="u1", chk=the(S, "cup"))
q(s, "attribute", "what kind of shape does the black block have", value="triangular", chk=attribute(S, blk("black"), "shape"))
q(s, "attribute", "which color is the block on top of the blue one?", value="white",
  chk=attribute(S, on_top(S, blk("blue"))[0], "color"))
q(s, "attribute", "what's the cup made from", value="plastic", chk=attribute(S, the(S, "cup"), "material"))
q(s, "attribute", "would you say the purple block is big or small?", value="big", chk=attribute(S, blk("purple"), "size"))
q(s, "compare", "is the purple block larger than the orange block", yes=True,
  chk=bigger(S, blk("purple"), blk("orange")))
q(s, "compare", "is the cup shorter than the purple block?", yes=False, chk=not taller(S, the(S, "cup"), blk("purple")))
q(s, "relation", "what is behind the blue block?", some_of=["o1", "p1", "u1"], chk=related(S, blk("blue"), "behind"))
q(s, "relation", "what is between the tower of three and the tower of two", objects=[],
  chk=between(S, next(b for b in stacks(S) if size_of_stack(S, b) == 3),
              next(b for b in stacks(S) if size_of_stack(S, b) == 2)))
q(s, "holding", "are you carrying anything?", holding="y1", yes=True, chk=True)
q(s, "holding", "which object are you holding", objects=[], chk=[])
q(s, "see", "list the things in front of you", objects=everything(S), chk=everything(S))
q(s, "abilities", "what tasks can you do", kind="abilities")

# -------------------------------------------------------------------------------- storage
s = "storage.yaml"
S = SC[s]
box = lambda c: the(S, "box", color=c)  # noqa: E731
q(s, "contents", "what is inside the red box", objects=["x1a", "x1b"], chk=contents(S, box("red")))
q(s, "contents", "what has the white box got in it?", objects=[], chk=contents(S, box("white")))
q(s, "contents", "show me what's in the bucket", objects=["q1a"], chk=contents(S, the(S, "bucket")))
q(s, "contents", "what is in the yellow box?", refuse=True, chk=none_of(S, "box", color="yellow"))
q(s, "which_container", "which box contains the tape?", object="x1", chk=container_of(S, the(S, "tape")))
q(s, "which_container", "what's the mug in", object="w1", chk=container_of(S, the(S, "mug")))
q(s, "which_container", "in which container is the can?", object="q1", chk=container_of(S, the(S, "can")))
q(s, "exists", "does the white box have anything in it?", yes=False, chk=bool(contents(S, box("white"))))
q(s, "exists", "does the bowl have a mug in it", yes=True,
  chk=any(S[i]["name"] == "mug" for i in contents(S, the(S, "bowl"))))
q(s, "count", "how many objects are in the red box", count=2, chk=len(contents(S, box("red"))))
q(s, "where", "where's the yellow tape located?", object="x1b", chk=the(S, "tape", color="yellow"))
q(s, "attribute", "what's the bag made from?", value="fabric", chk=attribute(S, the(S, "bag"), "material"))
q(s, "compare", "is the bag closer to me than the white box?", yes=True,
  chk=closer(S, the(S, "bag"), box("white"), to="speaker"))
q(s, "relation", "what is beside the bag?", some_of=["w1", "w1a"], chk=next_to(S, the(S, "bag")))
q(s, "see", "name everything you see", objects=everything(S), chk=everything(S))
q(s, "abilities", "what things can you do for me?", kind="abilities")

# ---------------------------------------------------------------------------------- mixed
s = "mixed.yaml"
S = SC[s]
q(s, "relation", "what sits between the banana and the bottle", objects=["k1"],
  chk=between(S, the(S, "banana"), the(S, "bottle")))
q(s, "relation", "which things are in front of the tape?", some_of=["j1", "k1", "n1", "t1"], chk=related(S, the(S, "tape"), "front"))
q(s, "relation", "is the bucket to the left of the tape?", yes=False,
  chk=is_related(S, the(S, "bucket"), the(S, "tape"), "left"))
q(s, "relation", "what's on my left side of the blue block", objects=["t1"],
  chk=related(S, the(S, "block", color="blue"), "left", frame="speaker"))
q(s, "count", "how many things are on the table", count=8, chk=len(S))
q(s, "count", "how many green things can you see?", count=2, chk=len(sel(S, color="green")))
q(s, "count", "how many cups do we have", count=0, chk=len(sel(S, "cup")))
q(s, "attribute", "what is the yellow object?", value="banana", chk=attribute(S, the(S, color="yellow"), "name"))
q(s, "attribute", "what colr is the tape", value="brown", typo=True, chk=attribute(S, the(S, "tape"), "color"))
q(s, "attribute", "tell me what the bottle is made of", value="glass", chk=attribute(S, the(S, "bottle"), "material"))
q(s, "where", "where has the green apple been put", object="q1a", chk=the(S, "apple", color="green"))
q(s, "where", "do you know where the mug is?", refuse=True, chk=none_of(S, "mug"))
q(s, "which_container", "which container is the apple in?", object="q1", chk=container_of(S, the(S, "apple")))
q(s, "compare", "is the jar closer to you than the red block?", yes=True,
  chk=closer(S, the(S, "jar"), the(S, "block", color="red"), to="robot"))
q(s, "compare", "does the red block have the same color as the blue block?", yes=False,
  chk=same_color(S, the(S, "block", color="red"), the(S, "block", color="blue")))
q(s, "exists", "is there an apple in the bucket?", yes=True,
  chk=any(S[i]["name"] == "apple" for i in contents(S, the(S, "bucket"))))
q(s, "on_top", "what is on the blue block", objects=[], chk=on_top(S, the(S, "block", color="blue")))
q(s, "see", "can you describe what's in front of you?", objects=everything(S), chk=everything(S))
q(s, "holding", "do you have something in your hand?", yes=False, chk=False)
q(s, "holding", "what object is in your gripper right now", holding="a1", objects=["a1"], chk=["a1"])
q(s, "abilities", "how can you help me", kind="abilities")

if __name__ == "__main__":
    C.write(HERE, minimum={f: 5 for f in ("contents", "exists", "count", "where", "on_top", "relation",
                                          "which_container", "attribute", "compare")}
            | {"holding": 4, "see": 3, "abilities": 3})
