"""somkit.assign on numpy arrays, against brute force."""

import itertools

import numpy as np
import pytest

from somkit import assign


def instance(k, m, seed):
    rng = np.random.default_rng(seed)
    return rng.random((k, 2)), rng.random((m, 2))


def brute_force(robots, targets):
    """Every arrangement (each robot one target, every target at least one robot)."""
    k, m = len(robots), len(targets)
    d = np.linalg.norm(robots[:, None, :] - targets[None, :, :], axis=-1)
    costs = []
    for a in itertools.product(range(m), repeat=k):
        if len(set(a)) == m:
            costs.append(d[np.arange(k), a].sum())
    return np.array(costs)


@pytest.mark.parametrize("k,m,seed", [(5, 5, 0), (6, 3, 1), (7, 2, 2), (4, 4, 3)])
def test_exact_enumerate_and_random_against_brute_force(k, m, seed):
    robots, targets = instance(k, m, seed)
    costs = brute_force(robots, targets)
    best = assign.exact(robots, targets)
    assert best.cost == pytest.approx(costs.min())
    assert best.assignment.shape == (k,) and set(best.assignment.tolist()) == set(range(m))
    e = assign.enumerate(robots, targets, bins=10, queries=[best.assignment])
    assert e.count == len(costs) == assign.arrangement_count(k, m)
    assert (e.min, e.max) == (pytest.approx(costs.min()), pytest.approx(costs.max()))
    assert e.mean == pytest.approx(costs.mean())
    assert e.std_dev == pytest.approx(costs.std())
    assert e.histogram.counts.sum() == e.count and len(e.histogram.edges) == 11
    assert e.ranks[0].cheaper == 0 and e.ranks[0].percentile == 0.0
    r = assign.random(robots, targets, seed=4)
    assert set(r.assignment.tolist()) == set(range(m))
    assert r.expected_cost == pytest.approx(costs.mean())


def test_count_for_two_targets_is_two_to_the_k_minus_two():
    for k in range(2, 12):
        assert assign.arrangement_count(k, 2) == 2 ** k - 2


def test_som_is_feasible_with_trajectories():
    robots, targets = instance(7, 7, 11)
    best = assign.exact(robots, targets)
    out = assign.som(robots, targets, seed=3)
    assert sorted(out.assignment.tolist()) == list(range(7))
    assert out.cost >= best.cost - 1e-12
    assert out.travelled + 1e-12 >= out.cost
    assert len(out.trajectories) == 7
    for robot, path in zip(robots, out.trajectories):
        assert path.shape[1] == 2
        np.testing.assert_allclose(path[0], robot)
    for j, path in zip(out.assignment, out.trajectories):
        np.testing.assert_allclose(path[-1], targets[j], atol=1e-9)
    again = assign.som(robots, targets, seed=3)
    np.testing.assert_array_equal(again.assignment, out.assignment)
    report = assign.som(robots, targets, preset="report", max_epochs=8, converge=False)
    assert report.epochs == 8 and not report.converged


def test_demands():
    robots, targets = instance(6, 2, 5)
    sol = assign.exact(robots, targets, demands=[2, 3])
    counts = np.bincount(sol.assignment, minlength=2)
    assert counts[0] >= 2 and counts[1] >= 3
    out = assign.som(robots, targets, demands=[2, 3])
    counts = np.bincount(out.assignment, minlength=2)
    assert counts[0] >= 2 and counts[1] >= 3


def test_enumerate_and_random_with_demands_against_brute_force():
    robots, targets = instance(6, 3, 8)
    demands = [2, 1, 2]
    d = np.linalg.norm(robots[:, None, :] - targets[None, :, :], axis=-1)
    costs = np.array([
        d[np.arange(6), a].sum()
        for a in itertools.product(range(3), repeat=6)
        if all(np.bincount(a, minlength=3) >= demands)
    ])
    e = assign.enumerate(robots, targets, bins=8, demands=demands)
    assert e.count == len(costs)
    assert (e.min, e.max) == (pytest.approx(costs.min()), pytest.approx(costs.max()))
    assert e.mean == pytest.approx(costs.mean())
    assert e.std_dev == pytest.approx(costs.std())
    assert e.min == pytest.approx(assign.exact(robots, targets, demands=demands).cost)
    r = assign.random(robots, targets, seed=2, demands=demands)
    assert all(np.bincount(r.assignment, minlength=3) >= demands)
    assert r.expected_cost == pytest.approx(costs.mean())


def test_lists_are_accepted():
    sol = assign.exact([[0, 0], [4, 0]], [[0, 3], [4, 3]])
    assert sol.assignment.tolist() == [0, 1] and sol.cost == 6.0
