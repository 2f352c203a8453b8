"""Likelihood tables of Eq. 3 from what the robot sees (a Percept) and what was said (a chain).

* attribute word on a reference: ``p(word | obj) = min(1, sum_l w_l * p(l | obj))`` over the
  catalogue labels the lexicon says the word covers (cube -> block, fruit -> apple, banana, ...);
  several words of one kind ("red and white") pool their labels; a nameless head is 1;
* group relation (leftmost, largest, ...): the relation vector. In ``improved`` relations mode a
  superlative is taken among the objects that fit the rest of that reference's description
  ("the leftmost red block" = the leftmost of the red blocks); ``paper`` mode uses Alg. 2 as is;
* binary relation: the relation matrix between the reference and its landmark, an edge.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol, Sequence

import numpy as np

from assistant.grounding import wider
from assistant.grounding.solver import Edge, Factors, Triple
from perception.records import PerceivedObject
from perception.relations import BINARY_RELATIONS, GROUP_RELATIONS, Relations
from assistant.language.errors import LanguageError

ATTRIBUTE_FIELDS = ("name", "color", "shape", "material")
NAMELESS_WORDS = (None, "object")


class LabelWeights(Protocol):
    """What grounding needs of the lexicon (assistant.language.lexicon.Lexicon provides it)."""

    def label_weights(self, kind: str, word: str) -> dict[str, float]: ...


@dataclass
class Cue:
    """One word of the instruction and its likelihood per object (for explanations)."""

    variable: int
    kind: str                     # name | color | shape | material | group | binary
    word: str
    values: np.ndarray            # (M,), or (M, M) reference x landmark for binary, (M, M, M) for between
    landmark: int | None = None
    landmark2: int | None = None


@dataclass
class ChainTables:
    """Factors for the solver plus the cues they were made of."""

    factors: Factors
    variables: list[str]
    attributes: np.ndarray                     # (N, M) product of the attribute cues only
    cues: list[Cue] = field(default_factory=list)


def node_words(node, kind: str) -> list[str]:
    """The words of one attribute kind on a chain node (several colours allowed)."""
    if kind == "name":
        return [] if node.name in NAMELESS_WORDS else [node.name]
    many = getattr(node, kind + "s", None) or []
    one = getattr(node, kind)
    return list(many) if many else ([one] if one is not None else [])


def attribute_likelihood(objects: Sequence[PerceivedObject], kind: str, words: Sequence[str],
                         lexicon: LabelWeights) -> np.ndarray:
    """``min(1, sum_l w_l p(l|obj))`` per object over the labels the words cover; 1 if no word."""
    if not words:
        return np.ones(len(objects))
    weights: dict[str, float] = {}
    for word in words:
        for label, w in lexicon.label_weights(kind, word).items():
            weights[label] = max(weights.get(label, 0.0), float(w))
    out = np.zeros(len(objects))
    for i, o in enumerate(objects):
        probs = o.labels.get(kind, {})
        out[i] = min(1.0, sum(w * float(probs.get(label, 0.0)) for label, w in weights.items()))
    return out


def chain_tables(chain, objects: Sequence[PerceivedObject], relations: Relations,
                 lexicon: LabelWeights, candidates: np.ndarray | None = None,
                 scene: "wider.Scene | None" = None) -> ChainTables:
    """Build the N x M unary table and the relation edges of a ReferenceChain.

    ``candidates`` (optional (M,) 0/1 mask) restricts the target to a set of objects, and its
    superlatives are then taken among that set (a follow-up answer like "the left one").
    ``scene`` carries the speaker's frame and the object meant before (wider.py).
    """
    m = len(objects)
    scene = scene or wider.Scene(objects, relations)
    names = [node.variable for node in chain.nodes]
    index = {v: k for k, v in enumerate(names)}
    if chain.target not in index:
        raise LanguageError(f"the reference chain's target {chain.target} is not one of its variables {names}")
    target = index[chain.target]
    n = len(names)
    unary = np.ones((n, m))
    attrs = np.ones((n, m))
    cues: list[Cue] = []
    edges: list[Edge] = []
    triples: list[Triple] = []
    for k, node in enumerate(chain.nodes):
        head = np.ones(m)
        for kind in ATTRIBUTE_FIELDS:
            words = node_words(node, kind)
            if not words:
                continue
            values = attribute_likelihood(objects, kind, words, lexicon)
            cues.append(Cue(k, kind, " and ".join(words), values))
            attrs[k] *= values
            if kind == "name":
                head = values
        attribute = lambda kind, words: attribute_likelihood(objects, kind, words, lexicon)  # noqa: E731
        for kind, word, values in wider.restrictive(node, scene, attribute, head):
            cues.append(Cue(k, kind, word, values))
            attrs[k] *= values
        restrict = candidates is not None and k == target
        unary[k] = attrs[k] * (np.asarray(candidates, float) if restrict else 1.0)
        for g in node.most or []:
            if g not in GROUP_RELATIONS:
                raise LanguageError(f"I don't know the group relation '{g}' "
                                    f"(use one of {', '.join(GROUP_RELATIONS)}).", word=g)
            values = _group_values(relations, g, attrs[k], candidates if restrict else None)
            cues.append(Cue(k, "group", g, values))
            unary[k] = unary[k] * values
        weights = _weights(attrs[k], candidates if restrict else None)
        for kind, word, values in wider.ranks(node, scene, weights):
            cues.append(Cue(k, kind, word, values))
            unary[k] = unary[k] * values
        if node.relation is not None:
            if node.landmark not in index:
                raise LanguageError(f"'{node.relation}' on {node.variable} names no landmark in the chain")
            if node.relation_negated:     # "not in a box": in no box at all (a unary factor)
                land = attrs[index[node.landmark]]
                top = float(land.max(initial=0.0))
                values = wider.negated_relation(node, scene, land / top if top > 0 else land, weights)
                cues.append(Cue(k, "not", f"not {node.relation}", values))
                attrs[k] *= values
                unary[k] *= values
                continue
            if node.relation in BINARY_RELATIONS:
                mat = relations.binary[node.relation]
                edges.append(Edge(child=k, parent=index[node.landmark], matrix=mat))
                cues.append(Cue(k, "binary", node.relation, mat, landmark=index[node.landmark]))
                continue
            try:
                mat = wider.relation_matrix(node, scene, weights)
            except KeyError:
                raise LanguageError(f"I don't know the relation '{node.relation}'.", word=node.relation) from None
            if node.relation == "between":
                if node.landmark2 not in index:
                    raise LanguageError(f"'between' on {node.variable} needs two landmarks")
                triples.append(Triple(child=k, a=index[node.landmark], b=index[node.landmark2], tensor=mat))
            else:
                edges.append(Edge(child=k, parent=index[node.landmark], matrix=mat))
            cues.append(Cue(k, "relation", node.relation, mat, landmark=index[node.landmark],
                            landmark2=index.get(node.landmark2) if node.landmark2 else None))
    return ChainTables(Factors(unary=unary, edges=edges, target=target, triples=triples), names, attrs, cues)


def _weights(description: np.ndarray, candidates: np.ndarray | None) -> np.ndarray:
    """Look-alike weights for ranks: the candidates if given, else the description scaled to 1."""
    if candidates is not None:
        return np.asarray(candidates, float)
    top = float(description.max()) if description.size else 0.0
    return description / top if top > 0 else np.ones_like(description)


def _group_values(relations: Relations, name: str, description: np.ndarray,
                  candidates: np.ndarray | None) -> np.ndarray:
    """The superlative's vector: among candidates if given, else (improved) among look-alikes."""
    if candidates is not None:
        return relations.group_among(name, np.asarray(candidates, float))
    if relations.mode == "paper":
        return relations.group[name]
    top = float(description.max()) if description.size else 0.0
    if top <= 0.0:
        return relations.group[name]
    return relations.group_among(name, description / top)
