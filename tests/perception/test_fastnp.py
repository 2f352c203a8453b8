"""Small-array helpers give the same numbers as the NumPy/SciPy calls they replace."""
from __future__ import annotations

import numpy as np
import pytest
from scipy import ndimage

from perception import fastnp
from perception.cloud import _block_sum, cross3, dot3, norm3


def test_percentile_and_median_known_answers():
    x = np.array([4.0, 1.0, 3.0, 2.0])
    assert fastnp.percentile(x, 50) == 2.5 and fastnp.median(x) == 2.5
    assert list(fastnp.percentile(x, [0, 25, 100])) == [1.0, 1.75, 4.0]
    assert fastnp.median(np.array([3.0, 1.0, 2.0])) == 2.0


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_percentile_and_median_match_numpy_bit_for_bit(dtype):
    rng = np.random.default_rng(0)
    for n in (1, 2, 3, 7, 100, 1501):
        for x in (rng.normal(size=n).astype(dtype), np.round(rng.normal(size=(n, 3)), 1).astype(dtype)):
            for q in (99, 15, 2.0, [10, 50, 90], [25, 50, 90, 99, 5]):
                a, b = np.percentile(x, q, axis=0), fastnp.percentile(x, q)
                assert np.asarray(a).dtype == np.asarray(b).dtype and np.array_equal(a, b)
            a, b = np.median(x, axis=0), fastnp.median(x)
            assert np.asarray(a).dtype == np.asarray(b).dtype and np.array_equal(a, b)


def test_column_min_max():
    x = np.random.default_rng(1).normal(size=(50, 3)).astype(np.float32)
    assert np.array_equal(fastnp.min0(x), x.min(0)) and np.array_equal(fastnp.max0(x), x.max(0))


def test_closing_hole_filling_and_box_mean_match_scipy():
    rng = np.random.default_rng(2)
    for _ in range(200):
        h, w = rng.integers(1, 30, size=2)
        m = rng.random((h, w)) < rng.uniform(0.2, 0.9)
        assert np.array_equal(fastnp.close3x3(m), ndimage.binary_closing(m, np.ones((3, 3), bool)))
        assert np.array_equal(fastnp.fill_holes(m), ndimage.binary_fill_holes(m))
        x = rng.normal(size=(h, w)).astype(np.float32)
        p = np.pad(x, 1, mode="edge")
        r = p[:, :-2] + p[:, 1:-1] + p[:, 2:]
        assert np.array_equal(fastnp.box3(x), (r[:-2] + r[1:-1] + r[2:]) / 9.0)
    ring = np.ones((5, 5), bool)
    ring[2, 2] = False
    assert fastnp.fill_holes(ring).all()


def test_group_statistics_match_per_group_numpy():
    rng = np.random.default_rng(3)
    sizes = [1, 2, 5, 100, 33]
    ids = np.repeat(np.arange(len(sizes)), sizes)
    x = rng.normal(size=len(ids)).astype(np.float32)
    xy = rng.normal(size=(len(ids), 2)).astype(np.float32)
    g = fastnp.Groups(ids, len(sizes))
    parts = [x[ids == i] for i in range(len(sizes))]
    assert np.array_equal(g.percentiles(x, [25, 50, 90]), np.array([np.percentile(p, [25, 50, 90]) for p in parts]))
    assert np.array_equal(g.median(x), np.array([np.median(p) for p in parts]))
    assert np.array_equal(g.median(xy), np.array([np.median(xy[ids == i], 0) for i in range(len(sizes))]))
    two = g.percentiles(xy, [10, 90])                    # (groups, columns, q)
    assert np.array_equal(two[3], np.percentile(xy[ids == 3], [10, 90], axis=0).T)
    assert np.allclose(g.mean(x), [p.mean() for p in parts], atol=1e-6)
    assert np.allclose(g.std(x), [p.std() for p in parts], atol=1e-6)
    assert list(g.sum(np.ones(len(ids)))) == sizes
    with pytest.raises(ValueError):
        fastnp.Groups(np.array([0, 0, 2]), 3)            # group 1 is empty


@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_three_term_vector_arithmetic_matches_numpy(dtype):
    rng = np.random.default_rng(4)
    a, b = rng.normal(size=(2, 500, 3)).astype(dtype)
    assert np.array_equal(cross3(a, b), np.cross(a, b))
    assert np.array_equal(norm3(a), np.linalg.norm(a, axis=-1))
    assert np.array_equal(dot3(a, b), (a * b).sum(-1))
    assert norm3(np.array([3.0, 4.0, 12.0])) == 13.0


def test_block_sum_matches_numpy_reduction_order():
    d = np.random.default_rng(5).random((40, 4, 60, 4)).astype(np.float32)
    assert np.array_equal(_block_sum(d), d.sum(axis=(1, 3)))
    assert _block_sum(np.ones((1, 4, 1, 4), np.float32))[0, 0] == 16.0


def test_open3x3_equals_scipy_opening():
    from perception.cloud import open3x3

    rng = np.random.default_rng(5)
    for _ in range(20):
        m = rng.random((23, 31)) < 0.6
        assert np.array_equal(open3x3(m), ndimage.binary_opening(m, np.ones((3, 3), bool)))


def test_rows_is_boolean_row_indexing():
    rng = np.random.default_rng(3)
    for shape in ((50, 3), (7, 9, 3), (0, 2)):
        x = rng.normal(size=shape).astype(np.float32)
        mask = rng.random(shape[:-1]) < 0.4
        got = fastnp.rows(x, mask)
        assert got.dtype == x.dtype and np.array_equal(got, x[mask])
