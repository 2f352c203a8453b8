"""Write questions.yaml of the held-out question corpus and check every hand-written answer.

Every entry below is written by hand: the question as a person would type it and the expected
answer. Next to each answer (``chk=``) the same answer is computed from the scene coordinates
by ../qgeometry.py (positions, sizes, stacks, contents, volumes, angles); the build stops on a
disagreement or a near tie. Run from the repository root:

    .venv/bin/python tests/data/questions/heldout/build_corpus.py

Nothing here reads or runs the robot's question answering.
"""
from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from qgeometry import (FRUIT, attribute, between, bigger, closer, container_of, contents,  # noqa: E402
                       everything, extreme, is_related, load_scenes, next_to, none_of, on_top, related,
                       same_color, sel, stacks, taller, the, top_of_stack)
from qwriter import Corpus  # noqa: E402

SC = load_scenes(HERE / "scenes")
C = Corpus(SC, "h", "Held-out question corpus")
q = C.q


def floor(o):
    return o["floor"]


# ------------------------------------------------------------------------------ breakfast
s = "breakfast.yaml"
S = SC[s]
bowl = the(S, "bowl")
q(s, "contents", "what's inside the bowl?", objects=["b1a", "b1b"], chk=contents(S, bowl))
q(s, "which_container", "what container is the orange sitting in", object="b1",
  chk=container_of(S, the(S, "orange")))
q(s, "where", "where is the banana lying", object="n1", chk=the(S, "banana"))
q(s, "attribute", "what colour's the mug", value="blue", chk=attribute(S, the(S, "mug"), "color"))
q(s, "attribute", "do you know what the bottle is made of?", value="glass",
  chk=attribute(S, the(S, "bottle"), "material"))
q(s, "compare", "is the cup taller than the bottle?", yes=False, chk=taller(S, the(S, "cup"), the(S, "bottle")))
q(s, "compare", "is the mug closer to you than the jar", yes=True,
  chk=closer(S, the(S, "mug"), the(S, "jar"), to="robot"))
q(s, "count", "how many pieces of fruit do you see?", count=3, chk=len(sel(S, FRUIT)))
q(s, "relation", "what's to the right of the mug", some_of=["c1", "t1"], chk=related(S, the(S, "mug"), "right"))
q(s, "exists", "is there any fruit in the bowl", yes=True, chk=any(S[i]["name"] in FRUIT for i in contents(S, bowl)))
q(s, "see", "what's on the table?", objects=everything(S), chk=everything(S))
q(s, "attribute", "what's the brown thing", value="jar", chk=attribute(S, the(S, color="brown"), "name"))
q(s, "exists", "are there any cups on the table?", yes=True, chk=bool(sel(S, "cup")))
q(s, "holding", "what are you holding right now?", holding="c1", objects=["c1"], chk=["c1"])
q(s, "attribute", "what colour is the pear?", refuse=True, chk=none_of(S, "pear"))
q(s, "count", "how many yellow things are there", count=2, chk=len(sel(S, color="yellow")))
q(s, "relation", "what's next to the banana?", some_of=["b1", "b1a", "b1b", "m1"], chk=next_to(S, the(S, "banana")))
q(s, "compare", "is the apple smaller than the orange", yes=True, chk=bigger(S, the(S, "orange"), the(S, "apple")))
q(s, "abilities", "what can you do?", kind="abilities")

# ------------------------------------------------------------------------------ workbench
s = "workbench.yaml"
S = SC[s]
blk = lambda c: the(S, "block", color=c)  # noqa: E731
q(s, "on_top", "what's sitting on the orange block?", objects=["a2"], chk=on_top(S, blk("orange")))
q(s, "on_top", "what is at the top of the tall stack", objects=["a3"],
  chk=[top_of_stack(S, max(stacks(S), key=lambda i: len([j for j in S if S[j]["root"] == i])))])
