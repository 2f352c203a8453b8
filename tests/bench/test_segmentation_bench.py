"""bench.segmentation: the gap scenes are valid layouts, and the object scoring's four outcomes."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from bench.segmentation import GAPS, KINDS, gap_scene, score_frame


@dataclass
class _Frame:
    depth: np.ndarray
    segmentation: np.ndarray
    body_ids: dict


@dataclass
class _Seg:
    pixels: np.ndarray


def test_gap_scenes_are_valid_and_cover_every_kind_and_gap():
    kinds, gaps = set(), set()
    for i in range(60):
        spec, meta = gap_scene(i)              # validate_layout runs inside
        assert set(meta) == {o.id for o in spec.objects}
        for kind, gap in meta.values():
            kinds.add(kind)
            if kind in ("row_same", "row_mixed", "pair", "handle"):
                gaps.add(gap)
    assert kinds == set(KINDS)
    assert gaps == set(GAPS)
    assert gap_scene(7)[0].objects == gap_scene(7)[0].objects     # seeded


def test_score_frame_exact_merged_split_missed_and_hidden():
    seg = np.full((10, 20), -1)
    seg[0:5, 0:5] = 1          # a: one clean segment -> exact
    seg[0:5, 6:10] = 2         # b and c merged into one segment
    seg[0:5, 10:12] = 3
    seg[6:10, 0:8] = 4         # d: two segments -> split
    seg[6:10, 10:20] = 5       # e: its segment holds 10 of 40 pixels -> missed
    seg[9, 19] = 6             # f: 1 visible pixel -> not counted
    frame = _Frame(np.ones((10, 20)), seg, {1: "a", 2: "b", 3: "c", 4: "d", 5: "e", 6: "f"})
    flat = lambda m: np.flatnonzero(m.reshape(-1))          # noqa: E731
    segs = [_Seg(flat(seg == 1)), _Seg(flat((seg == 2) | (seg == 3))),
            _Seg(flat((seg == 4) & (np.arange(20)[None, :] < 4))), _Seg(flat((seg == 4) & (np.arange(20)[None, :] >= 4))),
            _Seg(flat((seg == 5) & (np.arange(20)[None, :] < 11) & (np.arange(10)[:, None] < 8) ))]
    out = score_frame(frame, segs, ["a", "b", "c", "d", "e", "f"], min_pixels=5)
    assert out == {"a": "exact", "b": "merged", "c": "merged", "d": "split", "e": "missed"}


def test_edges_mode_beats_the_papers_clustering_on_close_objects(config):
    """Eight gap scenes (none of the 40 the constants were tuned on) through pybullet: edges keeps
    close objects apart where fast (the paper's 5 cm clustering) merges them. Floors sit near the
    200-scene figures (docs/PERCEPTION.md: segments, before the tower cuts, 85.0 % exact) and these
    eight scenes' (80.6 %, fast 50.7 %)."""
    from bench.segmentation import run

    edges, _ = run(8, config, start=120, mode="edges")
    fast, _ = run(8, config, start=120, mode="fast")
    assert len(edges.scores) >= 50
    assert edges.rate() >= 0.78
    assert edges.rate() >= fast.rate() + 0.25
    rows = [s for s in edges.scores if s.kind.startswith("row")]
    assert sum(s.outcome == "exact" for s in rows) >= 0.8 * len(rows)
