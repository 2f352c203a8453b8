"""Edge segmentation: objects that touch or stand a few millimetres apart stay separate.

The paper clusters points within 5 cm of each other, so people's rows of blocks 3 cm apart become
one object. Here the organised depth image is cut where a person sees a boundary:

* a **depth step** between neighbouring pixels larger than the sensor's own noise at that range
  (Kinect disparity quantisation grows with depth², so the step is ``edge_base + edge_noise·z²``);
* a **colour edge**: neighbours whose shading-tolerant colour codes differ by ``edge_color``.

The pieces the colour edges leave are joined again when they touch without a depth step and their
mean colours agree (texture, highlights and shading fragment one object; two touching objects of
different colours stay apart), and crumbs too small to be an object join the neighbour they touch
or the nearest whole piece within 2 cm. Across a depth step, only pieces that one object's own
shape explains are joined: one inside the other's footprint (a box's wall and rim), an open
container's front and back (a cup's outer wall and the inside seen over its rim), glass pieces
(the sensor loses part of glass) and floor patches inside a container. Two same-coloured blocks a
few millimetres apart show the floor between them, and that is the boundary. The colour split,
tower and contents stages follow as in the fast mode. Mode ``edges`` in
``perception.segmentation.mode``.
"""
from __future__ import annotations

import time

import numpy as np

from perception import fastnp
from perception.cloud import gravity_aligned_transform, norm3, transform
from perception.segmentation.common import Segment, SegmentationResult, colour_code, ms_since
from perception.segmentation.fast import (MIN_PART_PIXELS, Pieces, components, finish_segments, grid_edges,
                                          label_parts, support_stage)
from perception.settings import SegmentationConfig

CRUMB_PIXELS = 40            # pieces smaller than this join the neighbour they share most edges with
MIN_SHARED_EDGES = 3         # pieces touch when at least this many neighbour pairs join them
CONTINUITY_TOLERANCE = 0.05  # m: the colour split's "pieces farther apart" tolerance in this mode
BRIDGE_SPANS = (2, 3, 4)     # px: neighbours this far apart with only depth dropouts between are joined
LOW_PIECE = 0.02             # m: a piece no higher than this is a container's floor or an object's foot
LOW_PIECE_PIXELS = 400       # ... when it is this small; it joins the piece whose image box holds it
LOW_PIECE_REACH = 0.03       # m: ... if that piece comes this close
FRAGMENT_PIXELS = 80         # pieces this small (a glass rim cut off by dropouts) join a piece of
FRAGMENT_REACH = 0.02        # their colour this close (m), or any piece if under CRUMB_REACH_PIXELS
CRUMB_REACH_PIXELS = 50
NESTED_SHARE = 0.6           # a piece this much inside another's footprint (and of its colour) is part of it
FOOTPRINT_MARGIN = 0.005     # m: footprint rectangles grown by this (noise on the silhouette)
CONTAINER_WALLS = 0.03       # m: a piece with this height spread can hold a low piece in its footprint
MIN_NESTED_PIXELS = 10       # smaller pieces are the crumbs' business
RIM_LEVEL = 0.01             # m: an open container's front and back rims agree in height this well ...
RIM_DEPTH = 0.015            # ... and both halves lie mostly this far below the rim
HALVES_X_SHARE = 0.7         # ... span the same left-right extent (this share of the narrower) ...
HALVES_Y_GAP = 0.01          # m: ... meet front to back (glass loses rim pixels) ...
HALVES_ELONGATION = 1.5      # ... into one footprint no longer than this times its width (two cups
                             # one behind the other are twice as long)
GLASS_PIECE_PIXELS = 60      # halves this big are also paired when their boxes come within ...
GLASS_REACH = 0.015          # m (glass loses the pixels that would make them touch in the image)
GLASS_DROPOUT = 0.05         # share of missing depth readings in a piece's image box that marks glass
GLASS_JOIN_REACH = 0.02      # m: glass pieces of one colour this close are one object
PATCH_TOP = 0.025            # m: a segment no higher than this (the lowest catalogue object, a tape,
PATCH_PIXELS = 200           # is 1.5 cm tall but five times this size) and this small, of its
PATCH_SHARE = 0.8            # container's colour and this much inside its footprint, is its floor


