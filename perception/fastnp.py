"""Small-array helpers for the per-object hot paths of perception.

A frame has about ten objects of a few hundred pixels each, so NumPy's and SciPy's per-call
overhead, not the arithmetic, dominates there. These give the same numbers as the calls they
replace (``np.percentile``'s linear method and ``np.median`` along axis 0, scipy's 3x3 binary
closing and hole filling, a 3x3 box mean) at a fraction of the overhead.
"""
from __future__ import annotations

import math

import numpy as np
from scipy import ndimage


def sort0(x: np.ndarray) -> np.ndarray:
    """``np.sort(x, axis=0)``, sorting each column contiguously (much faster for (N, k))."""
    if x.ndim == 1:
        return np.sort(x)
    return np.sort(np.ascontiguousarray(x.T), axis=1).T


def rows(x: np.ndarray, mask: np.ndarray) -> np.ndarray:
    """``x[mask]`` for a boolean ``mask`` over the leading axes of ``x`` ((N, k) or (H, W, k)):
    the selected rows in order, as (M, k). ``np.compress`` is 4-10x faster than boolean
    indexing when rows are short."""
    lead = mask.ndim
    return np.compress(mask.reshape(-1), x.reshape((-1,) + x.shape[lead:]), axis=0)


def min0(x: np.ndarray) -> np.ndarray:
    """``x.min(0)`` of an (N, k) array by reducing contiguous columns (NumPy's axis-0
    reduction over a few columns is an order of magnitude slower)."""
    return np.ascontiguousarray(x.T).min(1)


def max0(x: np.ndarray) -> np.ndarray:
    """``x.max(0)`` of an (N, k) array (see ``min0``)."""
    return np.ascontiguousarray(x.T).max(1)


def _index(n: int, q: float) -> tuple[int, int, float]:
    """Neighbouring sorted positions and weight of the ``q``-th percentile (numpy's rule)."""
    v = (n - 1) * (q / 100)
    lo = math.floor(v)
    if v >= n - 1:
        return n - 1, n - 1, v - (-1)
    return lo, lo + 1, v - lo


def percentile_sorted(s: np.ndarray, q) -> np.ndarray:
    """``np.percentile(x, q, axis=0)`` from ``s = np.sort(x, axis=0)`` (linear method, same
    values and dtype rules: a scalar ``q`` keeps the input dtype, a list gives float64)."""
    n = s.shape[0]
    if isinstance(q, (int, float)):
        lo, hi, t = _index(n, float(q))
        a, b = s[lo], s[hi]
        diff = b - a
        return b - diff * (1 - t) if t >= 0.5 else a + diff * t
    lo, hi, t = zip(*(_index(n, float(x)) for x in q))
    a, b = s[list(lo)], s[list(hi)]
    tt = np.array(t).reshape((-1,) + (1,) * (s.ndim - 1))
    diff = b - a
    return np.where(tt >= 0.5, b - diff * (1 - tt), a + diff * tt)


def percentile(x: np.ndarray, q) -> np.ndarray:
    """``np.percentile(x, q, axis=0)`` without dispatch layers: each column partitioned at the
    ranks the percentiles read (``percentile_sorted`` reads nothing else), not sorted."""
    n = x.shape[0]
    if n == 0:
        return percentile_sorted(x, q)
    ranks = sorted({i for v in ([q] if isinstance(q, (int, float)) else q) for i in _index(n, float(v))[:2]})
    if x.ndim == 1:
        return percentile_sorted(np.partition(x, ranks), q)
    return percentile_sorted(np.partition(np.ascontiguousarray(x.T), ranks, axis=1).T, q)


def median_sorted(s: np.ndarray) -> np.ndarray:
    """``np.median(x, axis=0)`` from ``s = np.sort(x, axis=0)`` (same dtype and rounding)."""
    n = s.shape[0]
    m = n // 2
    if n % 2:
        return s[m]
    return np.mean(s[m - 1:m + 1], axis=0)


def median(x: np.ndarray) -> np.ndarray:
    """``np.median(x, axis=0)`` for small arrays."""
    return median_sorted(sort0(x))


def dilate3x3(mask: np.ndarray) -> np.ndarray:
    """Binary dilation by a 3x3 square, as shifted ORs (outside the array is background)."""
    r = mask.copy()
    r[:, 1:] |= mask[:, :-1]
    r[:, :-1] |= mask[:, 1:]
    out = r.copy()
    out[1:] |= r[:-1]
    out[:-1] |= r[1:]
    return out


