"""somkit.assign.linear_sum_assignment: scipy's semantics, checked against brute force."""

import itertools

import numpy as np
import pytest

from somkit import SomkitError
from somkit.assign import linear_sum_assignment


def brute_force(c, maximize):
    """The best total over every assignment of min(rows, cols) pairs avoiding the
    forbidden infinity, or None when there is none."""
    tall = c.shape[0] > c.shape[1]
    m = c.T if tall else c
    sign = -1.0 if maximize else 1.0
    best = None
    for cols in itertools.permutations(range(m.shape[1]), m.shape[0]):
        total = m[np.arange(m.shape[0]), list(cols)].sum()
        if np.isfinite(total) and (best is None or sign * total < sign * best):
            best = total
    return best


@pytest.mark.parametrize("seed", range(40))
def test_against_brute_force(seed):
    rng = np.random.default_rng(seed)
    rows, cols = rng.integers(1, 6, size=2)
    maximize = bool(seed % 2)
    c = rng.integers(-5, 6, size=(rows, cols)).astype(float) if seed % 3 else rng.random((rows, cols))
    c[rng.random((rows, cols)) < 0.2] = -np.inf if maximize else np.inf
    best = brute_force(c, maximize)
    if best is None:
        with pytest.raises(ValueError, match="cost matrix is infeasible"):
            linear_sum_assignment(c, maximize=maximize)
        return
    r, k = linear_sum_assignment(c, maximize=maximize)
    assert r.dtype == np.int64 and k.dtype == np.int64
    assert len(r) == len(k) == min(rows, cols)
    assert list(r) == sorted(set(r)) and len(set(k)) == len(k)
    assert np.isclose(c[r, k].sum(), best)


def test_return_types_and_shapes():
    r, c = linear_sum_assignment(np.array([[4, 1, 3], [2, 0, 5], [3, 2, 2]]))
    assert (r.tolist(), c.tolist()) == ([0, 1, 2], [1, 0, 2])
    r, c = linear_sum_assignment(np.array([[1.0, 9.0], [9.0, 1.0], [0.0, 0.5]]))
    assert (r.tolist(), c.tolist()) == ([1, 2], [1, 0])
    r, c = linear_sum_assignment(np.zeros((0, 4)))
    assert r.shape == c.shape == (0,) and r.dtype == np.int64


def test_dtypes_are_read_like_scipy():
    eye = np.identity(3)
    for dtype in (np.float32, np.int8, np.uint16, np.int64, np.bool_):
        r, c = linear_sum_assignment(eye.astype(dtype), maximize=True)
        assert c.tolist() == [0, 1, 2]
    r, c = linear_sum_assignment(np.asfortranarray(np.arange(9.0).reshape(3, 3)[:, ::-1]))
    assert len(r) == 3
    with pytest.raises(TypeError, match="Cannot cast array data"):
        linear_sum_assignment(eye.astype(complex))
    with pytest.raises(ValueError, match="expected a matrix"):
        linear_sum_assignment(np.zeros((2, 2, 2)))


def test_invalid_entries_name_the_entry():
    with pytest.raises(SomkitError, match=r"invalid numeric entries: entry \(1, 2\) is NaN"):
        linear_sum_assignment(np.array([[0.0, 1, 2], [3, 4, np.nan]]))
    with pytest.raises(SomkitError, match="only \\+inf"):
        linear_sum_assignment(np.array([[0.0, -np.inf], [1, 1]]))
    with pytest.raises(SomkitError, match="only -inf"):
        linear_sum_assignment(np.array([[0.0, np.inf], [1, 1]]), maximize=True)


def test_huge_entries_are_solved():
    c = np.array([[1e308, -1e308, 3e307], [-1e308, 1e308, 0.0], [2e307, 1e300, -1e308]])
    r, k = linear_sum_assignment(c)
    assert k.tolist() == [1, 0, 2]
    r, k = linear_sum_assignment(c * 1e-300 * 1e-300 * 1e-8)
    assert k.tolist() == [1, 0, 2]