def _union(n: int, pairs: np.ndarray) -> np.ndarray:
    """Component label of ``n`` pieces joined by the (k, 2) ``pairs``."""
    if len(pairs) == 0:
        return np.arange(n)
    return components(n, pairs[:, 0], pairs[:, 1])


def piece_means(lab: np.ndarray, code: np.ndarray, size: np.ndarray) -> np.ndarray:
    """(n, 3) mean colour code of each piece label (``size``: its pixel count)."""
    n = len(size)
    return np.stack([np.bincount(lab, code[:, k], minlength=n) for k in range(3)], 1) / np.maximum(size, 1)[:, None]


def join_pieces(lab: np.ndarray, a: np.ndarray, b: np.ndarray, code: np.ndarray, delta: float) -> np.ndarray:
    """Piece labels after re-joining colour fragments: pieces that share ``MIN_SHARED_EDGES``
    depth-continuous neighbour pairs and whose mean colour codes differ by less than ``delta``,
    and crumbs (< ``CRUMB_PIXELS``) with the touching piece they share most pairs with."""
    n = int(lab.max()) + 1 if len(lab) else 0
    la, lb = lab[a], lab[b]
    cross = la != lb
    if n == 0 or not cross.any():
        return lab
    lo, hi = np.minimum(la[cross], lb[cross]), np.maximum(la[cross], lb[cross])
    pairs, shared = np.unique(np.stack([lo, hi], 1), axis=0, return_counts=True)
    size = np.bincount(lab, minlength=n)
    mean = piece_means(lab, code, size)
    similar = norm3(mean[pairs[:, 0]] - mean[pairs[:, 1]]) < delta
    join = pairs[(shared >= MIN_SHARED_EDGES) & similar]
    crumbs = []
    for k in np.flatnonzero(size < CRUMB_PIXELS):
        touching = (pairs[:, 0] == k) | (pairs[:, 1] == k)
        if touching.any():
            best = np.flatnonzero(touching)[int(np.argmax(shared[touching]))]
            crumbs.append(pairs[best])
    if crumbs:
        join = np.concatenate([join, np.array(crumbs)])
    return _union(n, join)[lab]


def _rect(xy: np.ndarray) -> np.ndarray:
    """(4,) x0, y0, x1, y1: the 2nd-98th percentile box of support-frame ``xy`` points, grown by
    ``FOOTPRINT_MARGIN``."""
    lo, hi = fastnp.percentile(xy, [2, 98])
    return np.concatenate([lo - FOOTPRINT_MARGIN, hi + FOOTPRINT_MARGIN])


def _inside_share(xy: np.ndarray, rect: np.ndarray) -> float:
    """Fraction of ``xy`` points inside ``rect``."""
    return float(np.mean((xy[:, 0] >= rect[0]) & (xy[:, 1] >= rect[1]) & (xy[:, 0] <= rect[2]) & (xy[:, 1] <= rect[3])))


def _halves(qi: np.ndarray, qj: np.ndarray) -> bool:
    """Two pieces (support-frame points) are the front and the back of one open container: rims
    at one height, both mostly below it (the outer wall in front, the inner wall seen over the
    front rim behind), the same left-right extent, and footprints that meet front to back into
    one about as long as wide. A block seen behind another shows mostly its top."""
    zi, zj = np.sort(qi[:, 2]), np.sort(qj[:, 2])
    top_i, top_j = fastnp.percentile_sorted(zi, 95), fastnp.percentile_sorted(zj, 95)
    if abs(top_i - top_j) > RIM_LEVEL:
        return False
    if fastnp.median_sorted(zi) > top_i - RIM_DEPTH or fastnp.median_sorted(zj) > top_j - RIM_DEPTH:
        return False
    ri, rj = _rect(qi[:, :2]), _rect(qj[:, :2])
    x_overlap = min(ri[2], rj[2]) - max(ri[0], rj[0])
    y_overlap = min(ri[3], rj[3]) - max(ri[1], rj[1])
    union_x = max(ri[2], rj[2]) - min(ri[0], rj[0])
    union_y = max(ri[3], rj[3]) - min(ri[1], rj[1])
    return (x_overlap >= HALVES_X_SHARE * min(ri[2] - ri[0], rj[2] - rj[0]) and y_overlap >= -HALVES_Y_GAP
            and union_y <= HALVES_ELONGATION * union_x)


