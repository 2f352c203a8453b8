"""Reference chain (paper Alg. 3, Fig. 4): one node per object reference, built from an annotation.

Parts are read inside out. An object name (or the nameless head "object") starts a node when
there is none yet; a binary relation always starts a new node whose landmark is the previous
node; colours, shapes, materials and group relations are stored on the current node. The node
created last (outermost) is the target.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from assistant.language.annotation import Annotation, Part, parse_annotation
from assistant.language.errors import LanguageError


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
    # the wider language (modifiers.py); all empty for the paper's constructions
    ordinals: list[tuple[int, str | None]] = field(default_factory=list)   # (rank, superlative or None)
    middle: bool = False
    speaker_most: list[str] = field(default_factory=list)  # superlatives in the speaker's frame ("my left")
    layouts: list = field(default_factory=list)            # perception.layout.LayoutRef
    props: list[str] = field(default_factory=list)         # "flat"
    support: list[str] = field(default_factory=list)       # on_surface | empty | stacked | full | not_...
    negations: list[tuple[tuple[str, str], ...]] = field(default_factory=list)   # each: a negated conjunction
    other: bool = False                                    # "the other block": not the one meant before
    relation_negated: bool = False
    landmark2: str | None = None                           # "between": the second landmark's variable
    firsts: list[tuple[int, str]] = field(default_factory=list)   # (n, superlative): among the n most ...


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

    def new_node() -> ChainNode:
        n = ChainNode(variable=f"X{len(nodes) + 1}")
        nodes.append(n)
        written[n.variable] = []
        return n

    def consume(parts: list[Part]) -> ChainNode | None:
        node: ChainNode | None = None             # pNode of Alg. 3 (the current node)
        for part in parts:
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
                second = consume(part.args[0].inside_out()) if part.args else None
                node = new_node()
                node.relation = part.label
                node.landmark = landmark.variable
                node.relation_negated = part.negated
                node.landmark2 = second.variable if second is not None else None
            else:
                if node is None:                  # an attribute with no head ("red" alone): nameless head
                    node = new_node()
                _attach(node, part, annotation)
            written[node.variable].append(part)
        return node

    node = consume(annotation.inside_out())
    if node is None:
        raise LanguageError("Empty annotation: nothing refers to an object.")
    for n in nodes:
        parts = list(reversed(written[n.variable]))          # annotation (outer-first) order
        names = [p.label for p in parts if p.kind == "name" and p.label is not None]
        n.labels = names + [p.text() for p in parts if p.kind != "name"]
    return ReferenceChain(nodes=nodes, target=node.variable, annotation=str(annotation))


def _attach(node: ChainNode, part: Part, annotation) -> None:
    """Store an attribute, group relation or wider-language part on the current node."""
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
    elif part.kind == "ordinal":
        rank, _, group = str(part.label).partition(":")
        node.ordinals.insert(0, (int(rank), group or None))
    elif part.kind == "middle":
        node.middle = True
    elif part.kind == "speaker":
        node.speaker_most.insert(0, part.label)
    elif part.kind == "layout":
        node.layouts.insert(0, part.args[0])
    elif part.kind == "property":
        node.props.insert(0, part.label)
    elif part.kind == "support":
        node.support.insert(0, part.label)
    elif part.kind == "not":
        node.negations.insert(0, tuple(part.args))
    elif part.kind == "other":
        node.other = True
    elif part.kind == "first":
        n, _, group = str(part.label).partition(":")
        node.firsts.insert(0, (int(n), group))
    else:
        raise LanguageError(f"Annotation '{annotation}': unknown part kind '{part.kind}'.")
