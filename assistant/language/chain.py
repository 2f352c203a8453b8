"""Reference chain (paper Alg. 3, Fig. 4): one node per object reference, built from an annotation.

Parts are read inside out. An object name (or the nameless head "object") starts a node when
there is none yet; a binary relation always starts a new node whose landmark is the previous
node; colours, shapes, materials and group relations are stored on the current node. The node
created last (outermost) is the target.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from assistant.language.annotation import Annotation, Part, parse_annotation
from robot.errors import LanguageError


@dataclass
class ChainNode:
    """One object reference X_n (Alg. 3 node)."""

    variable: str                     # "X1", "X2", ... in creation order (innermost first)
    name: str | None = None           # canonical name word ("block", "fruit"); None = nameless head
    color: str | None = None
    shape: str | None = None
    material: str | None = None
    most: list[str] = field(default_factory=list)   # group relations, annotation order
    relation: str | None = None       # binary relation of this node to its landmark
    landmark: str | None = None       # variable of the landmark node
    labels: list[str] = field(default_factory=list)  # name first, then the other labels in annotation order
    colors: list[str] = field(default_factory=list)  # every colour said ("red and white"); color = first
    shapes: list[str] = field(default_factory=list)
    materials: list[str] = field(default_factory=list)


@dataclass
class ReferenceChain:
    """The linked list of Fig. 4 (as a list, innermost node first) and its target variable."""

    nodes: list[ChainNode]
    target: str
    annotation: str

    def node(self, variable: str) -> ChainNode:
        for n in self.nodes:
            if n.variable == variable:
                return n
        raise KeyError(variable)

    @property
    def target_node(self) -> ChainNode:
        return self.node(self.target)


def build_chain(annotation: str | Annotation, lexicon=None) -> ReferenceChain:
    """Algorithm 3: the reference chain of an annotation (a string is typed with the lexicon)."""
    if isinstance(annotation, str):
        if lexicon is None:
            from assistant.language.lexicon import load_lexicon

            lexicon = load_lexicon()
        annotation = parse_annotation(annotation, lexicon)
    nodes: list[ChainNode] = []
    written: dict[str, list[Part]] = {}       # parts of each node, inside-out order
    node: ChainNode | None = None             # pNode of Alg. 3 (the current node)

    def new_node() -> ChainNode:
        n = ChainNode(variable=f"X{len(nodes) + 1}")
        nodes.append(n)
        written[n.variable] = []
        return n

    for part in annotation.inside_out():
        if part.kind == "name":
            if node is None:
                node = new_node()
            elif any(p.kind == "name" for p in written[node.variable]):
                raise LanguageError(f"Annotation '{annotation}' names one object twice "
                                    f"('{node.name}' and '{part.text()}').")
            node.name = part.label
        elif part.kind == "binary":
            if node is None:
                raise LanguageError(f"Annotation '{annotation}': relation '{part.label}' has no landmark.")
            landmark = node
            node = new_node()
            node.relation = part.label
            node.landmark = landmark.variable
        else:
            if node is None:                  # an attribute with no head ("red" alone): nameless head
                node = new_node()
            if part.kind == "color":
                node.colors.append(part.label)
                node.color = node.color or part.label
            elif part.kind == "shape":
                node.shapes.append(part.label)
                node.shape = node.shape or part.label
            elif part.kind == "material":
                node.materials.append(part.label)
                node.material = node.material or part.label
            elif part.kind == "group":
                node.most.insert(0, part.label)   # keep annotation (outer-first) order
            else:
                raise LanguageError(f"Annotation '{annotation}': unknown part kind '{part.kind}'.")
        written[node.variable].append(part)
    if node is None:
        raise LanguageError("Empty annotation: nothing refers to an object.")
    for n in nodes:
        parts = list(reversed(written[n.variable]))          # annotation (outer-first) order
        names = [p.label for p in parts if p.kind == "name" and p.label is not None]
        n.labels = names + [p.label for p in parts if p.kind != "name"]
    return ReferenceChain(nodes=nodes, target=node.variable, annotation=str(annotation))
