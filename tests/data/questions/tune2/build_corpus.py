"""Write questions.yaml of the second tuning question corpus (tune2) and check every answer.

Every entry below is written by hand: the question as a person would type it and the expected
answer. Next to each answer (``chk=``) the same answer is computed from the scene coordinates
by ../qgeometry.py (positions, sizes, stacks, contents, volumes, angles); the build stops on a
disagreement or a near tie. Run from the repository root:

    .venv/bin/python tests/data/questions/tune2/build_corpus.py

Nothing here reads or runs the robot's question answering.
"""
from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))

from qgeometry import (FRUIT, attribute, between, bigger, closer, container_of, contents,  # noqa: E402
                       everything, extreme, is_related, load_scenes, next_to, none_of, nothing_in,
                       on_top, related, same_color, sel, stack, stacks, taller, the, top_of_stack)
from qwriter import FORMS, Corpus  # noqa: E402

SC = load_scenes(HERE / "scenes")
C = Corpus(SC, "u", "Second tuning question corpus (tune2)")
q = C.q


def size_of_stack(S, bottom):
    return len([j for j in S if S[j]["root"] == bottom])


def tallest_stack(S):
    """Bottom of the stack with the most objects (clearly more than any other)."""
    L = sorted(stacks(S), key=lambda b: size_of_stack(S, b), reverse=True)
    assert len(L) == 1 or size_of_stack(S, L[0]) > size_of_stack(S, L[1]), L
    return L[0]


def bigger_of(S, a, b):
    """"Which one is bigger, a or b?": the bigger one (1.4x volume, else the build stops)."""
    return [a if bigger(S, a, b) else b]


def taller_of(S, a, b):
    return [a if taller(S, a, b) else b]


def closer_of(S, a, b, to):
    return [a if closer(S, a, b, to=to) else b]


def under(S, i):
    """What i is stacked on (a list of one)."""
    assert S[i]["stacked_on"], (i, "is not stacked on anything")
    return [S[i]["stacked_on"]]


# -------------------------------------------------------------------------------- kitchen
s = "kitchen.yaml"
S = SC[s]
mug = lambda c: the(S, "mug", color=c)  # noqa: E731
cup = lambda c: the(S, "cup", color=c)  # noqa: E731
bot = lambda c: the(S, "bottle", color=c)  # noqa: E731
q(s, "see", "what's on the counter?", objects=everything(S), chk=everything(S))
q(s, "count", "how many bottles are there on the table?", count=2, chk=len(sel(S, "bottle")))
q(s, "count", "how many mugs have we got", count=2, chk=len(sel(S, "mug")))
q(s, "count", "how many things are there on the counter altogether", count=8, chk=len(S))
q(s, "attribute", "what colour's the short bottle?", value="transparent",
  chk=attribute(S, extreme(S, sel(S, "bottle"), "height", biggest=False), "color"))
q(s, "attribute", "what is the tall bottle made of", value="glass",
  chk=attribute(S, extreme(S, sel(S, "bottle"), "height"), "material"))
q(s, "attribute", "what color is the big mug", value="white",
  chk=attribute(S, extreme(S, sel(S, "mug"), "volume"), "color"))
q(s, "attribute", "what's the red thing?", value="can", chk=attribute(S, the(S, color="red"), "name"))
q(s, "attribute", "could you tell me what the jar is made of", value="glass", chk=attribute(S, the(S, "jar"), "material"))
q(s, "attribute", "would you call the black mug big or small", value="small", chk=attribute(S, mug("black"), "size"))
q(s, "compare", "which one is bigger, the white mug or the black mug?", objects=["m1"],
  chk=bigger_of(S, mug("white"), mug("black")))
q(s, "compare", "is the green bottle taller than the clear one", yes=True,
  chk=taller(S, bot("green"), bot("transparent")))
q(s, "compare", "is the black mug shorter than the blue cup?", yes=True,
  chk=taller(S, cup("blue"), mug("black")))
q(s, "compare", "are the two cups the same colour", yes=False, chk=same_color(S, *sel(S, "cup")))
q(s, "compare", "is the can closer to me than the glass cup?", yes=True,
  chk=closer(S, the(S, "can"), the(S, "cup", material="glass"), to="speaker"))
q(s, "relation", "what's next to the black mug", some_of=["c1", "m1"], chk=next_to(S, mug("black")))
q(s, "relation", "what's between the black mug and the glass cup?", objects=["c1"],
  chk=between(S, mug("black"), the(S, "cup", material="glass")))