q(s, "on_top", "what's on the purple block", objects=[], chk=on_top(S, blk("purple")))
q(s, "on_top", "whats stacked on the pink one", objects=["b2"], chk=on_top(S, blk("pink")))
q(s, "on_top", "what's on the gray block?", refuse=True, chk=none_of(S, "block", color="gray"))
q(s, "on_top", "what's on top of the red one", objects=[], chk=on_top(S, blk("red")))
q(s, "exists", "is there a block on the blue block?", yes=False, chk=bool(on_top(S, blk("blue"))))
q(s, "exists", "is anything on top of the white block", yes=True, chk=bool(on_top(S, blk("white"))))
q(s, "count", "how many blocks are there", count=10, chk=len(sel(S, "block")))
q(s, "count", "how many stacks do you see?", count=2, chk=len(stacks(S)))
q(s, "relation", "what's left of the blue block?", some_of=["a1", "a2", "a3", "w1", "w2"],
  chk=related(S, blk("blue"), "left"))
q(s, "relation", "which block is between the green and the yellow ones", objects=["w3"],
  chk=between(S, blk("green"), blk("yellow")))
q(s, "attribute", "what colour is the block on top of the pink block?", value="light blue",
  chk=attribute(S, on_top(S, blk("pink"))[0], "color"))
q(s, "attribute", "what shape is the light blue block", value="cylinder", chk=attribute(S, blk("light blue"), "shape"))
q(s, "attribute", "what's the black block made out of?", value="foam", chk=attribute(S, blk("black"), "material"))
q(s, "where", "where's the white block?", object="a2", chk=blk("white"))
q(s, "holding", "what have you got in your gripper?", holding="w4", objects=["w4"], chk=["w4"])
q(s, "holding", "are you holding something?", yes=False, chk=False)
q(s, "compare", "is the red block the same colour as the green one?", yes=False,
  chk=same_color(S, blk("red"), blk("green")))
q(s, "relation", "from where i'm standing, what's to the left of the yellow block?", objects=["w5"],
  chk=related(S, blk("yellow"), "left", frame="speaker"))
q(s, "see", "what objects are lying around", objects=everything(S), chk=everything(S))

# -------------------------------------------------------------------------------- pantry
s = "pantry.yaml"
S = SC[s]
box = lambda c: the(S, "box", color=c)  # noqa: E731
q(s, "contents", "tell me what's in the brown box", objects=["x1a", "x1b"], chk=contents(S, box("brown")))
q(s, "contents", "whats in the blue box", objects=[], chk=contents(S, box("blue")))
q(s, "contents", "what does the bucket have in it?", objects=["q1a"], chk=contents(S, the(S, "bucket")))
q(s, "contents", "what's in the green box?", refuse=True, chk=none_of(S, "box", color="green"))
q(s, "exists", "is the blue box empty?", yes=True, chk=not contents(S, box("blue")))
q(s, "exists", "is there a pear in the white box", yes=False,
  chk=any(S[i]["name"] == "pear" for i in contents(S, box("white"))))
q(s, "count", "how many things are in the brown box?", count=2, chk=len(contents(S, box("brown"))))
q(s, "count", "how many boxes are there", count=3, chk=len(sel(S, "box")))
q(s, "count", "how many things are in the blue box", count=0, chk=len(contents(S, box("blue"))))
q(s, "which_container", "which box is the tape in?", object="x2", chk=container_of(S, the(S, "tape")))
q(s, "which_container", "where's the can, in which box?", object="x1", chk=container_of(S, the(S, "can")))
q(s, "which_container", "the pear is in which container", object="q1", chk=container_of(S, the(S, "pear")))
q(s, "where", "where is the jar", object="x1b", chk=the(S, "jar"))
q(s, "attribute", "what's the bucket made of?", value="plastic", chk=attribute(S, the(S, "bucket"), "material"))
q(s, "attribute", "what is the red thing in the brown box?", value="can",
  chk=attribute(S, the(S, color="red", where=lambda o: o["inside"] == box("brown")), "name"))
q(s, "relation", "what's behind the white box", some_of=["q1", "q1a", "t1", "x3"], chk=related(S, box("white"), "behind"))
q(s, "compare", "is the bottle taller than the bucket?", yes=True, chk=taller(S, the(S, "bottle"), the(S, "bucket")))
q(s, "see", "what do you see", objects=everything(S), chk=everything(S))
q(s, "holding", "is there anything in your hand?", holding="t1", yes=True, chk=True)
q(s, "abilities", "could you tell me what you're able to do?", kind="abilities")

