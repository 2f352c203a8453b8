"""How people word the catalogue's labels: the benchmark writers' own vocabulary.

Written from how people describe objects (paper Fig. 5, §5.3: "coke can", "fruit", "food box"),
independently of the robot's lexicon and parser. Every surface word carries its *coverage*:
the set of catalogue labels a listener could take it to mean ("fruit" covers all four fruits,
"green" covers green and dark green). Generated instructions are checked for uniqueness under
that broad reading, so a word is only used when no distractor falls inside its coverage.
"""
from __future__ import annotations

from dataclasses import dataclass

# Catalogue labels (robot/catalogue.py, paper Table 3).
NAMES = ("apple", "bag", "banana", "block", "bottle", "bowl", "box", "bucket", "can", "cup", "jar",
         "mug", "orange", "pear", "tape")
COLORS = ("red", "orange", "yellow", "green", "dark green", "blue", "light blue", "purple", "pink",
          "brown", "black", "white", "gray", "silver", "transparent")
SHAPES = ("arch", "bag", "bowl", "circular", "cuboid", "cylinder", "ellipsoid", "rectangle", "triangular")
MATERIALS = ("ceramic", "fabric", "foam", "glass", "metal", "natural", "paper", "plastic", "wood")
LABELS = {"name": NAMES, "color": COLORS, "shape": SHAPES, "material": MATERIALS}
ATTRIBUTE_KINDS = ("color", "shape", "material")


@dataclass(frozen=True)
class Word:
    """A surface word for one catalogue label, with the labels a listener may read into it."""

    text: str
    covers: frozenset[str]
    role: str = "basic"          # basic | synonym | hypernym (names); basic | variant (others)


def _w(text: str, covers: tuple[str, ...] | str, role: str = "basic") -> Word:
    return Word(text, frozenset((covers,) if isinstance(covers, str) else covers), role)


CONTAINERS = ("box", "bowl", "bucket", "cup", "mug", "jar", "bottle")
FRUIT = ("apple", "banana", "orange", "pear")

# Head nouns per catalogue name: the basic word first, then synonyms and hypernyms.
# A synonym may require the object's material or color (e.g. "cardboard box" only for paper).
NAME_WORDS: dict[str, tuple[tuple[Word, dict[str, tuple[str, ...]]], ...]] = {
    "apple": ((_w("apple", "apple"), {}), (_w("fruit", FRUIT, "hypernym"), {})),
    "bag": ((_w("bag", "bag"), {}), (_w("paper bag", "bag", "synonym"), {"material": ("paper",)}),
            (_w("shopping bag", "bag", "synonym"), {"material": ("fabric", "plastic")})),
    "banana": ((_w("banana", "banana"), {}), (_w("fruit", FRUIT, "hypernym"), {})),
    "block": ((_w("block", "block"), {}), (_w("cube", "block", "synonym"), {"shape": ("cuboid",)}),
              (_w("brick", "block", "synonym"), {"shape": ("cuboid",)}),
              (_w("toy block", "block", "hypernym"), {"material": ("wood", "plastic", "foam")})),
    "bottle": ((_w("bottle", "bottle"), {}), (_w("water bottle", "bottle", "synonym"), {"material": ("plastic",)}),
               (_w("container", CONTAINERS, "hypernym"), {})),
    "bowl": ((_w("bowl", "bowl"), {}), (_w("dish", ("bowl",), "synonym"), {}),
             (_w("container", CONTAINERS, "hypernym"), {})),
    "box": ((_w("box", "box"), {}), (_w("cardboard box", "box", "synonym"), {"material": ("paper",)}),
            (_w("food box", "box", "synonym"), {"material": ("paper",)}),
            (_w("container", CONTAINERS, "hypernym"), {})),
    "bucket": ((_w("bucket", "bucket"), {}), (_w("pail", "bucket", "synonym"), {}),
               (_w("container", CONTAINERS, "hypernym"), {})),
    "can": ((_w("can", "can"), {}), (_w("soda can", "can", "synonym"), {}),
            (_w("coke can", "can", "synonym"), {"color": ("red",)}),
            (_w("tin can", "can", "synonym"), {"material": ("metal",)}),
            (_w("tin", "can", "synonym"), {"material": ("metal",)})),
    "cup": ((_w("cup", ("cup", "mug")), {}), (_w("paper cup", ("cup",), "synonym"), {"material": ("paper",)}),
            (_w("container", CONTAINERS, "hypernym"), {})),
    "jar": ((_w("jar", "jar"), {}), (_w("glass jar", "jar", "synonym"), {"material": ("glass",)}),
            (_w("container", CONTAINERS, "hypernym"), {})),
    "mug": ((_w("mug", "mug"), {}), (_w("coffee mug", "mug", "synonym"), {}),
            (_w("container", CONTAINERS, "hypernym"), {})),
    "orange": ((_w("orange", "orange"), {}), (_w("fruit", FRUIT, "hypernym"), {})),
    "pear": ((_w("pear", "pear"), {}), (_w("fruit", FRUIT, "hypernym"), {})),
    "tape": ((_w("tape", "tape"), {}), (_w("roll of tape", "tape", "synonym"), {}),
             (_w("tape roll", "tape", "synonym"), {}), (_w("duct tape", "tape", "synonym"), {"color": ("gray", "silver")})),
}

