"""Edges mode keeps one object whole where its own edges cut it (perception/segmentation/edges.py),
and towers are cut at lit ledges (perception/towers.py); hand-built inputs with known answers."""
from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from perception.segmentation.common import cohesion
from perception.segmentation.edges import _halves, join_glass, join_low_pieces, join_nested
from perception.segmentation.fast import box3x3_count
from perception.towers import ledge_heights

R, H, Y = 0.035, 0.08, 0.70          # a cup: radius, height, centre ahead of the camera (m)


def _arc(rng: np.random.Generator, n: int, lo: float, hi: float, radius: float, z0: float, z1: float,
         y0: float = Y) -> np.ndarray:
    t = rng.uniform(lo, hi, n)
    return np.stack([radius * np.cos(t), y0 + radius * np.sin(t), rng.uniform(z0, z1, n)], 1)


def _cup(rng: np.random.Generator, y0: float = Y) -> tuple[np.ndarray, np.ndarray]:
    """Front piece (outer wall below the front rim) and back piece (back rim + inner back wall)."""
    front = _arc(rng, 200, np.pi, 2 * np.pi, R, 0.0, H, y0)
    back = np.vstack([_arc(rng, 40, 0.0, np.pi, R, H, H, y0), _arc(rng, 160, 0.0, np.pi, R - 0.003, 0.015, H, y0)])
    return front, back


def _block(rng: np.random.Generator, y0: float, top_only: bool) -> np.ndarray:
    """A 5 cm block's visible points from y0 (front face) back: top face, and the front face."""
    top = np.stack([rng.uniform(-0.025, 0.025, 150), rng.uniform(y0, y0 + 0.05, 150), np.full(150, 0.05)], 1)
    if top_only:
        return top
    face = np.stack([rng.uniform(-0.025, 0.025, 100), np.full(100, y0), rng.uniform(0.0, 0.05, 100)], 1)
    return np.vstack([top, face])


def test_a_cups_front_and_back_are_halves_but_blocks_and_cups_one_behind_another_are_not():
    rng = np.random.default_rng(0)
    front, back = _cup(rng)
    assert _halves(front, back)
    near, far = _block(rng, 0.65, False), _block(rng, 0.703, True)      # 3 mm apart
    assert not _halves(near, far)
    second = np.vstack(_cup(rng, Y + 2 * R + 0.003))
    assert not _halves(np.vstack([front, back]), second)


def _graph(pieces: list[np.ndarray], touching: list[tuple[int, int]]) -> tuple[np.ndarray, ...]:
    """Labels, neighbour pairs (10 between each touching pair of pieces) and points of ``pieces``."""
    lab = np.concatenate([np.full(len(p), k) for k, p in enumerate(pieces)])
    start = np.cumsum([0] + [len(p) for p in pieces])
    a = np.concatenate([start[i] + np.arange(10) for i, _ in touching] + [np.zeros(0, int)])
    b = np.concatenate([start[j] + np.arange(10) for _, j in touching] + [np.zeros(0, int)])
    return lab, a.astype(np.int64), b.astype(np.int64), np.vstack(pieces)


def test_join_nested_joins_a_cups_halves_of_one_colour_only():
    rng = np.random.default_rng(1)
    front, back = _cup(rng)
    lab, a, b, q = _graph([front, back], [(0, 1)])
    same = np.zeros((len(q), 3))
    joined = join_nested(lab, a, b, q, same, 20.0)
    assert len(np.unique(joined)) == 1
    other = same.copy()
    other[lab == 1] = [0.0, 40.0, 0.0]                                  # a red and a green cup half
    assert len(np.unique(join_nested(lab, a, b, q, other, 20.0))) == 2
    near, far = _block(rng, 0.65, False), _block(rng, 0.703, True)
    lab, a, b, q = _graph([near, far], [(0, 1)])
    assert len(np.unique(join_nested(lab, a, b, q, np.zeros((len(q), 3)), 20.0))) == 2


def test_a_floor_patch_in_the_middle_of_a_box_joins_the_box_and_a_flat_thing_beside_it_does_not():
    rng = np.random.default_rng(2)
    n = 400
    t = rng.uniform(0, 1, n)                               # walls: the outline of a 20 x 16 cm box, 8 cm high
    walls = np.stack([np.where(t < 0.5, rng.uniform(-0.1, 0.1, n), np.sign(t - 0.75) * 0.1),
                      np.where(t < 0.5, Y + np.sign(t - 0.25) * 0.08, Y + rng.uniform(-0.08, 0.08, n)),
                      rng.uniform(0.0, 0.08, n)], 1)
    floor = np.stack([rng.uniform(-0.02, 0.02, 60), rng.uniform(Y - 0.02, Y + 0.02, 60), np.full(60, 0.012)], 1)
    flat = np.stack([rng.uniform(0.2, 0.24, 60), rng.uniform(Y - 0.02, Y + 0.02, 60), np.full(60, 0.012)], 1)
    pts = np.vstack([walls, floor, flat])
    lab = np.concatenate([np.zeros(n, int), np.ones(60, int), np.full(60, 2)])
    # image pixels: the walls' box holds the floor patch and not the flat thing (to its right)
    rows = np.concatenate([rng.integers(0, 40, n), rng.integers(15, 25, 60), rng.integers(15, 25, 60)])
    cols = np.concatenate([rng.integers(0, 50, n), rng.integers(20, 30, 60), rng.integers(60, 70, 60)])
    pix = rows * 100 + cols
    code = np.zeros((len(pts), 3))
    out = join_low_pieces(lab, pts, pts[:, :2], pts[:, 2], pix, 100, code, 20.0)
    assert out[n] == out[0] and out[-1] != out[0]