# ---------------------------------------------------------------------------- fruit stand
s = "fruit_stand.yaml"
S = SC[s]
apple = lambda c: the(S, "apple", color=c)  # noqa: E731
q(s, "count", "how many apples are there?", count=2, chk=len(sel(S, "apple")))
q(s, "count", "how many green things do you see", count=2, chk=len(sel(S, color="green")))
q(s, "attribute", "what colour is the pear", value="yellow", chk=attribute(S, the(S, "pear"), "color"))
q(s, "attribute", "what's that brown thingy?", value="bag", chk=attribute(S, the(S, color="brown"), "name"))
q(s, "attribute", "what is the bag made of", value="paper", chk=attribute(S, the(S, "bag"), "material"))
q(s, "compare", "is the red apple closer to me than the green apple?", yes=False,
  chk=closer(S, apple("red"), apple("green"), to="speaker"))
q(s, "compare", "is the pear bigger than the red apple?", yes=True, chk=bigger(S, the(S, "pear"), apple("red")))
q(s, "where", "where's the banana", object="p4", chk=the(S, "banana"))
q(s, "where", "where is the cup?", refuse=True, chk=none_of(S, "cup"))
q(s, "where", "please tell me where the orange is", object="p3", chk=the(S, "orange"))
q(s, "relation", "what's behind the pear?", some_of=["g1", "p4", "p5"], chk=related(S, the(S, "pear"), "behind"))
q(s, "relation", "looking from my side, what's to the right of the pear?", some_of=["p1", "p4"],
  chk=related(S, the(S, "pear"), "right", frame="speaker"))
q(s, "exists", "is there a banana?", yes=True, chk=bool(sel(S, "banana")))
q(s, "exists", "are there any oranges", yes=True, chk=bool(sel(S, "orange")))
q(s, "exists", "is there a red banana", yes=False, chk=bool(sel(S, "banana", color="red")))
q(s, "holding", "what's in your hand", holding="p3", objects=["p3"], chk=["p3"])
q(s, "see", "what can you see?", objects=everything(S), chk=everything(S))
q(s, "abilities", "what sort of things can you help me with", kind="abilities")

# -------------------------------------------------------------------------------- office
s = "office.yaml"
S = SC[s]
mug = lambda c: the(S, "mug", color=c)  # noqa: E731
q(s, "attribute", "what's the gray mug made of", value="metal", chk=attribute(S, mug("gray"), "material"))
q(s, "attribute", "what shape is the black tape?", value="circular",
  chk=attribute(S, the(S, "tape", color="black"), "shape"))
q(s, "compare", "is the gray mug the same colour as the white mug?", yes=False,
  chk=same_color(S, mug("gray"), mug("white")))
q(s, "contents", "could you tell me what's in the brown box?", objects=["x1a", "x1b"], chk=contents(S, the(S, "box")))
q(s, "which_container", "which box is the yellow block in", object="x1", chk=container_of(S, the(S, "block")))
q(s, "count", "how many rolls of tape are there?", count=2, chk=len(sel(S, "tape")))
q(s, "count", "how many mugs do you see", count=2, chk=len(sel(S, "mug")))
q(s, "where", "where's the silver can", object="s1", chk=the(S, "can", color="silver"))
q(s, "attribute", "what colour is the bottle?", value="blue", chk=attribute(S, the(S, "bottle"), "color"))
q(s, "relation", "what's between the can and the box?", objects=["t1"], chk=between(S, the(S, "can"), the(S, "box")))
q(s, "exists", "is there a block in the box", yes=True, chk=any(S[i]["name"] == "block" for i in contents(S, the(S, "box"))))
q(s, "exists", "is there a cup on the table?", yes=False, chk=bool(sel(S, "cup")))
q(s, "holding", "what are you holding?", objects=[], chk=[])
q(s, "compare", "is the bottle taller than the can", yes=True, chk=taller(S, the(S, "bottle"), the(S, "can")))
q(s, "attribute", "what's the block in the box made of?", value="foam", chk=attribute(S, the(S, "block"), "material"))
q(s, "relation", "what's in front of the bottle?", some_of=["k1", "m1", "m2"],
  chk=related(S, the(S, "bottle"), "front"))
q(s, "abilities", "what do you know how to do?", kind="abilities")
q(s, "see", "what stuff do you see on the table", objects=everything(S), chk=everything(S))