# Color words: the precise word first; "green" for dark green is a looser (broader) choice.
COLOR_WORDS: dict[str, tuple[Word, ...]] = {
    "red": (_w("red", "red"),),
    "orange": (_w("orange", ("orange",)),),
    "yellow": (_w("yellow", "yellow"),),
    "green": (_w("green", ("green", "dark green")),),
    "dark green": (_w("dark green", "dark green"), _w("green", ("green", "dark green"), "variant")),
    "blue": (_w("blue", ("blue", "light blue")),),
    "light blue": (_w("light blue", "light blue"), _w("pale blue", "light blue", "variant"),
                   _w("blue", ("blue", "light blue"), "variant")),
    "purple": (_w("purple", ("purple", "pink")), _w("violet", ("purple",), "variant")),
    "pink": (_w("pink", ("pink", "purple")),),
    "brown": (_w("brown", "brown"),),
    "black": (_w("black", "black"),),
    "white": (_w("white", ("white", "transparent")),),
    "gray": (_w("gray", ("gray", "silver")), _w("grey", ("gray", "silver"), "variant")),
    "silver": (_w("silver", ("silver", "gray")),),
    "transparent": (_w("transparent", "transparent"), _w("clear", "transparent", "variant"),
                    _w("see-through", "transparent", "variant")),
}

# Shape words as adjectives (pre-modifiers); "noun" forms for the "silver cylinder thing" style.
SHAPE_WORDS: dict[str, tuple[Word, ...]] = {
    "arch": (_w("arch-shaped", "arch"), _w("arched", "arch", "variant")),
    "bag": (),
    "bowl": (),
    "circular": (_w("round", ("circular", "ellipsoid", "cylinder")), _w("circular", ("circular",), "variant")),
    "cuboid": (_w("cuboid", ("cuboid",)), _w("rectangular", ("cuboid", "rectangle"), "variant"),
               _w("boxy", ("cuboid",), "variant")),
    "cylinder": (_w("cylinder", ("cylinder",)), _w("cylindrical", ("cylinder",), "variant"),
                 _w("round", ("circular", "ellipsoid", "cylinder"), "variant")),
    "ellipsoid": (_w("oval", ("ellipsoid",)), _w("egg-shaped", ("ellipsoid",), "variant"),
                  _w("round", ("circular", "ellipsoid", "cylinder"), "variant")),
    "rectangle": (_w("flat", ("rectangle", "circular")), _w("rectangular", ("cuboid", "rectangle"), "variant")),
    "triangular": (_w("triangular", "triangular"), _w("triangle", "triangular", "variant")),
}