def join_nested(lab: np.ndarray, a: np.ndarray, b: np.ndarray, q: np.ndarray, code: np.ndarray,
                delta: float) -> np.ndarray:
    """Pieces that touch in the image across a depth step (``a``, ``b``: every kept neighbour
    pair, and those bridged over dropouts), agree in colour, and are parts of one object: one's
    support-frame footprint lies mostly inside the other's (a box's wall and its rim), or they are
    an open container's front and back (``_halves``: a cup's outer wall and the inside seen over
    its front rim). Two same-coloured
    blocks side by side or one behind the other have footprints apart, and stay two. ``q``: the
    pieces' support-frame points (z = height above the plane)."""
    n = int(lab.max()) + 1 if len(lab) else 0
    if n < 2:
        return lab
    la, lb = lab[a], lab[b]
    cross = la != lb
    lo, hi = np.minimum(la[cross], lb[cross]), np.maximum(la[cross], lb[cross])
    pairs, shared = np.unique(np.stack([lo, hi], 1), axis=0, return_counts=True)
    touching = {(int(i), int(j)) for (i, j) in pairs[shared >= MIN_SHARED_EDGES].tolist()}
    pieces = Pieces(lab)
    size = pieces.size
    mean = piece_means(lab, code, size)
    big = np.flatnonzero(size >= GLASS_PIECE_PIXELS)          # glass halves need not touch in the image
    lo3, hi3 = pieces.min(q), pieces.max(q)
    near = np.all((lo3[big, None] - GLASS_REACH <= hi3[None, big]) & (lo3[None, big] - GLASS_REACH <= hi3[big, None]), -1)
    close = {(int(big[i]), int(big[j])) for i, j in zip(*np.nonzero(np.triu(near, 1)))}
    members: dict[int, np.ndarray] = {}

    def take(k: int) -> np.ndarray:
        if k not in members:
            members[k] = q[pieces.members(k)]
        return members[k]

    join = []
    for i, j in sorted(touching | close):
        small, large = (i, j) if size[i] <= size[j] else (j, i)
        if size[small] < MIN_NESTED_PIXELS or norm3(mean[i] - mean[j]) >= delta:
            continue
        nested = (i, j) in touching and _inside_share(take(small)[:, :2], _rect(take(large)[:, :2])) >= NESTED_SHARE
        if nested or _halves(take(i), take(j)):
            join.append((i, j))
    return _union(n, np.array(join))[lab] if join else lab


def join_glass(lab: np.ndarray, pts: np.ndarray, pix: np.ndarray, valid: np.ndarray, code: np.ndarray,
               delta: float) -> np.ndarray:
    """Glass pieces (many missing depth readings in their image box: the sensor loses part of
    glass) of one colour within ``GLASS_JOIN_REACH`` of each other join: dropouts and highlight
    streaks cut a glass cup into pieces that touch nowhere in the image."""
    from scipy.spatial import cKDTree

    pieces = Pieces(lab)
    if pieces.n < 2:
        return lab
    size = pieces.size
    cand = np.flatnonzero(size >= MIN_NESTED_PIXELS)
    r0, c0, r1, c1 = image_boxes(pieces, pix, valid.shape[1])[cand].T
    hole = ~valid                   # missing readings counted in the candidates' boxes only
    missing = np.array([np.count_nonzero(hole[a:b + 1, c:d + 1])
                        for a, c, b, d in zip(r0.tolist(), c0.tolist(), r1.tolist(), c1.tolist())], np.int64)
    glassy = cand[missing >= GLASS_DROPOUT * (r1 - r0 + 1) * (c1 - c0 + 1)]
    if len(glassy) < 2:
        return lab
    mean = piece_means(lab, code, size)
    trees = {int(k): cKDTree(pts[pieces.members(k)]) for k in glassy}
    join = [(i, j) for x, i in enumerate(glassy) for j in glassy[x + 1:]
            if norm3(mean[i] - mean[j]) < delta
            and trees[int(i)].sparse_distance_matrix(trees[int(j)], GLASS_JOIN_REACH).nnz > 0]
    return _union(pieces.n, np.array(join))[lab] if join else lab