def erode3x3(mask: np.ndarray) -> np.ndarray:
    """Binary erosion by a 3x3 square, as shifted ANDs (outside the array is background, so the
    border rows and columns are cleared)."""
    r = np.zeros_like(mask)
    r[:, 1:-1] = mask[:, :-2] & mask[:, 1:-1] & mask[:, 2:]
    out = np.zeros_like(mask)
    out[1:-1] = r[:-2] & r[1:-1] & r[2:]
    return out


def close3x3(mask: np.ndarray) -> np.ndarray:
    """``ndimage.binary_closing(mask, np.ones((3, 3)))``: dilation then erosion."""
    return erode3x3(dilate3x3(mask))


CROSS = ndimage.generate_binary_structure(2, 1)     # 4-connectivity


def fill_holes(mask: np.ndarray) -> np.ndarray:
    """``ndimage.binary_fill_holes(mask)``: background pixels not 4-connected to the border."""
    lab, n = ndimage.label(~mask, structure=CROSS)
    if n == 0:
        return mask.copy()
    border = np.zeros(n + 1, bool)
    for edge in (lab[0], lab[-1], lab[:, 0], lab[:, -1]):
        border[edge] = True
    border[0] = True                                   # label 0 is the mask itself
    return mask | ~border[lab]


def box3(x: np.ndarray) -> np.ndarray:
    """3x3 mean with edge replication (same values as shifted sums over an edge-padded copy)."""
    h, w = x.shape
    p = np.empty((h + 2, w + 2), x.dtype)
    p[1:-1, 1:-1] = x
    p[0, 1:-1], p[-1, 1:-1] = x[0], x[-1]
    p[:, 0], p[:, -1] = p[:, 1], p[:, -2]
    r = p[:, :-2] + p[:, 1:-1] + p[:, 2:]
    return (r[:-2] + r[1:-1] + r[2:]) / 9.0


class Groups:
    """Row groups for per-object statistics over concatenated rows: ``ids`` (sorted, every
    group non-empty). Sums are accumulated in float64; ``percentiles`` and ``median`` follow
    np.percentile's linear rule and np.median per group exactly."""

    def __init__(self, ids: np.ndarray, n: int) -> None:
        self.ids = np.asarray(ids, np.intp)
        self.count = np.bincount(self.ids, minlength=n)
        if (self.count == 0).any():
            raise ValueError("every group needs at least one row")
        self.start = np.concatenate([[0], np.cumsum(self.count)[:-1]])

    def _per_row(self, x: np.ndarray) -> np.ndarray:
        return self.count.reshape((-1,) + (1,) * (x.ndim - 1))

    def sum(self, x: np.ndarray) -> np.ndarray:
        return np.add.reduceat(np.asarray(x, np.float64), self.start, axis=0)

    def mean(self, x: np.ndarray) -> np.ndarray:
        return self.sum(x) / self._per_row(x)

    def std(self, x: np.ndarray) -> np.ndarray:
        x = np.asarray(x, np.float64)
        d = x - self.mean(x)[self.ids]
        return np.sqrt(self.sum(d * d) / self._per_row(x))

    def _sorted(self, x: np.ndarray) -> np.ndarray:
        """``x`` (rows, ...) sorted along rows within each group (a few small sorts beat one
        two-key lexsort)."""
        ends = self.start + self.count
        return np.concatenate([sort0(x[a:b]) for a, b in zip(self.start.tolist(), ends.tolist())])

    def percentiles(self, x: np.ndarray, q: list[float]) -> np.ndarray:
        """Percentiles per group: (groups, len(q)) for a 1-D ``x``, (groups, k, len(q)) for
        (rows, k)."""
        s = self._sorted(x)
        n = self.count[:, None]
        v = (n - 1) * (np.asarray(q, np.float64)[None, :] / 100)
        lo = np.floor(v)
        top = v >= n - 1
        t = v - np.where(top, -1, lo)
        lo_i = np.where(top, n - 1, lo).astype(np.intp) + self.start[:, None]
        hi_i = np.where(top, n - 1, lo + 1).astype(np.intp) + self.start[:, None]
        a, b = s[lo_i], s[hi_i]                        # (groups, q[, k])
        if s.ndim == 2:
            a, b, t = a.transpose(0, 2, 1), b.transpose(0, 2, 1), t[:, None, :]
        diff = b - a
        return np.where(t >= 0.5, b - diff * (1 - t), a + diff * t)

    def median(self, x: np.ndarray) -> np.ndarray:
        """np.median(x, axis=0) per group (same dtype and values)."""
        s = self._sorted(x)
        m = self.count // 2
        mid = s[self.start + m]
        lower = s[self.start + np.maximum(m - 1, 0)]
        odd = self._per_row(x) % 2 == 1
        return np.where(odd, mid, (lower + mid) / 2)