MATERIAL_WORDS: dict[str, tuple[Word, ...]] = {
    "ceramic": (_w("ceramic", "ceramic"), _w("porcelain", "ceramic", "variant")),
    "fabric": (_w("fabric", "fabric"), _w("cloth", "fabric", "variant")),
    "foam": (_w("foam", "foam"), _w("spongy", "foam", "variant")),
    "glass": (_w("glass", "glass"),),
    "metal": (_w("metal", "metal"), _w("metallic", "metal", "variant")),
    "natural": (),                   # nobody says "the natural object"
    "paper": (_w("paper", "paper"), _w("cardboard", "paper", "variant")),
    "plastic": (_w("plastic", "plastic"),),
    "wood": (_w("wooden", "wood"), _w("wood", "wood", "variant")),
}

ATTRIBUTE_WORDS = {"color": COLOR_WORDS, "shape": SHAPE_WORDS, "material": MATERIAL_WORDS}

# Relation wordings, keyed by the relation label; (pre-modifier forms, post-modifier forms).
GROUP_WORDS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "leftmost": (("leftmost", "left-most"), ("on the left", "furthest to the left", "on the far left", "farthest left")),
    "rightmost": (("rightmost", "right-most"), ("on the right", "furthest to the right", "on the far right", "farthest right")),
    "foremost": (("foremost", "frontmost", "nearest", "closest"),
                 ("in the front", "at the front", "closest to you", "nearest to you", "nearest to the robot")),
    "backmost": (("backmost", "farthest", "furthest", "rearmost"),
                 ("at the back", "in the back", "farthest from you", "furthest away")),
    "largest": (("largest", "biggest"), ("that is the biggest",)),
    "smallest": (("smallest", "tiniest"), ("that is the smallest",)),
    "highest": (("tallest", "highest"), ("that is the tallest",)),
    "lowest": (("lowest", "shortest", "flattest"), ("that is the lowest",)),
    "widest": (("widest", "broadest"), ("that is the widest",)),
    "narrowest": (("narrowest", "thinnest", "slimmest"), ("that is the narrowest",)),
}
POSITION_GROUPS = ("leftmost", "rightmost", "foremost", "backmost")
SIZE_GROUPS = ("largest", "smallest", "highest", "lowest", "widest", "narrowest")

BINARY_WORDS: dict[str, tuple[str, ...]] = {
    "left": ("to the left of", "left of", "on the left of", "on the left side of", "just left of"),
    "right": ("to the right of", "right of", "on the right of", "on the right side of", "just right of"),
    "in_front_of": ("in front of", "just in front of", "directly in front of", "in front of", "in front of"),
    "behind": ("behind", "just behind", "directly behind", "in back of", "behind"),
}

NAMELESS_HEADS = ("object", "thing", "item", "one")


def name_words(name: str, color: str, shape: str, material: str) -> list[Word]:
    """Head words a person could use for an object, respecting each synonym's conditions."""
    facts = {"color": color, "shape": shape, "material": material}
    out = []
    for word, cond in NAME_WORDS[name]:
        if all(facts[k] in allowed for k, allowed in cond.items()):
            out.append(word)
    return out


def all_name_tokens() -> set[str]:
    """Every token that appears in any head-noun wording (for the 'no names' checks)."""
    toks: set[str] = set()
    for entries in NAME_WORDS.values():
        for word, _ in entries:
            toks.update(word.text.split())
    return toks - {"of"} - all_attribute_tokens()


def all_attribute_tokens() -> set[str]:
    """Every token of any color, shape or material wording (for the 'no attributes' checks)."""
    toks: set[str] = set()
    for table in ATTRIBUTE_WORDS.values():
        for words in table.values():
            for word in words:
                toks.update(word.text.replace("-", " ").split())
    return toks