def image_boxes(pieces: Pieces, pix: np.ndarray, width: int) -> np.ndarray:
    """(n, 4) int row0, col0, row1, col1 (inclusive) image box of each piece (``pix``: the nodes'
    flat pixel indices)."""
    rows, cols = pix // width, pix % width
    return np.stack([pieces.min(rows), pieces.min(cols), pieces.max(rows), pieces.max(cols)], 1)


def bridge_edges(keep: np.ndarray, valid: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Pixel pairs 2-4 apart along a row or column, both kept, with only pixels without a depth
    reading between them: glass and dark surfaces lose scattered pixels, which are not edges."""
    h, w = keep.shape
    hole = ~valid
    out_a, out_b = [], []
    for span in BRIDGE_SPANS:
        for axis in (0, 1):
            n = (h if axis == 0 else w) - span
            if n <= 0:
                continue
            take = (lambda m, k: m[k:k + n, :]) if axis == 0 else (lambda m, k: m[:, k:k + n])
            ok = take(keep, 0) & take(keep, span)
            for k in range(1, span):
                ok &= take(hole, k)
            a = np.flatnonzero(np.pad(ok, ((0, span), (0, 0)) if axis == 0 else ((0, 0), (0, span))))
            out_a.append(a)
            out_b.append(a + (span * w if axis == 0 else span))
    return np.concatenate(out_a), np.concatenate(out_b)


def join_low_pieces(lab: np.ndarray, pts: np.ndarray, xy: np.ndarray, height: np.ndarray, pix: np.ndarray,
                    width: int, code: np.ndarray, delta: float) -> np.ndarray:
    """Small pieces that stay within ``LOW_PIECE`` of the plane (a container's floor seen between
    its contents and walls) join the piece of the closest colour among those within reach whose
    image box holds them (a flat object beside another is not inside its box) and those with
    walls whose footprint holds them (the middle of a box's floor, far from every wall);
    fragments (``FRAGMENT_PIXELS``) join the nearest piece of their colour within ``FRAGMENT_REACH``."""

    pieces = Pieces(lab)
    n, size = pieces.n, pieces.size
    top = pieces.max(height).astype(np.float64)
    low = np.flatnonzero((top < LOW_PIECE) & (size < LOW_PIECE_PIXELS))
    mean = piece_means(lab, code, size)
    tiny = np.setdiff1d(np.flatnonzero(size < FRAGMENT_PIXELS), low)
    if len(low) + len(tiny) == 0 or len(low) == n:
        return lab
    join = []
    is_low = np.zeros(n, bool)
    is_low[low] = True
    if len(low):
        box = image_boxes(pieces, pix, width)
        others = ~is_low[lab]            # a low piece joins a piece that is not low
        idx = np.flatnonzero(others)[:: max(1, int(others.sum()) // 20000)]
        bottom = pieces.min(height).astype(np.float64)
        holders = {int(t): _rect(xy[pieces.members(t)]) for t in np.argsort(-size)
                   if not is_low[t] and size[t] >= FRAGMENT_PIXELS and top[t] - bottom[t] >= CONTAINER_WALLS}
        hits = _nearest(pts, idx, [pieces.members(k)[::4] for k in low], LOW_PIECE_REACH)
        for k, (d, j) in zip(low.tolist(), hits):
            holds = (box[:, :2] <= box[k, :2]).all(1) & (box[:, 2:] >= box[k, 2:]).all(1)
            near = [t for t in np.unique(lab[j[np.isfinite(d)]]).tolist() if holds[t]]
            # a floor patch far from the walls still lies in its container's footprint
            far = [t for t, rect in holders.items()
                   if t not in near and holds[t] and _inside_share(xy[pieces.members(k)], rect) >= 0.8]
            if near or far:     # the floor between a box's contents is the box's colour, not theirs
                join.append((k, min(near + far, key=lambda t: float(norm3(mean[k] - mean[t])))))
    whole_idx = np.flatnonzero(~is_low[lab] & (size[lab] >= FRAGMENT_PIXELS)) if len(tiny) else []
    if len(whole_idx):
        hits = _nearest(pts, whole_idx, [pieces.members(k) for k in tiny], FRAGMENT_REACH)
        for k, (d, j) in zip(tiny.tolist(), hits):
            ok = np.isfinite(d)
            if not ok.any():
                continue
            t = int(lab[j[ok][np.argmin(d[ok])]])
            if size[k] < CRUMB_REACH_PIXELS or norm3(mean[k] - mean[t]) < delta:
                join.append((k, t))
    return _union(n, np.array(join)).take(lab) if join else lab


def _nearest(pts: np.ndarray, targets: np.ndarray, groups: list[np.ndarray],
             reach: float) -> list[tuple[np.ndarray, np.ndarray]]:
    """Per group of node indices, each point's distance to its nearest ``targets`` node within
    ``reach`` and that node (``inf`` and -1 if none): one k-d tree query for all groups, on a
    tree of only the targets in grid cells next to the queries' (building one of all of them
    took longer than the queries)."""
    from scipy.spatial import cKDTree

    query = pts[np.concatenate(groups)]
    sub = targets[_near_cells(pts[targets], query, 1.5 * reach)]
    d = np.full(len(query), np.inf)
    j = np.full(len(query), -1, np.int64)
    if len(sub):
        d, at = cKDTree(pts[sub]).query(query, k=1, distance_upper_bound=reach)
        found = np.isfinite(d)
        j[found] = sub[at[found]]
    cuts = np.cumsum([len(g) for g in groups])[:-1]
    return list(zip(np.split(d, cuts), np.split(j, cuts)))


def _near_cells(points: np.ndarray, query: np.ndarray, cell: float) -> np.ndarray:
    """Mask of ``points`` in a ``cell``-sized cube of a grid that holds a ``query`` point or
    touches one that does: with ``cell`` > the reach (rounding), every point within reach of a
    query is among them."""
    def key(c: np.ndarray) -> np.ndarray:
        return (c[:, 0] << 42) + (c[:, 1] << 21) + c[:, 2]

    def cells(p: np.ndarray) -> np.ndarray:
        return np.floor(np.asarray(p, np.float64) / cell).astype(np.int64) + (1 << 20)

    around = key(np.stack(np.meshgrid(*[np.arange(-1, 2)] * 3, indexing="ij"), -1).reshape(-1, 3))
    occupied = np.unique(key(cells(query)))          # the key is linear in the cell
    return np.isin(key(cells(points)), (occupied[:, None] + around[None]).reshape(-1))


def absorb_floor_patches(segments: list[Segment], rgb: np.ndarray, cloud, to_plane: np.ndarray,
                         delta: float) -> list[Segment]:
    """A container's floor seen between its contents and its walls can come out of the colour
    split as a segment of its own (crumbs joined to the block beside them, then split off again,
    or a patch a millimetre over ``LOW_PIECE``). A small, low segment of a container's colour lying
    in that container's footprint (a segment with walls) is its floor and goes back to it."""
    if len(segments) < 2:
        return segments
    q = [transform(cloud[s.pixels], to_plane) for s in segments]
    means = [colour_code(rgb.reshape(-1, 3)[s.pixels]).mean(0) for s in segments]
    zs = [np.sort(x[:, 2]) for x in q]
    top = [fastnp.percentile_sorted(z, 98) for z in zs]
    spread = [float(t - fastnp.percentile_sorted(z, 2)) for t, z in zip(top, zs)]
    holders = [i for i, x in enumerate(q) if spread[i] >= CONTAINER_WALLS and len(x) >= LOW_PIECE_PIXELS]
    rects: dict[int, np.ndarray] = {}

    def rect(t: int) -> np.ndarray:
        if t not in rects:
            rects[t] = _rect(q[t][:, :2])
        return rects[t]

    into: dict[int, int] = {}
    for i, x in enumerate(q):
        if len(x) >= PATCH_PIXELS or top[i] > PATCH_TOP:
            continue
        fits = [t for t in holders if t != i and norm3(means[i] - means[t]) < delta
                and _inside_share(x[:, :2], rect(t)) >= PATCH_SHARE]
        if fits:
            into[i] = min(fits, key=lambda t: float(norm3(means[i] - means[t])))
    if not into:
        return segments
    pix = {i: [s.pixels] for i, s in enumerate(segments) if i not in into}
    for i, t in into.items():
        pix[t].append(segments[i].pixels)
    return [Segment(np.sort(np.concatenate(v))) for _, v in sorted(pix.items())]


def segment_edges(rgb: np.ndarray, depth: np.ndarray, intr, cfg: SegmentationConfig,
                  rng: np.random.Generator) -> SegmentationResult:
    sup = support_stage(depth, intr, cfg, rng, fill_dropouts=True)
    t1 = time.perf_counter()
    cloud, plane = sup.cloud, sup.plane
    flat_idx, node = sup.flat_idx, sup.node
    segments = []
    if len(flat_idx):
        pts = cloud[flat_idx]
        code = colour_code(rgb.reshape(-1, 3)[flat_idx])
        a, b = grid_edges(sup.keep)
        na, nb = node[a], node[b]
        z = np.minimum(pts[na, 2], pts[nb, 2])
        continuous = norm3(pts[na] - pts[nb]) < cfg.edge_base + cfg.edge_noise * z * z
        same_colour = norm3(code[na] - code[nb]) < cfg.edge_color
        strong = continuous & same_colour
        ba, bb = bridge_edges(sup.keep, sup.valid)
        nba, nbb = node[ba], node[bb]
        span = norm3(pts[nba] - pts[nbb])
        zb = np.minimum(pts[nba, 2], pts[nbb, 2])
        bridged = (span < 2 * (cfg.edge_base + cfg.edge_noise * zb * zb)) & \
            (norm3(code[nba] - code[nbb]) < cfg.edge_color)
        lab = components(len(flat_idx), np.concatenate([na[strong], nba[bridged]]),
                         np.concatenate([nb[strong], nbb[bridged]]))
        lab = join_pieces(lab, na[continuous], nb[continuous], code, cfg.split_color_delta)
        to_plane = gravity_aligned_transform(plane)
        q = transform(pts, to_plane)
        xy = q[:, :2]
        lab = join_nested(lab, np.concatenate([na, nba]), np.concatenate([nb, nbb]), q, code, cfg.split_color_delta)
        lab = join_glass(lab, pts, flat_idx, sup.valid, code, cfg.split_color_delta)
        lab = join_low_pieces(lab, pts, xy, sup.height.reshape(-1)[flat_idx], flat_idx, sup.keep.shape[1], code,
                              cfg.split_color_delta)
        groups = label_parts(flat_idx, lab, MIN_PART_PIXELS)
        segments = finish_segments(groups, rgb, cloud, plane, cfg, CONTINUITY_TOLERANCE,
                                   absorb_below=FRAGMENT_PIXELS)
        segments = absorb_floor_patches(segments, rgb, cloud, to_plane, cfg.split_color_delta)
    return SegmentationResult(segments=segments, plane=plane, up=plane[:3].copy(), cloud=cloud,
                              timing_ms={"plane": sup.ms, "clusters": ms_since(t1)})