q(s, "relation", "what is sitting between the green bottle and the jar", objects=["t2"],
  chk=between(S, bot("green"), the(S, "jar")))
q(s, "relation", "is the can to the right of the jar?", yes=True, chk=is_related(S, the(S, "can"), the(S, "jar"), "right"))
q(s, "relation", "what's in front of the jar", some_of=["c1", "c2", "m1", "m2"], chk=related(S, the(S, "jar"), "front"))
q(s, "relation", "from where i'm standing, what's to the left of the blue cup?", some_of=["c2", "n1"],
  chk=related(S, cup("blue"), "left", frame="speaker"))
q(s, "exists", "is there a bowl on the table?", yes=False, chk=bool(sel(S, "bowl")))
q(s, "exists", "are there any glass cups", yes=True, chk=bool(sel(S, "cup", material="glass")))
q(s, "exists", "do you see a red mug anywhere?", yes=False, chk=bool(sel(S, "mug", color="red")))
q(s, "where", "where's the black mug?", object="m2", chk=mug("black"))
q(s, "where", "could you tell me where the jar is", object="j1", chk=the(S, "jar"))
q(s, "where", "where is the bowl", refuse=True, chk=none_of(S, "bowl"))
q(s, "holding", "what are you holding right now?", holding="m2", objects=["m2"], chk=["m2"])
q(s, "holding", "are you holding the white mug?", holding="m2", yes=False, chk="m2" == mug("white"))
q(s, "holding", "is there anything in your hand", yes=False, chk=False)
q(s, "abilities", "what can you do?", kind="abilities")

# ------------------------------------------------------------------------------ lookalike
s = "lookalike.yaml"
S = SC[s]
blk = lambda **kw: the(S, "block", **kw)  # noqa: E731
q(s, "see", "what can you see in front of you?", objects=everything(S), chk=everything(S))
q(s, "count", "how many red blocks are there?", count=3, chk=len(sel(S, "block", color="red")))
q(s, "count", "how many blocks do you see altogether", count=9, chk=len(sel(S, "block")))
q(s, "count", "how many triangle blocks are there", count=2, chk=len(sel(S, "block", shape="triangular")))
q(s, "attribute", "what colour is the round block?", value="green", chk=attribute(S, blk(shape="cylinder"), "color"))
q(s, "attribute", "what's the tiny red block made of", value="foam",
  chk=attribute(S, extreme(S, sel(S, "block", color="red"), "volume", biggest=False), "material"))
q(s, "attribute", "what color is the block in the box", value="yellow",
  chk=attribute(S, contents(S, the(S, "box"))[0], "color"))
q(s, "attribute", "what shape is the blue block at the back?", value="triangular",
  chk=attribute(S, extreme(S, sel(S, "block", color="blue"), "y"), "shape"))
q(s, "attribute", "the blue triangle, what's it made out of?", value="plastic",
  chk=attribute(S, blk(color="blue", shape="triangular"), "material"))
q(s, "attribute", "is the foam block big or small", value="small", chk=attribute(S, blk(material="foam"), "size"))
q(s, "attribute", "is the wooden red cube big or small?", value="big",
  chk=attribute(S, blk(color="red", shape="cuboid", material="wood"), "size"))
q(s, "compare", "is the red triangle bigger than the little red cube", yes=True,
  chk=bigger(S, blk(color="red", shape="triangular"), blk(color="red", material="foam")))
q(s, "compare", "is the small red block the same color as the red triangle?", yes=True,
  chk=same_color(S, extreme(S, sel(S, "block", color="red"), "volume", biggest=False),
                 blk(color="red", shape="triangular")))
q(s, "compare", "is the dark green block closer to me than the blue cube", yes=True,
  chk=closer(S, blk(color="dark green"), blk(color="blue", shape="cuboid"), to="speaker"))
q(s, "relation", "what's behind the red triangle?", some_of=["b6", "b7", "b8", "x1", "x1a"],
  chk=related(S, blk(color="red", shape="triangular"), "behind"))
q(s, "relation", "what's to the right of the light blue block", objects=[],
  chk=nothing_in(S, blk(color="light blue"), "right"))
q(s, "relation", "is the white box behind the light blue block?", yes=True,
  chk=is_related(S, the(S, "box"), blk(color="light blue"), "behind"))
q(s, "exists", "is the yellow block in the box?", yes=True,
  chk=S[blk(color="yellow")]["inside"] == the(S, "box"))
