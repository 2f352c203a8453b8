"""What the robot saw and which object a sentence meant, as plain data (for the browser view and records).

Nothing here changes the session: a sentence is parsed and grounded again through the public
functions (``assistant.language.parser.parse``, ``assistant.grounding.ground.ground_chain``) on the
percept the turn used, and a pending question is read from ``session.manager.pending``.
"""
from __future__ import annotations

import logging
from dataclasses import asdict, dataclass, field

import numpy as np

from perception.records import ATTRIBUTE_KINDS, PerceivedObject, Percept
from robot.config import Config

log = logging.getLogger(__name__)
TOP_LABELS = 3          # labels per attribute kind kept in the plain data (the view's hover)


@dataclass
class CandidateView:
    """One object the reference may mean, with its posterior."""

    segment: int
    id: str | None
    probability: float


@dataclass
class GroundingView:
    """The grounding of one sentence's target (or destination landmark) reference."""

    text: str
    annotation: str | None = None
    target_segment: int | None = None
    target: str | None = None
    probability: float = 0.0
    ambiguous: bool = False
    candidates: list[CandidateView] = field(default_factory=list)
    references: list[dict] = field(default_factory=list)
    role: str = "target"                     # "target" | "landmark" | "answer"
    reason: str | None = None

    def to_json(self) -> dict:
        return asdict(self)


@dataclass
class QuestionView:
    """A clarification the robot is waiting for: one answer phrase per candidate."""

    question: str
    options: list[dict]                      # {"segment", "id", "answer"}: the words a click sends

    def to_json(self) -> dict:
        return asdict(self)


def top_labels(obj: PerceivedObject, k: int = TOP_LABELS) -> dict[str, list[list]]:
    """``{"color": [["red", 0.97], ...], ...}``: the k most probable labels of each kind."""
    out: dict[str, list[list]] = {}
    for kind in ATTRIBUTE_KINDS:
        probs = obj.labels.get(kind) or {}
        best = sorted(probs.items(), key=lambda kv: -kv[1])[:k]
        out[kind] = [[str(label), round(float(p), 4)] for label, p in best]
    return out


def object_json(obj: PerceivedObject) -> dict:
    """A perceived object as plain data (world metres, image bbox, top labels)."""
    return {"segment": int(obj.segment), "id": obj.id,
            "centroid": [round(float(v), 4) for v in np.asarray(obj.centroid, float)[:3]],
            "height": round(float(obj.height), 4), "width": round(float(obj.width), 4),
            "bbox": [int(v) for v in obj.bbox], "labels": top_labels(obj)}


def percept_json(percept: Percept | None) -> list[dict]:
    return [] if percept is None else [object_json(o) for o in percept.objects]


def _reference(cmd) -> tuple[object | None, str]:
    if getattr(cmd, "target", None) is not None:
        return cmd.target, "target"
    dest = getattr(cmd, "destination", None)
    return (dest.landmark, "landmark") if dest is not None and dest.landmark is not None else (None, "target")


def _from_grounding(view: GroundingView, g) -> GroundingView:
    view.annotation = view.annotation or getattr(g, "annotation", None) or None
    view.target_segment = g.segment
    view.target = g.target_id
    view.probability = round(float(g.probability), 4)
    view.ambiguous = bool(g.ambiguous)
    view.candidates = [CandidateView(int(c.segment), c.id, round(float(c.probability), 4)) for c in g.candidates]
    view.references = [r.to_json() for r in g.references]
    view.reason = g.reason
    return view


def explain(text: str, percept: Percept | None, lexicon, config: Config, pending=None) -> GroundingView | None:
    """The grounding of ``text`` on ``percept`` (None: the sentence names no object).

    ``pending`` (the manager's open question, if any): an answer is grounded among its candidates.
    Never raises: a sentence that cannot be parsed or grounded gives a view with ``reason``.
    """
    from assistant.grounding.ground import ground_chain, ground_plural
    from assistant.language.parser import parse

    view = GroundingView(text=text)
    try:
        cmd = parse(text, lexicon, config)
        ref, role = _reference(cmd)
        if pending is not None and ref is not None and (
                cmd.kind == "answer" or (getattr(cmd, "destination", None) is None and role == "target")):
            from assistant.grounding.describe import resolve_answer

            view.role = "answer"
            view.annotation = getattr(ref, "annotation", None)
            return _from_grounding(view, resolve_answer(ref, pending.candidates, pending.percept, lexicon, config))
        if ref is None or percept is None:
            return None
        view.role = role
        view.annotation = getattr(ref, "annotation", None)
        if getattr(ref, "chain", None) is None:
            view.reason = "it refers to what was said before"
            return view
        if getattr(ref, "plural", False):
            objs = ground_plural(ref, percept, lexicon, config)
            view.candidates = [CandidateView(int(o.segment), o.id, 1.0) for o in objs]
            view.target_segment = view.candidates[0].segment if objs else None
            view.target = objs[0].id if objs else None
            view.probability = 1.0 if objs else 0.0
            return view
        return _from_grounding(view, ground_chain(ref.chain, percept, lexicon, config,
                                                  definite=getattr(ref, "definite", True)))
    except Exception as e:  # noqa: BLE001 - the view must never break a turn
        log.debug("explaining %r failed", text, exc_info=True)
        view.reason = " ".join(str(e).split()) or type(e).__name__
        return view


def question(session, reply: str) -> QuestionView | None:
    """The open clarification of ``session`` as buttons (None when nothing is asked)."""
    from assistant.grounding.describe import describe_candidates

    pending = getattr(session.manager, "pending", None)
    candidates = getattr(pending, "candidates", None)
    if not candidates:
        return None
    try:
        phrases = describe_candidates(candidates, pending.percept, session.config)
    except Exception:  # noqa: BLE001 - without phrases the question stays typed-only
        log.debug("describing candidates failed", exc_info=True)
        return None
    options = [{"segment": int(o.segment), "id": o.id, "answer": phrase} for o, phrase in zip(candidates, phrases)]
    return QuestionView(question=reply, options=options)
