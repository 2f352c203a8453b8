"""Why an instruction was grounded to the wrong object: segmentation, attributes, relations, parse.

The classes (first match wins):
  parse: unknown word | parse: no object reference | parse: error   (the parser gave no chain)
  parse: wrong annotation                                            (chain differs from what was meant)
  segmentation: miss | merge | split                                 (full perception: a referent's segment)
  attribute: name | color | shape | material                         (the top label of a referent, or of the
                                                                      wrongly chosen object, contradicts a cue)
  relation: perceived geometry        (full fails, oracle succeeds, attributes fine: relations on perceived geometry)
  grounding: attribute probabilities  (full fails, oracle succeeds, no relation cue: soft label products)
  relation: group | relation: binary  (oracle fails too: the relation model disagrees with the truth semantics)
  benchmark: truth changed when settling (the instruction is no longer unique in the settled scene)
  grounding: other
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from bench.truth import Ref, TrueObject

COVER_FRACTION = 0.3         # a segment "covers" an object when it has this share of its pixels
SPLIT_FRACTION = 0.2


@dataclass
class SegmentationReport:
    """How the segments of one frame match the true objects (simulator masks, scoring only)."""

    missed: list[str] = field(default_factory=list)
    merged: list[list[str]] = field(default_factory=list)
    split: list[str] = field(default_factory=list)


def segmentation_report(frame: Any, percept: Any) -> SegmentationReport:
    """Missed, merged and split objects of ``percept`` against the frame's true pixel masks."""
    ids = sorted(set(frame.body_ids.values()))
    pixels = {sid: int(frame.mask_of(sid).sum()) for sid in ids}
    uid_to_id = dict(frame.body_ids)
    cover: dict[str, list[float]] = {sid: [] for sid in ids}
    report = SegmentationReport()
    for obj in percept.objects:
        if obj.pixel_mask is None:
            continue
        uids, counts = np.unique(frame.segmentation[obj.pixel_mask], return_counts=True)
        covered = []
        per_id: dict[str, int] = {}
        for uid, n in zip(uids.tolist(), counts.tolist()):
            sid = uid_to_id.get(int(uid))
            if sid is not None:
                per_id[sid] = per_id.get(sid, 0) + int(n)
        for sid, n in per_id.items():
            share = n / max(pixels[sid], 1)
            cover[sid].append(share)
            if share >= COVER_FRACTION:
                covered.append(sid)
        if len(covered) >= 2:
            report.merged.append(sorted(covered))
    have_masks = any(o.pixel_mask is not None for o in percept.objects)
    for sid in ids:
        if have_masks:
            if not any(s >= COVER_FRACTION for s in cover[sid]):
                report.missed.append(sid)
            if sum(s >= SPLIT_FRACTION for s in cover[sid]) >= 2:
                report.split.append(sid)
        elif percept.by_id(sid) is None:
            report.missed.append(sid)
    return report


def _top(labels: dict[str, dict[str, float]], kind: str) -> str | None:
    dist = labels.get(kind) or {}
    return max(dist, key=dist.get) if dist else None


def annotation_mismatch(chain: Any, ref: Ref, lexicon: Any) -> str | None:
    """How the parsed chain differs from the description the writer meant (None if it does not)."""
    node = chain.node(chain.target)
    for meant in ref.nodes():
        if node is None:
            return "landmark missing"
        if node.relation != meant.relation:
            return f"relation {node.relation} for {meant.relation}"
        if set(node.most) != set(meant.most):
            return f"group {sorted(node.most)} for {sorted(meant.most)}"
        for kind in ("name", "color", "shape", "material"):
            cue = next((c for c in meant.cues if c.kind == kind), None)
            got = getattr(node, kind)
            if cue is None and got is not None:
                return f"extra {kind} '{got}'"
            if cue is not None and got is None:
                return f"{kind} '{cue.word}' missing"
            if cue is not None:
                try:
                    weights = lexicon.label_weights(kind, got)
                except Exception:  # noqa: BLE001 - a word the lexicon cannot weigh
                    weights = {}
                if weights.get(cue.label, 0.0) <= 0.0:
                    return f"{kind} '{cue.word}' read as '{got}'"
        node = chain.node(node.landmark) if node.landmark else None
        if meant.landmark is None and node is not None:
            return "extra landmark"
    return None


def classify(ins: Any, res: Any, chain: Any, out: Any, percept: Any, perception: str, oracle_ok: bool,
             refs: list[tuple[Ref, TrueObject | None]], seg: SegmentationReport, lexicon: Any) -> tuple[str, str]:
    """(failure class, detail) of one wrong outcome."""
    if res.parse_error is not None:
        if res.parse_error.startswith("unknown word"):
            return "parse: unknown word", res.parse_error
        if res.parse_error.startswith("no object reference"):
            return "parse: no object reference", res.parse_error
        return "parse: error", res.parse_error
    try:
        mismatch = annotation_mismatch(chain, ins.ref, lexicon)
    except Exception as exc:  # noqa: BLE001
        mismatch = f"chain unreadable ({type(exc).__name__})"
    if mismatch is not None:
        return "parse: wrong annotation", f"{mismatch} [{chain.annotation}]"
    if perception == "full":
        ids = [obj.id for _, obj in refs if obj is not None]
        for sid in ids:
            if sid in seg.missed:
                return "segmentation: miss", sid
        for group in seg.merged:
            if any(sid in group for sid in ids):
                return "segmentation: merge", "+".join(group)
        for sid in ids:
            if sid in seg.split:
                return "segmentation: split", sid
        for node, obj in refs:
            seen = percept.by_id(obj.id) if obj is not None else None
            if seen is None:
                continue
            for cue in node.cues:
                top = _top(seen.labels, cue.kind)
                if top is not None and top not in cue.covers:
                    return f"attribute: {cue.kind}", f"{obj.id} {cue.label} seen as {top}"
        wrong = percept.by_id(out.predicted) if out.predicted else None
        if wrong is not None:
            for cue in ref_cues(ins.ref):
                top = _top(wrong.labels, cue.kind)
                if top is not None and top in cue.covers:
                    return f"attribute: {cue.kind}", f"{wrong.id} seen as {top} ('{cue.word}')"
        if oracle_ok:
            counts = ins.cues()
            if counts["group"] or counts["binary"]:
                return "relation: perceived geometry", _relations_used(ins.ref)
            return "grounding: attribute probabilities", out.reason or ""
    if not res.truth_ok:
        return "benchmark: truth changed when settling", ins.id
    counts = ins.cues()
    if counts["binary"]:
        return "relation: binary", _relations_used(ins.ref)
    if counts["group"]:
        return "relation: group", _relations_used(ins.ref)
    return "grounding: other", out.reason or ""


def ref_cues(ref: Ref) -> list:
    return list(ref.cues)


def _relations_used(ref: Ref) -> str:
    parts = []
    for node in ref.nodes():
        parts.extend(node.most)
        if node.relation:
            parts.append(node.relation)
    return " ".join(parts)