q(s, "exists", "is there any purple block", yes=False, chk=bool(sel(S, "block", color="purple")))
q(s, "which_container", "which container's the yellow block in", object="x1", chk=container_of(S, blk(color="yellow")))
q(s, "on_top", "what's on the blue cube?", objects=[], chk=on_top(S, blk(color="blue", shape="cuboid")))
q(s, "where", "where's the small red block", object="b2",
  chk=extreme(S, sel(S, "block", color="red"), "volume", biggest=False))
q(s, "where", "where is the dark green block?", object="b7", chk=blk(color="dark green"))
q(s, "where", "where's the purple block gone", refuse=True, chk=none_of(S, "block", color="purple"))
q(s, "holding", "what have you got in your gripper", holding="b2", objects=["b2"], chk=["b2"])
q(s, "holding", "are you holding a red block?", holding="b2", yes=True,
  chk=S["b2"]["name"] == "block" and S["b2"]["color"] == "red")
q(s, "abilities", "what are you able to do", kind="abilities")

# ----------------------------------------------------------------------------- containers
s = "containers.yaml"
S = SC[s]
box = lambda c: the(S, "box", color=c)  # noqa: E731
q(s, "see", "what do you see", objects=everything(S), chk=everything(S))
q(s, "contents", "what's in the brown box?", objects=["x1a", "x1b"], chk=contents(S, box("brown")))
q(s, "contents", "what's inside the blue box", objects=["x2a", "x2b"], chk=contents(S, box("blue")))
q(s, "contents", "what's in the pink bowl?", objects=["w1a", "w1b"], chk=contents(S, the(S, "bowl")))
q(s, "contents", "what's in the bucket", objects=[], chk=contents(S, the(S, "bucket")))
q(s, "contents", "what's in the white box?", refuse=True, chk=none_of(S, "box", color="white"))
q(s, "which_container", "which box is the tape in?", object="x2", chk=container_of(S, the(S, "tape")))
q(s, "which_container", "what's the green apple in", object="w1", chk=container_of(S, the(S, "apple", color="green")))
q(s, "which_container", "which container has the orange?", object="w1", chk=container_of(S, the(S, "orange")))
q(s, "which_container", "the yellow block is in which box", object="x1", chk=container_of(S, the(S, "block")))
q(s, "which_container", "which box has the can in it?", object="x2", chk=container_of(S, the(S, "can")))
q(s, "exists", "is there anything in the bucket?", yes=False, chk=bool(contents(S, the(S, "bucket"))))
q(s, "exists", "is there any fruit in the brown box", yes=True,
  chk=any(S[i]["name"] in FRUIT for i in contents(S, box("brown"))))
q(s, "exists", "is there a banana in the bowl?", yes=False,
  chk=any(S[i]["name"] == "banana" for i in contents(S, the(S, "bowl"))))
q(s, "count", "how many apples are there", count=2, chk=len(sel(S, "apple")))
q(s, "count", "how many things are in the blue box?", count=2, chk=len(contents(S, box("blue"))))
q(s, "count", "how many containers are there on the floor", count=4, chk=len(sel(S, where=lambda o: o["container"])))
q(s, "count", "how many pieces of fruit can you see?", count=5, chk=len(sel(S, FRUIT)))
q(s, "count", "how many yellow things are there", count=3, chk=len(sel(S, color="yellow")))
q(s, "where", "where's the green apple?", object="w1b", chk=the(S, "apple", color="green"))
q(s, "where", "do you know where the orange is", object="w1a", chk=the(S, "orange"))
q(s, "relation", "what's between the two boxes?", objects=["p1"], chk=between(S, *sel(S, "box")))
q(s, "relation", "what's next to the bucket", some_of=["w1", "w1a", "w1b", "x1", "x1a", "x1b"],
  chk=next_to(S, the(S, "bucket")))
q(s, "relation", "is the banana to the right of the bowl?", yes=True,
  chk=is_related(S, the(S, "banana"), the(S, "bowl"), "right"))
q(s, "relation", "is the pear in front of the bowl", yes=True, chk=is_related(S, the(S, "pear"), the(S, "bowl"), "front"))
q(s, "compare", "is the bucket taller than the bowl?", yes=True, chk=taller(S, the(S, "bucket"), the(S, "bowl")))
q(s, "compare", "which one's closer to you, the pear or the banana", objects=["p1"],
  chk=closer_of(S, the(S, "pear"), the(S, "banana"), to="robot"))
q(s, "compare", "is the pear the same colour as the apple in the bowl?", yes=True,
  chk=same_color(S, the(S, "pear"), next(i for i in contents(S, the(S, "bowl")) if S[i]["name"] == "apple")))