# ------------------------------------------------------------------------- shapes & stacks
s = "shapes_stacks.yaml"
S = SC[s]
blk = lambda c: the(S, "block", color=c)  # noqa: E731
q(s, "attribute", "what shape is the yellow block?", value="arch", chk=attribute(S, blk("yellow"), "shape"))
q(s, "attribute", "what shape is the block on top of the red one", value="triangular",
  chk=attribute(S, on_top(S, blk("red"))[0], "shape"))
q(s, "attribute", "the purple block, what shape is it?", value="circular", chk=attribute(S, blk("purple"), "shape"))
q(s, "on_top", "what's on the blue block?", objects=["s2"], chk=on_top(S, blk("blue")))
q(s, "on_top", "what is on top of the white block", objects=["p2"], chk=on_top(S, blk("white")))
q(s, "on_top", "what's on the yellow arch", objects=[], chk=on_top(S, blk("yellow")))
q(s, "on_top", "what's at the very top of the stack of three blocks?", objects=["s3"],
  chk=[top_of_stack(S, next(i for i in stacks(S) if len([j for j in S if S[j]["root"] == i]) == 3))])
q(s, "compare", "is the orange block bigger than the pink block?", yes=True, chk=bigger(S, blk("orange"), blk("pink")))
q(s, "compare", "is the pink block taller than the cup", yes=False, chk=taller(S, blk("pink"), the(S, "cup")))
q(s, "count", "how many blocks are there?", count=9, chk=len(sel(S, "block")))
q(s, "count", "how many cups", count=1, chk=len(sel(S, "cup")))
q(s, "exists", "is there a block on the black block?", yes=False, chk=bool(on_top(S, blk("black"))))
q(s, "exists", "is there a triangular block", yes=True, chk=bool(sel(S, "block", shape="triangular")))
q(s, "where", "where is the green block?", object="s3", chk=blk("green"))
q(s, "attribute", "is the orange block big or small?", value="big", chk=attribute(S, blk("orange"), "size"))
q(s, "attribute", "is the pink block big or small", value="small", chk=attribute(S, blk("pink"), "size"))
q(s, "relation", "what's to the left of the orange block?", some_of=["d1", "s1", "s2", "s3"],
  chk=related(S, blk("orange"), "left"))
q(s, "holding", "are you holding the black block?", holding="p2", yes=True, chk=True)

# ------------------------------------------------------------------------------- buckets
s = "buckets.yaml"
S = SC[s]
buck = lambda c: the(S, "bucket", color=c)  # noqa: E731
q(s, "which_container", "which bucket is the green apple in?", object="q2",
  chk=container_of(S, the(S, "apple", color="green")))
q(s, "which_container", "which bucket has the can in it", object="q1", chk=container_of(S, the(S, "can")))
q(s, "which_container", "which bucket is the banana in?", refuse=True, chk=none_of(S, "banana"))
q(s, "contents", "what's in the orange bucket?", objects=["q1a", "q1b"], chk=contents(S, buck("orange")))
q(s, "exists", "is there anything in the pink bowl?", yes=False, chk=bool(contents(S, the(S, "bowl"))))
q(s, "contents", "what's in the bowl", objects=[], chk=contents(S, the(S, "bowl")))
q(s, "count", "how many buckets are there?", count=2, chk=len(sel(S, "bucket")))
q(s, "count", "how many apples do you see", count=2, chk=len(sel(S, "apple")))
q(s, "relation", "what's between the two buckets", objects=["y1"], chk=between(S, buck("orange"), buck("silver")))
q(s, "relation", "what is right behind the yellow block?", objects=["w1"],
  chk=related(S, the(S, "block", color="yellow"), "behind", direct=True))
q(s, "where", "where's the red apple?", object="r1", chk=the(S, "apple", color="red"))
q(s, "where", "where is the blue block", object="q1a", chk=the(S, "block", color="blue"))
q(s, "attribute", "what's the silver bucket made of", value="metal", chk=attribute(S, buck("silver"), "material"))
q(s, "compare", "is the orange bucket bigger than the silver one?", yes=True, chk=bigger(S, buck("orange"), buck("silver")))
q(s, "exists", "is there an apple lying on the floor?", yes=True, chk=bool(sel(S, "apple", where=floor)))
q(s, "holding", "what's that in your gripper?", holding="g1", objects=["g1"], chk=["g1"])
q(s, "abilities", "hi robot, what are your skills?", kind="abilities")