def _two_pieces(gap: float, holes: bool) -> tuple[np.ndarray, ...]:
    """Two 10 x 10 px pieces side by side in a 20 x 40 image, ``gap`` m apart in 3-D, with every
    fifth pixel of their boxes lacking depth when ``holes`` (glass)."""
    width = 40
    pix = np.array([r * width + c for c0 in (5, 20) for r in range(5, 15) for c in range(c0, c0 + 10)])
    lab = np.repeat([0, 1], 100)
    x = np.where(lab == 0, (pix % width - 5) * 0.002, 0.018 + gap + (pix % width - 20) * 0.002)
    pts = np.stack([x, (pix // width) * 0.002, np.full(len(pix), 1.3)], 1)
    valid = np.ones((20, width), bool)
    if holes:
        valid.reshape(-1)[pix[::5]] = False
    return lab, pts, pix, valid


def test_glass_pieces_of_one_colour_join_across_dropouts_and_others_do_not():
    code = np.zeros((200, 3))
    lab, pts, pix, valid = _two_pieces(0.015, holes=True)
    assert len(np.unique(join_glass(lab, pts, pix, valid, code, 20.0))) == 1
    lab, pts, pix, valid = _two_pieces(0.015, holes=False)          # two blocks 1.5 cm apart
    assert len(np.unique(join_glass(lab, pts, pix, valid, code, 20.0))) == 2
    lab, pts, pix, valid = _two_pieces(0.04, holes=True)            # two glasses 4 cm apart
    assert len(np.unique(join_glass(lab, pts, pix, valid, code, 20.0))) == 2


def test_box3x3_count_counts_the_neighbourhood():
    mask = np.zeros((4, 4), bool)
    mask[1, 1] = mask[1, 2] = True
    counts = box3x3_count(mask)
    assert counts[1, 1] == 2 and counts[0, 0] == 1 and counts[3, 3] == 0 and counts[2, 3] == 1


def test_cohesion_tells_a_region_from_speckle():
    width = 50
    region = np.array([r * width + c for r in range(10, 20) for c in range(10, 20)])
    assert cohesion(region, width) > 0.95
    rng = np.random.default_rng(3)
    speckle = np.sort(rng.choice(region, 25, replace=False))
    assert cohesion(speckle, width) < 0.6


def _tower_view(ledge: bool) -> tuple[SimpleNamespace, np.ndarray]:
    """A 20-row image of a block tower: six lit top-face rows, then dark front faces (height
    falling 6 mm a row), one of them lit (the lower block's top peeking out) when ``ledge``."""
    width, cols = 100, np.arange(10)
    pixels, colors, z = [], [], []
    for r in range(20):
        lit = r < 6 or (ledge and r == 12)
        pixels.append(r * width + 40 + cols)
        colors.append(np.tile([230, 170, 60] if lit else [120, 80, 25], (10, 1)))
        z.append(np.full(10, 0.08 if r < 6 else 0.078 - 0.006 * (r - 6)))
    view = SimpleNamespace(pixels=np.concatenate(pixels), colors=np.vstack(colors).astype(np.uint8))
    return view, np.concatenate(z)


def test_a_lit_row_between_dark_front_faces_is_a_ledge_and_none_is_found_without_it():
    view, z = _tower_view(ledge=True)
    assert ledge_heights(view, 100, z, 0.08) == [pytest.approx(0.078 - 0.036)]
    view, z = _tower_view(ledge=False)
    assert ledge_heights(view, 100, z, 0.08) == []


@pytest.mark.parametrize("scene", ["rbt04_02", "rbt04_19", "rbt06_15", "rbt04_15", "rbt08_02", "rbt08_05"])
def test_benchmark_scenes_whose_box_cup_or_speckled_block_came_apart_segment_exactly(config, scene):
    """A white box (floor patches far from its walls, lit rim vs shaded walls), pink cups (outer
    wall vs the inside seen over the rim) and a light-blue block (texture speckle on its lit top)
    were two or more segments each in edges mode, and glass cups lost half their pixels to the
    opening at their depth dropouts; every object is exactly one now."""
    from bench.dataset import load_dataset
    from bench.segmentation import score_frame
    from perception.segmentation import segment
    from robot.sim.kinect import Kinect
    from robot.sim.scene import build_scene
    from robot.sim.world import World

    data = load_dataset(config)
    entry = next(e for e in data.scenes if e.id == scene)
    spec = data.load_spec(entry)
    with World(config, seed=entry.seed) as world:
        build_scene(world, spec)
        frame = Kinect(world, config.camera).capture(np.random.default_rng(entry.seed))
    cfg = config.perception.segmentation
    res = segment(frame, cfg, np.random.default_rng(entry.seed), mode="edges")
    outcome = score_frame(frame, res.segments, [o.id for o in spec.objects], cfg.min_cluster_points)
    assert set(outcome.values()) == {"exact"}, outcome


def _box_and_contents(rng: np.random.Generator) -> tuple[list, np.ndarray, np.ndarray]:
    """Segments over a flat cloud (identity support frame): a white 16 cm box (walls 7 cm),
    a red block in it, a small white floor patch between them, and a small white patch on the
    table outside the box."""
    from perception.segmentation.common import Segment

    wall = np.vstack([np.stack([rng.uniform(-0.08, 0.08, 300), np.full(300, y), rng.uniform(0, 0.07, 300)], 1)
                      for y in (0.62, 0.78)] +
                     [np.stack([np.full(300, x), rng.uniform(0.62, 0.78, 300), rng.uniform(0, 0.07, 300)], 1)
                      for x in (-0.08, 0.08)])
    block = np.stack([rng.uniform(-0.02, 0.03, 300), rng.uniform(0.68, 0.73, 300), rng.uniform(0.0, 0.05, 300)], 1)
    patch = np.stack([rng.uniform(0.035, 0.05, 60), rng.uniform(0.69, 0.72, 60), rng.uniform(0.004, 0.012, 60)], 1)
    outside = patch + np.array([0.2, 0.0, 0.0])
    parts = [wall, block, patch, outside]
    cloud = np.vstack(parts)
    rgb = np.vstack([np.full((len(wall), 3), 200), np.tile([170, 25, 30], (len(block), 1)),
                     np.full((len(patch), 3), 250), np.full((len(outside), 3), 250)]).astype(np.uint8)
    start = np.cumsum([0] + [len(p) for p in parts])
    segments = [Segment(np.arange(start[k], start[k + 1])) for k in range(len(parts))]
    return segments, rgb.reshape(-1, 1, 3), cloud


def test_a_containers_floor_patch_goes_back_to_it_but_nothing_else_does():
    from perception.segmentation.edges import absorb_floor_patches

    segments, rgb, cloud = _box_and_contents(np.random.default_rng(4))
    out = absorb_floor_patches(segments, rgb, cloud, np.eye(4), delta=20.0)
    sizes = sorted(len(s.pixels) for s in out)
    assert sizes == [60, 300, 1260], sizes          # box + its floor patch; the block; the patch outside
    red = segments[1].pixels
    assert any(np.array_equal(s.pixels, red) for s in out)


def test_pieces_give_ufunc_at_minima_maxima_and_mask_members():
    from perception.segmentation.fast import Pieces

    rng = np.random.default_rng(5)
    lab = rng.permutation(np.repeat(np.arange(9), rng.integers(1, 40, 9)))
    vals = rng.normal(size=(len(lab), 3))
    pieces = Pieces(lab)
    lo, hi = np.full((9, 3), np.inf), np.full((9, 3), -np.inf)
    np.minimum.at(lo, lab, vals)
    np.maximum.at(hi, lab, vals)
    assert np.array_equal(pieces.min(vals), lo) and np.array_equal(pieces.max(vals), hi)
    assert all(np.array_equal(pieces.members(k), np.flatnonzero(lab == k)) for k in range(9))


def test_nearest_within_reach_matches_a_tree_of_all_targets():
    from scipy.spatial import cKDTree

    from perception.segmentation.edges import _nearest

    rng = np.random.default_rng(6)
    pts = rng.uniform(-0.3, 0.3, (4000, 3)).astype(np.float32)
    targets = np.arange(0, 4000, 2)
    groups = [np.arange(1, 400, 2), np.arange(2001, 2101, 2)]
    for reach in (0.01, 0.03):
        d_all, j_all = cKDTree(pts[targets]).query(pts[np.concatenate(groups)], k=1, distance_upper_bound=reach)
        d, j = (np.concatenate(v) for v in zip(*_nearest(pts, targets, groups, reach)))
        found = np.isfinite(d_all)
        assert np.array_equal(d, d_all) and np.array_equal(j[found], targets[j_all[found]]) and (j[~found] == -1).all()