q(s, "attribute", "what colour is the bucket", value="yellow", chk=attribute(S, the(S, "bucket"), "color"))
q(s, "attribute", "what's the blue box made of?", value="plastic", chk=attribute(S, box("blue"), "material"))
q(s, "attribute", "what colour's the tape", value="black", chk=attribute(S, the(S, "tape"), "color"))
q(s, "on_top", "what's on top of the yellow block?", objects=[], chk=on_top(S, the(S, "block")))
q(s, "holding", "what's that in your hand?", holding="p1", objects=["p1"], chk=["p1"])
q(s, "holding", "are you holding the bucket", holding="q1", yes=True, chk="q1" == the(S, "bucket"))
q(s, "abilities", "so what can you actually do", kind="abilities")

# --------------------------------------------------------------------------------- stacks
s = "stacks.yaml"
S = SC[s]
blk = lambda c: the(S, "block", color=c)  # noqa: E731
TALL = tallest_stack(S)
q(s, "see", "tell me everything you can see", objects=everything(S), chk=everything(S))
q(s, "on_top", "what's on the yellow block?", objects=["a3"], chk=on_top(S, blk("yellow")))
q(s, "on_top", "what's sitting on top of the light blue one", objects=["a4"], chk=on_top(S, blk("light blue")))
q(s, "on_top", "what is on the pink block", objects=[], chk=on_top(S, blk("pink")))
q(s, "on_top", "what's on the arch?", objects=["c2"], chk=on_top(S, the(S, "block", shape="arch")))
q(s, "on_top", "which block is on top of the dark green block", objects=["b2"], chk=on_top(S, blk("dark green")))
q(s, "on_top", "what's at the top of the tall tower?", objects=["a4"], chk=[top_of_stack(S, TALL)])
q(s, "on_top", "what's on the white block", refuse=True, chk=none_of(S, "block", color="white"))
q(s, "on_top", "what is the pink block sitting on?", objects=["a3"], chk=under(S, blk("pink")))
q(s, "count", "how many blocks are in the tall tower", count=4, chk=len(stack(S, TALL)))
q(s, "count", "how many stacks are there?", count=3, chk=len(stacks(S)))
q(s, "count", "how many blocks are there in total", count=9, chk=len(sel(S, "block")))
q(s, "count", "how many red things can you see", count=2, chk=len(sel(S, color="red")))
q(s, "exists", "is there anything on top of the pink block?", yes=False, chk=bool(on_top(S, blk("pink"))))
q(s, "exists", "is there a block on the arch", yes=True,
  chk=any(S[i]["name"] == "block" for i in on_top(S, the(S, "block", shape="arch"))))
q(s, "exists", "is there a bottle anywhere?", yes=False, chk=bool(sel(S, "bottle")))
q(s, "attribute", "what colour is the block on top of the dark green one?", value="orange",
  chk=attribute(S, on_top(S, blk("dark green"))[0], "color"))
q(s, "attribute", "what shape is the orange block", value="triangular", chk=attribute(S, blk("orange"), "shape"))
q(s, "attribute", "what's the mug made of?", value="metal", chk=attribute(S, the(S, "mug"), "material"))
q(s, "attribute", "what colour is the bottom block of the tall tower", value="brown", chk=attribute(S, TALL, "color"))
q(s, "attribute", "is the brown block big or small?", value="big", chk=attribute(S, blk("brown"), "size"))
q(s, "compare", "is the brown block bigger than the pink one", yes=True, chk=bigger(S, blk("brown"), blk("pink")))
q(s, "compare", "is the mug taller than the purple arch?", yes=True,
  chk=taller(S, the(S, "mug"), the(S, "block", shape="arch")))
q(s, "compare", "which is bigger, the red block or the black block?", objects=["k1"],
  chk=bigger_of(S, blk("red"), blk("black")))
q(s, "compare", "is the red cup closer to me than the mug", yes=True,
  chk=closer(S, the(S, "cup"), the(S, "mug"), to="speaker"))
q(s, "relation", "what's between the tall tower and the mug?", objects=["b1", "b2"],
  chk=between(S, TALL, the(S, "mug")))
q(s, "relation", "is the cup behind the tall tower", yes=True, chk=is_related(S, the(S, "cup"), TALL, "behind"))
q(s, "relation", "what's to the right of the tall tower?", some_of=["b1", "b2", "c1", "c2", "k1", "m1"],
  chk=related(S, TALL, "right"))