# -------------------------------------------------------------------------------- drinks
s = "drinks.yaml"
S = SC[s]
bottles = sel(S, "bottle")
q(s, "compare", "is the green bottle taller than the white one?", yes=True,
  chk=taller(S, the(S, "bottle", color="green"), the(S, "bottle", color="white")))
q(s, "where", "where is the tallest bottle", object="t1", chk=extreme(S, bottles, "height"))
q(s, "attribute", "what's the pink cup made of?", value="paper", chk=attribute(S, the(S, "cup", color="pink"), "material"))
q(s, "attribute", "what colour is the glass cup", value="transparent",
  chk=attribute(S, the(S, "cup", material="glass"), "color"))
q(s, "compare", "is the glass cup closer to me than the green bottle?", yes=False,
  chk=closer(S, the(S, "cup", material="glass"), the(S, "bottle", color="green"), to="speaker"))
q(s, "count", "how many bottles are there", count=2, chk=len(bottles))
q(s, "count", "how many things are made of glass?", count=2, chk=len(sel(S, material="glass")))
q(s, "relation", "what's behind the pink cup?", some_of=["n1", "n2", "t1", "t2"],
  chk=related(S, the(S, "cup", color="pink"), "behind"))
q(s, "relation", "is the mug to the right of the pink cup", yes=True,
  chk=is_related(S, the(S, "mug"), the(S, "cup", color="pink"), "right"))
q(s, "exists", "is there a mug?", yes=True, chk=bool(sel(S, "mug")))
q(s, "holding", "are you holding the red can?", holding="n2", yes=False, chk="n2" == the(S, "can", color="red"))
q(s, "attribute", "what's the black thing?", value="mug", chk=attribute(S, the(S, color="black"), "name"))
q(s, "compare", "is the tall bottle bigger than the mug", yes=True,
  chk=bigger(S, extreme(S, bottles, "height"), the(S, "mug")))
q(s, "see", "what objects are on the table?", objects=everything(S), chk=everything(S))
q(s, "compare", "is the bowl bigger than the mug?", refuse=True, chk=none_of(S, "bowl"))
q(s, "attribute", "whats the botle on the left made of", value="glass", typo=True,
  chk=attribute(S, extreme(S, bottles, "x", biggest=False), "material"))
q(s, "count", "would you tell me how many cans there are please", count=2, chk=len(sel(S, "can")))
q(s, "holding", "what colour is the thing you're holding?", holding="c2", value="pink", chk=attribute(S, "c2", "color"))

# ---------------------------------------------------------------------------------- toys
s = "toys.yaml"
S = SC[s]
blk = lambda c: the(S, "block", color=c)  # noqa: E731
blocks = sel(S, "block")
q(s, "count", "how many blocks are there?", count=12, chk=len(blocks))
q(s, "count", "how many triangular blocks", count=2, chk=len(sel(S, "block", shape="triangular")))
q(s, "count", "how many of the blocks are foam?", count=2, chk=len(sel(S, "block", material="foam")))
q(s, "count", "how many cylinder shaped blocks do you see", count=2, chk=len(sel(S, "block", shape="cylinder")))
q(s, "count", "how many red blocks are there", count=1, chk=len(sel(S, "block", color="red")))
q(s, "count", "how many bananas are there?", count=0, chk=len(sel(S, "banana")))
q(s, "count", "how many blcoks are purple?", count=1, typo=True, chk=len(sel(S, "block", color="purple")))
q(s, "attribute", "what shape is the brown block?", value="triangular", chk=attribute(S, blk("brown"), "shape"))
q(s, "attribute", "what's the purple block made of", value="foam", chk=attribute(S, blk("purple"), "material"))
q(s, "attribute", "what colour is the arch?", value="green", chk=attribute(S, the(S, shape="arch"), "color"))
q(s, "attribute", "what colour is the biggest block", value="light blue",
  chk=attribute(S, extreme(S, blocks, "volume"), "color"))
q(s, "attribute", "what color is the smallest block?", value="black",
  chk=attribute(S, extreme(S, blocks, "volume", biggest=False), "color"))
q(s, "compare", "is the white block bigger than the black one", yes=True, chk=bigger(S, blk("white"), blk("black")))
q(s, "compare", "is the orange block taller than the pink block?", yes=False, chk=taller(S, blk("orange"), blk("pink")))
q(s, "compare", "is the red block closer to you than the brown block", yes=True,
  chk=closer(S, blk("red"), blk("brown"), to="robot"))
