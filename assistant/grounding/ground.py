"""Ground a reference in a Percept: Eq. 3 solved, the target's posterior, and a reason if nothing fits.

``ground_chain`` is the entry point for a singular reference; ``ground_plural`` returns every
object a plural reference ("the green blocks") covers. The target posterior is, per
``grounding.posterior``, the marginal (sum-product: sum of b(g) over the other references'
groundings, normalised over the target; the default) or the max-marginal (max-product: the
best joint belief with the target fixed, normalised; its argmax is the paper's Eq. 2 answer).
Both solvers give the same numbers for either choice.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Sequence

import numpy as np

from assistant.grounding import wider
from assistant.grounding.likelihood import ChainTables, LabelWeights, chain_tables, node_words
from assistant.grounding.solver import Factors, solve
from perception.records import PerceivedObject, Percept
from perception.relations import Relations, binary_predicate, compute_relations
from robot.config import Config
from assistant.grounding.errors import GroundingError

RELATION_PHRASES = {"left": "to the left of", "right": "to the right of",
                    "in_front_of": "in front of", "behind": "behind"}
CANDIDATE_FLOOR = 1e-3          # candidates below this posterior are not listed
RELATION_FLOOR = 0.05           # a wider relation no pair of fitting objects reaches: nothing fits
RANK_FLOOR = 0.2                # an ordinal no object reaches ("the fifth block" of four): nothing fits
WIDER_PHRASES = {"on": "on", "under": "under", "in": "in", "contains": "with", "near": "next to",
                 "far": "far from", "closest": "closest to", "farthest": "farthest from", "bigger": "bigger than",
                 "smaller": "smaller than", "taller": "taller than", "shorter": "shorter than",
                 "wider": "wider than", "narrower": "narrower than", "between": "between"}


@dataclass
class Candidate:
    """One object the target may be, with its posterior probability."""

    segment: int
    id: str | None
    probability: float


@dataclass
class VariableGrounding:
    """Which object one reference X_n was grounded to (the JSON ``references`` entries)."""

    variable: str
    segment: int
    id: str | None
    labels: list[str]
    landmark: str | None = None
    landmark2: str | None = None             # "between": the second landmark's variable

    def to_json(self) -> dict:
        out = {"variable": self.variable, "id": self.id, "labels": list(self.labels)}
        if self.landmark is not None:
            out["landmark"] = self.landmark
        if self.landmark2 is not None:
            out["landmark2"] = self.landmark2
        return out


@dataclass
class Grounding:
    """The answer to "which object does this reference mean?"."""

    target: PerceivedObject | None           # None when nothing fits (see reason)
    probability: float                       # posterior of the target
    posterior: np.ndarray                    # (M,) over the percept's objects, sums to 1 (or all 0)
    candidates: list[Candidate]              # posterior >= CANDIDATE_FLOOR, best first
    ambiguous: bool                          # runner-up / best > grounding.ambiguity_ratio
    references: list[VariableGrounding]      # per variable, innermost first
    best_belief: float                       # max over assignments of b(g) (Eq. 3)
    solver: str
    posterior_kind: str                      # "marginal" | "max_marginal"
    reason: str | None = None
    timing_ms: float = 0.0
    annotation: str = ""

    @property
    def target_id(self) -> str | None:
        return None if self.target is None else self.target.id

    @property
    def segment(self) -> int | None:
        return None if self.target is None else self.target.segment

    @property
    def runner_up(self) -> Candidate | None:
        return self.candidates[1] if len(self.candidates) > 1 else None

    def ambiguous_candidates(self, ratio: float) -> list[Candidate]:
        """Candidates whose posterior is within ``ratio`` of the best (the ones to ask about)."""
        if not self.candidates:
            return []
        best = self.candidates[0].probability
        return [c for c in self.candidates if c.probability >= ratio * best]

    def to_json(self) -> dict:
        """The grounding part of the ``ground --json`` contract."""
        out: dict = {"target": self.target_id, "probability": round(float(self.probability), 6),
                     "ambiguous": bool(self.ambiguous),
                     "candidates": [{"id": c.id if c.id is not None else f"segment{c.segment}",
                                     "probability": round(c.probability, 6)} for c in self.candidates],
                     "references": [r.to_json() for r in self.references]}
        if self.reason is not None:
            out["reason"] = self.reason
        return out


def ground_chain(chain, percept: Percept, lexicon: LabelWeights, config: Config,
                 relations: Relations | None = None, candidates: Sequence[PerceivedObject] | None = None,
                 solver: str | None = None, previous: int | None = None, definite: bool = True) -> Grounding:
    """Solve Eq. 3 for a ReferenceChain over the percept's objects.

    ``candidates`` restricts the target (and its superlatives) to those objects; ``previous``
    is the segment the dialog meant before ("the other one"); an indefinite reference
    (``definite`` False: "a big red block") is never ambiguous: any that fits will do.
    """
    t0 = time.perf_counter()
    g = config.grounding
    objects = percept.objects
    if not objects:
        return _nothing(chain, "I see no objects at all.", t0, solver or g.solver, g.posterior)
    if relations is None:
        relations = compute_relations(objects, config.perception.relations)
    mask = None
    if candidates is not None:
        keep = {o.segment for o in candidates}
        mask = np.array([1.0 if o.segment in keep else 0.0 for o in objects])
    tables = chain_tables(chain, objects, relations, lexicon, mask, _scene(objects, relations, config, previous))
    if mask is not None:            # cues are judged among the candidates only
        tables.attributes[tables.factors.target] *= mask
    result = solve(tables.factors, solver or g.solver)
    raw = result.marginal if g.posterior == "marginal" else result.max_marginal
    total = float(raw.sum())
    posterior = raw / total if total > 0 else np.zeros_like(raw)
    reason = failure_reason(chain, tables, result.best_belief, g.min_probability,
                            {"name": g.min_cue_probability, "color": g.min_cue_probability,
                             "shape": g.min_cue_weak, "material": g.min_cue_weak})
    order = np.argsort(-posterior, kind="stable")
    cands = [Candidate(objects[i].segment, objects[i].id, float(posterior[i]))
             for i in order if posterior[i] >= CANDIDATE_FLOOR]
    if reason is not None:
        return _nothing(chain, reason, t0, result.solver, g.posterior, posterior, [], result.best_belief)
    best = int(order[0])
    ambiguous = definite and len(cands) > 1 and cands[1].probability > g.ambiguity_ratio * cands[0].probability
    refs = [VariableGrounding(node.variable, objects[j].segment, objects[j].id, list(node.labels), node.landmark,
                              node.landmark2)
            for node, j in zip(chain.nodes, result.assignments[best])]
    return Grounding(target=objects[best], probability=float(posterior[best]), posterior=posterior,
                     candidates=cands, ambiguous=ambiguous, references=refs, best_belief=result.best_belief,
                     solver=result.solver, posterior_kind=g.posterior, reason=None,
                     timing_ms=(time.perf_counter() - t0) * 1e3, annotation=chain.annotation)


def _scene(objects, relations: Relations, config: Config, previous: int | None) -> wider.Scene:
    index = next((k for k, o in enumerate(objects) if o.segment == previous), None) if previous is not None else None
    return wider.Scene(objects, relations, speaker=config.language.speaker, previous=index)


def _nothing(chain, reason: str, t0: float, solver: str, kind: str, posterior=None, cands=None,
             best_belief: float = 0.0) -> Grounding:
    return Grounding(target=None, probability=0.0, posterior=np.zeros(0) if posterior is None else posterior,
                     candidates=cands or [], ambiguous=False, references=[], best_belief=best_belief,
                     solver=solver, posterior_kind=kind, reason=reason,
                     timing_ms=(time.perf_counter() - t0) * 1e3, annotation=chain.annotation)


def describe_node(node, with_group: bool = False) -> str:
    """Words of one reference, e.g. "purple object", "leftmost red block", "wobbly block"."""
    words: list[str] = list(node.most) if with_group else []
    words += list(getattr(node, "props", None) or [])      # "flat", a taught "wobbly"
    for kind in ("color", "material", "shape"):
        words += node_words(node, kind)
    names = node_words(node, "name")
    words.append(names[0] if names else "object")
    return " ".join(words)


def _look_alikes(att: np.ndarray) -> np.ndarray:
    """(M,) bool: objects whose description fits at least half as well as the best one's (and
    above RELATION_FLOOR): "between the two mugs" is between two mugs, not two cups."""
    return att >= max(RELATION_FLOOR, 0.5 * float(att.max(initial=0.0)))


def failure_reason(chain, tables: ChainTables, best_belief: float, min_probability: float,
                   min_cue: dict[str, float]) -> str | None:
    """A sentence naming the cue nothing satisfies, or None when the reference can be grounded.

    ``min_cue[kind]``: an attribute word whose best object is below this matches nothing; a
    reference whose words together stay below half the smallest of their thresholds neither.
    """
    nodes = chain.nodes
    for k, node in enumerate(nodes):          # a word no object fits, then a combination none fits
        cues = [c for c in tables.cues if c.variable == k and c.kind in min_cue]
        if any(float(c.values.max(initial=0.0)) < min_cue[c.kind] for c in cues) or \
                (cues and float(tables.attributes[k].max(initial=0.0)) < 0.5 * min(min_cue[c.kind] for c in cues)):
            return f"I see no {describe_node(node)}."
    for c in tables.cues:                     # the wider language: ranks and relations that cannot hold
        fit = tables.attributes[c.variable] / max(float(tables.attributes[c.variable].max(initial=0.0)), 1e-12)
        if c.kind == "ordinal" and float((fit * c.values).max(initial=0.0)) < RANK_FLOOR:
            return f"I don't see that many {describe_node(nodes[c.variable])}s."
        if c.kind == "relation":
            att = tables.attributes
            rows = np.nonzero(att[c.variable] >= RELATION_FLOOR)[0]      # only these can reach the floor
            cols = np.nonzero(_look_alikes(att[c.landmark]))[0]         # landmarks: what fits their words
            values = c.values[np.ix_(rows, cols)] if c.values.ndim == 2 else c.values[rows][:, cols]
            if values.ndim == 3:                # between: the best second landmark for each pair
                second = att[c.landmark2] if c.landmark2 is not None else np.ones(values.shape[2])
                keep = np.nonzero(_look_alikes(second))[0]
                values = (values[:, :, keep] * second[keep].astype(values.dtype)[None, None, :]).max(
                    axis=2, initial=0.0)
            pair = att[c.variable][rows, None] * values * att[c.landmark][None, cols]
            if float(pair.max(initial=0.0)) < RELATION_FLOOR:
                return (f"I see no {describe_node(nodes[c.variable])} {WIDER_PHRASES.get(c.word, c.word)} "
                        f"the {describe_node(nodes[c.landmark], with_group=True)}.")
    if best_belief >= min_probability:
        return None
    for c in tables.cues:                     # relations: name the first that cannot hold
        if c.kind == "binary":
            child, land = nodes[c.variable], nodes[c.landmark]
            pair = tables.attributes[c.variable][:, None] * c.values * tables.attributes[c.landmark][None, :]
            np.fill_diagonal(pair, 0.0)
            if float(pair.max(initial=0.0)) < min_probability:
                return (f"I see no {describe_node(child)} {RELATION_PHRASES[c.word]} "
                        f"the {describe_node(land, with_group=True)}.")
    return f"Nothing I see fits '{chain.annotation}'."


def ground_plural(reference, percept: Percept, lexicon: LabelWeights, config: Config,
                  relations: Relations | None = None, previous: int | None = None) -> list[PerceivedObject]:
    """Every object a plural reference covers ("the green blocks", "the blocks left of the box").

    An object is in when its description (attributes and restrictive cues: "not blue", "in
    the back row") is at least half the best one and above ``grounding.min_cue_probability``;
    a superlative keeps the half of them on that side (Alg. 2 restricted to them, >= 0.5); a
    relation keeps those it holds for from the (singularly grounded) landmark. A count ("the
    two red blocks on the left", "both cups", "three blocks") takes exactly that many, the
    best by the cues; too few is a GroundingError ("I see only one cup."), and so is "both"
    over more than two. Raises GroundingError with a sentence when none is.
    """
    chain = reference.chain if hasattr(reference, "chain") else reference
    if chain is None:
        raise GroundingError("I don't know which objects you mean.")
    count = getattr(reference, "count", None)
    objects = percept.objects
    if relations is None:
        relations = compute_relations(objects, config.perception.relations)
    scene = _scene(objects, relations, config, previous)
    tables = chain_tables(chain, objects, relations, lexicon, scene=scene)
    t = tables.factors.target
    node = chain.nodes[t]
    attrs = tables.attributes[t]
    top = float(attrs.max(initial=0.0))
    keep = (attrs >= 0.5 * top) & (attrs >= config.grounding.min_cue_probability) if top > 0 else attrs > 1
    score = tables.factors.unary[t].copy()
    from perception.relations import paper_group   # restricted Alg. 2 count among the kept set
    cued = bool(node.most or node.ordinals or node.middle or node.speaker_most or node.relation)
    if count is None or cued:
        for g in node.most or []:
            frac = paper_group(g, relations.metrics, relations.config, keep.astype(float))
            keep &= frac >= 0.5
        rank_cues = [c for c in tables.cues if c.variable == t and c.kind in ("ordinal", "middle")]
        for c in rank_cues:
            keep &= c.values >= 0.5 * float(c.values[keep].max(initial=0.0))
    if node.relation is not None and not node.relation_negated:   # a negated one is in the description
        lands = _ground_landmarks(tables, config)
        if lands is None:
            keep[:] = False
        else:
            if node.relation in RELATION_PHRASES:
                keep &= binary_predicate(relations.metrics, relations.config)[node.relation][:, lands[0]]
            else:
                mat = wider.relation_matrix(node, scene, np.ones(len(objects)), plural=True)
                holds = mat[:, lands[0]] if mat.ndim == 2 else mat[:, lands[0], lands[1]]
                keep &= holds >= 0.5
                score = score * holds
            keep[lands] = False
    what = describe_node(node, with_group=True)
    if count is not None:
        n_keep = int(keep.sum())
        if n_keep < count:
            have = "no" if n_keep == 0 else "only " + _NUMBER.get(n_keep, str(n_keep))
            raise GroundingError(f"I see {have} {what}{'s' if n_keep != 1 else ''}.")
        definite = getattr(reference, "definite", True)
        if n_keep > count and not cued and (definite or getattr(reference, "quantifier", None) == "both"):
            raise GroundingError(f"I see {n_keep} {what}s, not {_NUMBER.get(count, count)}: which do you mean?")
        order = [i for i in np.argsort(-score, kind="stable") if keep[i]]
        keep[:] = False
        keep[order[:count]] = True
    picked = [o for o, k in zip(objects, keep) if k]
    if not picked:
        raise GroundingError(f"I see no {what}s"
                             + (f" {RELATION_PHRASES[node.relation]} the "
                                f"{describe_node(chain.node(node.landmark), with_group=True)}"
                                if node.relation in RELATION_PHRASES else "")
                             + ".")
    return picked


_NUMBER = {1: "one", 2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven", 8: "eight", 9: "nine"}


def _ground_landmarks(tables: ChainTables, config: Config) -> list[int] | None:
    """Indices of the objects the target's landmark(s) are grounded to (the target left out);
    the second landmark of "between" is another object than the first. None: nothing fits."""
    f = tables.factors
    t = f.target
    links = [(e.parent,) for e in f.edges if e.child == t] + [(tr.a, tr.b) for tr in f.triples if tr.child == t]
    edges = [e for e in f.edges if t not in (e.child, e.parent)]
    triples = [tr for tr in f.triples if t not in (tr.child, tr.a, tr.b)]
    unary = f.unary.copy()
    unary[t] = 1.0
    out: list[int] = []
    for land in links[0]:
        masked = unary.copy()
        masked[land, out] = 0.0
        result = solve(Factors(unary=masked, edges=edges, target=land, triples=triples), config.grounding.solver)
        if result.best_belief < config.grounding.min_probability:
            return None
        out.append(int(result.marginal.argmax()))
    return out