q(s, "where", "where's the red cup", object="u1", chk=the(S, "cup"))
q(s, "where", "where is the pink block?", object="a4", chk=blk("pink"))
q(s, "holding", "what are you holding?", holding="a4", objects=["a4"], chk=["a4"])
q(s, "holding", "do you have the red block in your hand", holding="c2", yes=True, chk="c2" == blk("red"))
q(s, "holding", "what's in your gripper at the moment", objects=[], chk=[])
q(s, "abilities", "how can you help", kind="abilities")

# -------------------------------------------------------------------------------- clutter
s = "clutter.yaml"
S = SC[s]
q(s, "see", "what's on the table?", objects=everything(S), chk=everything(S))
q(s, "see", "could you list everything you see", objects=everything(S), chk=everything(S))
q(s, "contents", "what's in the red bucket", objects=["q1a"], chk=contents(S, the(S, "bucket")))
q(s, "contents", "what is in the black bowl?", objects=[], chk=contents(S, the(S, "bowl")))
q(s, "contents", "what's in the box", refuse=True, chk=none_of(S, "box"))
q(s, "which_container", "what's the pear in?", object="q1", chk=container_of(S, the(S, "pear")))
q(s, "exists", "is there anything in the bowl", yes=False, chk=bool(contents(S, the(S, "bowl"))))
q(s, "exists", "is there a banana on the table?", yes=True, chk=bool(sel(S, "banana")))
q(s, "exists", "is there any fruit in the bucket", yes=True,
  chk=any(S[i]["name"] in FRUIT for i in contents(S, the(S, "bucket"))))
q(s, "count", "how many objects are there on the table?", count=10, chk=len(S))
q(s, "count", "how many yellow things are on the table?", count=2, chk=len(sel(S, color="yellow")))
q(s, "count", "how many containers do you see", count=2, chk=len(sel(S, where=lambda o: o["container"])))
q(s, "count", "how many bits of fruit are there?", count=3, chk=len(sel(S, FRUIT)))
q(s, "attribute", "what's the white thing?", value="bag", chk=attribute(S, the(S, color="white"), "name"))
q(s, "attribute", "what colour is the pear", value="brown", chk=attribute(S, the(S, "pear"), "color"))
q(s, "attribute", "what's the cup made from?", value="paper", chk=attribute(S, the(S, "cup"), "material"))
q(s, "attribute", "what shape is the pink block", value="arch", chk=attribute(S, the(S, "block"), "shape"))
q(s, "attribute", "what is the blue object", value="can", chk=attribute(S, the(S, color="blue"), "name"))
q(s, "attribute", "what's the bag made of", value="plastic", chk=attribute(S, the(S, "bag"), "material"))
q(s, "compare", "which one is bigger, the apple or the bag?", objects=["g1"],
  chk=bigger_of(S, the(S, "apple"), the(S, "bag")))
q(s, "compare", "is the jar taller than the pink block", yes=True, chk=taller(S, the(S, "jar"), the(S, "block")))
q(s, "compare", "is the banana closer to you than the jar?", yes=True,
  chk=closer(S, the(S, "banana"), the(S, "jar"), to="robot"))
q(s, "compare", "is the bowl the same colour as the can", yes=False, chk=same_color(S, the(S, "bowl"), the(S, "can")))
q(s, "relation", "what's next to the bag?", some_of=["k1", "n1", "q1", "q1a"], chk=next_to(S, the(S, "bag")))
q(s, "relation", "what's between the bag and the can", objects=["k1"], chk=between(S, the(S, "bag"), the(S, "can")))
q(s, "relation", "is the jar behind the pink block?", yes=True, chk=is_related(S, the(S, "jar"), the(S, "block"), "behind"))
q(s, "relation", "what's to the right of the banana", some_of=["a1", "c1", "j1", "k1", "u1", "w1"],
  chk=related(S, the(S, "banana"), "right"))
q(s, "on_top", "what's on the pink block?", objects=[], chk=on_top(S, the(S, "block")))
q(s, "on_top", "what's stacked on the can", objects=[], chk=on_top(S, the(S, "can")))
q(s, "where", "where's the jar", object="j1", chk=the(S, "jar"))
q(s, "where", "where is the brown pear?", object="q1a", chk=the(S, "pear", color="brown"))
q(s, "where", "where's the mug?", refuse=True, chk=none_of(S, "mug"))
q(s, "holding", "what's in your hand?", holding="u1", objects=["u1"], chk=["u1"])
q(s, "holding", "are you holding something", yes=False, chk=False)
q(s, "abilities", "what sort of things can you do", kind="abilities")
q(s, "abilities", "what kind of stuff can you help me with?", kind="abilities")

if __name__ == "__main__":
    C.write(HERE, minimum={f: 6 for f in FORMS})