q(s, "where", "where's the pink block", object="k11", chk=blk("pink"))
q(s, "relation", "what's to the right of the purple block?", some_of=["k11", "k12", "k4", "k5", "k8", "k9"],
  chk=related(S, blk("purple"), "right"))
q(s, "exists", "is there a block shaped like an arch", yes=True, chk=bool(sel(S, "block", shape="arch")))
q(s, "exists", "is there a gray block?", yes=False, chk=bool(sel(S, "block", color="gray")))
q(s, "see", "what's on the floor?", objects=everything(S), chk=everything(S))
q(s, "abilities", "help me, what can you do?", kind="abilities")

# ---------------------------------------------------------------------------- desk clutter
s = "desk_clutter.yaml"
S = SC[s]
q(s, "see", "tell me everything you can see", objects=everything(S), chk=everything(S))
q(s, "count", "how many objects are there?", count=11, chk=len(S))
q(s, "count", "how many things are in the bowl", count=1, chk=len(contents(S, the(S, "bowl"))))
q(s, "contents", "what's in the black bowl?", objects=["o7a"], chk=contents(S, the(S, "bowl", color="black")))
q(s, "which_container", "which bowl is the blue block in", object="o7", chk=container_of(S, the(S, "block", color="blue")))
q(s, "relation", "what's next to the red mug?", some_of=["o2", "o4", "o7", "o7a"], chk=next_to(S, the(S, "mug")))
q(s, "relation", "what is between the tape and the can", objects=["o3"], chk=between(S, the(S, "tape"), the(S, "can")))
q(s, "relation", "from my side, what's to the right of the yellow block?", some_of=["o1", "o5", "o8"],
  chk=related(S, the(S, "block", color="yellow"), "right", frame="speaker"))
q(s, "attribute", "what's the bag made of?", value="fabric", chk=attribute(S, the(S, "bag"), "material"))
q(s, "attribute", "what colour is the bottle", value="light blue", chk=attribute(S, the(S, "bottle"), "color"))
q(s, "attribute", "what is the pink thing?", value="cup", chk=attribute(S, the(S, color="pink"), "name"))
q(s, "exists", "is there a block in the bowl?", yes=True,
  chk=any(S[i]["name"] == "block" for i in contents(S, the(S, "bowl"))))
q(s, "exists", "are there any apples", yes=False, chk=bool(sel(S, "apple")))
q(s, "exists", "is ther a cup on the table", yes=True, typo=True, chk=bool(sel(S, "cup")))
q(s, "compare", "is the bottle taller than the cup?", yes=True, chk=taller(S, the(S, "bottle"), the(S, "cup")))
q(s, "compare", "is the orange closer to me than the mug", yes=True,
  chk=closer(S, the(S, "orange"), the(S, "mug"), to="speaker"))
q(s, "holding", "what's in your hand right now?", holding="o10", objects=["o10"], chk=["o10"])
q(s, "where", "where's the roll of tape?", object="o2", chk=the(S, "tape"))
q(s, "on_top", "what's on the yellow block", objects=[], chk=on_top(S, the(S, "block", color="yellow")))
q(s, "abilities", "what are you able to do", kind="abilities")

# ------------------------------------------------------------------------------- sorting
s = "sorting.yaml"
S = SC[s]
box = lambda c: the(S, "box", color=c)  # noqa: E731
q(s, "contents", "what's in the red box?", objects=["x1a", "x1b"], chk=contents(S, box("red")))
q(s, "contents", "what's inside the blue box", objects=["x2a", "x2b"], chk=contents(S, box("blue")))
q(s, "count", "how many green blocks are there?", count=2, chk=len(sel(S, "block", color="green")))
q(s, "count", "how many blocks are in the boxes", count=4,
  chk=sum(1 for b in sel(S, "box") for i in contents(S, b) if S[i]["name"] == "block"))
q(s, "count", "how many red things are there?", count=3, chk=len(sel(S, color="red")))
q(s, "count", "how many bloks are in the red box", count=2, typo=True,
  chk=sum(1 for i in contents(S, box("red")) if S[i]["name"] == "block"))
q(s, "which_container", "which box is the yellow block in?", object="x2",
  chk=container_of(S, the(S, "block", color="yellow")))
q(s, "exists", "is there a yellow block in the red box", yes=False,
  chk=any(S[i]["color"] == "yellow" for i in contents(S, box("red"))))
q(s, "exists", "is the white block in a box?", yes=False, chk=S[the(S, "block", color="white")]["inside"] is not None)
q(s, "attribute", "what's the blue box made of?", value="wood", chk=attribute(S, box("blue"), "material"))
q(s, "attribute", "what shape is the white block", value="cylinder",
  chk=attribute(S, the(S, "block", color="white"), "shape"))
q(s, "attribute", "what shape is the red block on the floor?", value="triangular",
  chk=attribute(S, the(S, "block", color="red", where=floor), "shape"))
q(s, "where", "where is the white block?", object="f4", chk=the(S, "block", color="white"))
q(s, "relation", "what's right in front of the red box", some_of=["f1", "f2"],
  chk=related(S, box("red"), "front", direct=True))
q(s, "compare", "is the white block further from you than the blue box?", yes=False,
  chk=not closer(S, the(S, "block", color="white"), box("blue"), to="robot"))
q(s, "compare", "is the red box the same colour as the triangular block?", yes=True,
  chk=same_color(S, box("red"), the(S, "block", shape="triangular")))
q(s, "holding", "are you holding anything?", yes=False, chk=False)
q(s, "see", "what objects can you see?", objects=everything(S), chk=everything(S))
q(s, "abilities", "so what can you actually do", kind="abilities")

# -------------------------------------------------------------------------------- garage
s = "garage.yaml"
S = SC[s]
q(s, "count", "how many rolls of tape do you see?", count=3, chk=len(sel(S, "tape")))
q(s, "count", "how many things are in the box", count=2, chk=len(contents(S, the(S, "box"))))
q(s, "contents", "what's in the bucket?", objects=["q1a"], chk=contents(S, the(S, "bucket")))
q(s, "which_container", "which container is the black tape in", object="q1",
  chk=container_of(S, the(S, "tape", color="black")))
q(s, "which_container", "where's the white tape, which box?", object="x1",
  chk=container_of(S, the(S, "tape", color="white")))
q(s, "which_container", "wich box is the red block in?", object="x1", typo=True,
  chk=container_of(S, the(S, "block", color="red")))
q(s, "compare", "is the yellow can taller than the silver can", yes=True,
  chk=taller(S, the(S, "can", color="yellow"), the(S, "can", color="silver")))
q(s, "compare", "is the silver can closer to you than the bag?", yes=False,
  chk=closer(S, the(S, "can", color="silver"), the(S, "bag"), to="robot"))
q(s, "attribute", "what's the bag made of", value="plastic", chk=attribute(S, the(S, "bag"), "material"))
q(s, "attribute", "what colour is the tape in the bucket?", value="black",
  chk=attribute(S, the(S, "tape", where=lambda o: o["inside"] == the(S, "bucket")), "color"))
q(s, "attribute", "what's the yellow thing", value="can", chk=attribute(S, the(S, color="yellow"), "name"))
q(s, "exists", "is there tape in the bucket?", yes=True,
  chk=any(S[i]["name"] == "tape" for i in contents(S, the(S, "bucket"))))
q(s, "exists", "is there a block in the bucket", yes=False,
  chk=any(S[i]["name"] == "block" for i in contents(S, the(S, "bucket"))))
q(s, "where", "where's the blue tape?", object="k1", chk=the(S, "tape", color="blue"))
q(s, "relation", "what's to the left of the blue tape", some_of=["g1", "q1", "q1a"],
  chk=related(S, the(S, "tape", color="blue"), "left"))
q(s, "relation", "is the bucket behind the bag?", yes=True, chk=is_related(S, the(S, "bucket"), the(S, "bag"), "behind"))
q(s, "holding", "whatcha holding?", holding="n2", objects=["n2"], chk=["n2"])
q(s, "on_top", "what's on top of the silver can", objects=[], chk=on_top(S, the(S, "can", color="silver")))

if __name__ == "__main__":
    C.write(HERE, minimum={f: 10 for f in ("contents", "exists", "count", "where", "on_top", "relation",
                                           "which_container", "attribute", "compare")}
            | {"holding": 6, "see": 6, "abilities": 6})
