"""Multi-robot task assignment on numpy arrays.

K robots and M targets in the plane, given as ``K × 2`` and ``M × 2`` arrays of (x, y).
Each robot takes one target and every target needs at least one robot (or ``demands[j]``
robots); the cost is the total straight-line distance.

* :func:`exact` — the optimum (a linear assignment problem, O(K³)).
* :func:`som` — the K-neuron self-organizing map of Zhu & Yang (2006), with the robots'
  trajectories; always feasible, and it says when a completion step was needed.
* :func:`random` — a uniformly random arrangement and the expected cost of one.
* :func:`enumerate` — every arrangement: exact count M!·S(K, M), min, max, mean, standard
  deviation, a histogram and the exact rank of given assignments.
* :func:`linear_sum_assignment` — the optimal assignment of any cost matrix, a drop-in for
  ``scipy.optimize.linear_sum_assignment``.
"""

from __future__ import annotations

import builtins
import numbers
from dataclasses import dataclass
from typing import Optional, Sequence, Tuple

import numpy as np

from . import _native

__all__ = [
    "Completion",
    "Enumeration",
    "Histogram",
    "Rank",
    "RandomResult",
    "Solution",
    "SomResult",
    "arrangement_count",
    "enumerate",
    "exact",
    "linear_sum_assignment",
    "random",
    "som",
]


@dataclass(frozen=True)
class Solution:
    """An assignment and its cost."""

    #: Target index of each robot (int64, length K).
    assignment: np.ndarray
    #: Total straight-line distance.
    cost: float


@dataclass(frozen=True)
class Completion:
    """What the deterministic completion did to make a SOM run feasible."""

    #: Robots that had to be sent to a target after the dynamics stopped.
    robots_moved: int
    #: Length added to the trajectories.
    extra_length: float


@dataclass(frozen=True)
class SomResult:
    """The outcome of the K-neuron SOM: always a feasible assignment."""

    #: Target index of each robot (int64, length K).
    assignment: np.ndarray
    #: Straight-line cost of the assignment (start to target per robot).
    cost: float
    #: Total length of the trajectories.
    travelled: float
    #: Per robot, an ``n × 2`` array: its start, its position after every epoch, its target.
    trajectories: list
    #: Epochs run.
    epochs: int
    #: Whether the run stopped because no weight moved more than ε.
    converged: bool
    #: Whether sending each robot to its nearest target at the end would have been feasible.
    nearest_feasible: bool
    #: ``None`` when the dynamics alone ended feasible, else what the completion did.
    completion: Optional[Completion]

    @property
    def feasible_by_dynamics(self) -> bool:
        """Whether the dynamics alone reached a feasible state."""
        return self.completion is None


@dataclass(frozen=True)
class RandomResult:
    """A uniformly random arrangement."""

    #: Target index of each robot (int64, length K).
    assignment: np.ndarray
    #: Its cost.
    cost: float
    #: Expected cost of a uniformly random arrangement, (1/M)·Σᵢ Σⱼ d(i, j).
    expected_cost: float


@dataclass(frozen=True)
class Histogram:
    """Equal-width histogram of all arrangements' costs."""

    lo: float
    hi: float
    #: Count per bin (uint64).
    counts: np.ndarray
    #: The bins + 1 edges.
    edges: np.ndarray
    #: Arrangements cheaper than ``lo`` / dearer than ``hi``.
    underflow: int
    overflow: int


@dataclass(frozen=True)
class Rank:
    """Where one assignment stands among all arrangements."""

    assignment: np.ndarray
    cost: float
    #: Arrangements strictly cheaper.
    cheaper: int
    #: Arrangements of the same cost, itself included.
    equal: int
    #: All arrangements.
    count: int
    #: 100 · cheaper / count.
    percentile: float


@dataclass(frozen=True)
class Enumeration:
    """Statistics over every arrangement."""

    #: Number of arrangements, M!·S(K, M) (an exact Python int).
    count: int
    min: float
    max: float
    mean: float
    #: Population variance.
    variance: float
    std_dev: float
    #: First cheapest / dearest arrangement in enumeration order.
    argmin: np.ndarray
    argmax: np.ndarray
    histogram: Histogram
    #: One rank per query, in order.
    ranks: list
    #: Distances are rounded to multiples of this before exact integer summation.
    resolution: float


def exact(robots, targets, demands: Optional[Sequence[int]] = None) -> Solution:
    """The cheapest assignment (every target j gets at least ``demands[j]`` robots, 1 by
    default). Needs K ≥ M."""
    d = _native.assign_exact(robots, targets, _demands(demands))
    return Solution(assignment=d["assignment"], cost=d["cost"])


def som(
    robots,
    targets,
    demands: Optional[Sequence[int]] = None,
    *,
    preset: Optional[str] = None,
    beta: Optional[float] = None,
    alpha: Optional[float] = None,
    g0: Optional[float] = None,
    radius: Optional[float] = None,
    eta: Optional[float] = None,
    epsilon: Optional[float] = None,
    converge: bool = True,
    max_epochs: Optional[int] = None,
    scaling: Optional[str] = None,
    seed: int = 0,
    record_trajectories: bool = True,
) -> SomResult:
    """The K-neuron SOM of Zhu & Yang (Int. J. Robotics and Automation 21(2), 2006).

    Parameters left at ``None`` take the library's defaults (from the paper's ranges):
    ``beta`` learning rate (0.05), ``alpha`` decay of the width G(t) = (1 − α)^t·G0
    (0.05), ``g0`` (10), ``radius`` neighbourhood cut-off (0.1), ``eta`` snapping factor
    (0.1), ``epsilon`` convergence threshold (1e-6), ``max_epochs`` (1000; with
    ``converge=False`` exactly that many epochs run), ``scaling`` "unit_box" (default: distances in
    units of the larger side of the bounding box) or "raw". ``preset`` is "paper" (the
    default, as the command line's ``--preset paper``) or "report", the course report's
    setting. ``seed`` fixes the presentation order.
    """
    d = _native.assign_som(robots, targets, _demands(demands), preset=preset, beta=beta,
                           alpha=alpha, g0=g0, radius=radius, eta=eta, epsilon=epsilon,
                           converge=converge, max_epochs=max_epochs, scaling=scaling,
                           seed=seed, record_trajectories=record_trajectories)
    c = d["completion"]
    return SomResult(
        assignment=d["assignment"],
        cost=d["cost"],
        travelled=d["travelled"],
        trajectories=d["trajectories"],
        epochs=d["epochs"],
        converged=d["converged"],
        nearest_feasible=d["nearest_feasible"],
        completion=None if c is None else Completion(**c),
    )


def random(robots, targets, seed: int = 0,
           demands: Optional[Sequence[int]] = None) -> RandomResult:
    """A uniformly random arrangement (seeded) and the expected random cost; with
    ``demands``, uniform among the arrangements that give target j at least ``demands[j]``
    robots."""
    d = _native.assign_random(robots, targets, seed, _demands(demands))
    return RandomResult(**d)


def enumerate(
    robots,
    targets,
    *,
    bins: int = 100,
    range: Optional[Tuple[float, float]] = None,
    queries: Sequence[Sequence[int]] = (),
    limit: Optional[int] = None,
    demands: Optional[Sequence[int]] = None,
) -> Enumeration:
    """Every arrangement, streamed: exact count, min, max, mean, variance, a histogram over
    ``range`` (default: the exact min to max) and the rank of each assignment in
    ``queries``. With ``demands``, the arrangements give target j at least ``demands[j]``
    robots (visited one by one, several times slower). Refuses before starting when there
    are more than ``limit`` arrangements (default 10⁹, about five seconds on two cores
    without demands)."""
    qs = [[int(t) for t in q] for q in queries]
    d = _native.assign_enumerate(robots, targets, bins=bins, range=range, queries=qs,
                                 limit=limit, demands=_demands(demands))
    h = d.pop("histogram")
    ranks = [Rank(**r) for r in d.pop("ranks")]
    return Enumeration(histogram=Histogram(**h), ranks=ranks, **d)


def linear_sum_assignment(cost_matrix, maximize=False):
    """The optimal assignment of a cost matrix, with the semantics of
    ``scipy.optimize.linear_sum_assignment``.

    ``cost_matrix`` is a 2-D array of ``rows × cols`` costs (float, integer or boolean, or
    anything numpy reads as one). min(rows, cols) pairs are chosen, each row and each
    column at most once, so that the sum of their costs is minimal (maximal with
    ``maximize=True``). An entry of +inf (-inf when maximising) forbids that pair.

    Returns ``(row_ind, col_ind)``, two int64 arrays sorted by row: the optimum is
    ``cost_matrix[row_ind, col_ind].sum()``. Raises ``ValueError`` for a matrix that is
    not 2-D, holds NaN (or -inf when minimising, +inf when maximising), or has no
    assignment that avoids the forbidden pairs; ``TypeError`` for a dtype that cannot be
    cast safely to float64.

    >>> linear_sum_assignment([[4, 1, 3], [2, 0, 5], [3, 2, 2]])
    (array([0, 1, 2]), array([1, 0, 2]))
    """
    # scipy converts with numpy's "safe" casting rule, then checks the dimensions.
    costs = np.asarray(cost_matrix).astype(np.float64, casting="safe", copy=False)
    if costs.ndim != 2:
        raise ValueError("expected a matrix (2-D array), got a %d array" % costs.ndim)
    return _native.linear_sum_assignment(np.ascontiguousarray(costs), bool(maximize))


def arrangement_count(robots: int, targets: int) -> Optional[int]:
    """M!·S(K, M): the number of arrangements of K robots on M targets (every target at
    least one robot), or ``None`` when it does not fit in 128 bits."""
    return _native.arrangement_count(robots, targets)


def _demands(demands):
    """Demands as Python ints: whole, non-negative numbers (2 and 2.0 and numpy integers
    are accepted; 1.5, -1 and True are refused rather than rounded)."""
    if demands is None:
        return None
    out = []
    for j, n in builtins.enumerate(demands):
        if isinstance(n, (bool, np.bool_)):
            raise TypeError(f"demands[{j}] = {n!r} is a bool; give a whole number of robots")
        if isinstance(n, numbers.Integral):
            whole = builtins.int(n)
        elif isinstance(n, numbers.Real):
            if not float(n).is_integer():
                raise ValueError(f"demands[{j}] = {n!r} is not a whole number of robots")
            whole = builtins.int(n)
        else:
            raise TypeError(f"demands[{j}] = {n!r} is not a number")
        if whole < 0:
            raise ValueError(f"demands[{j}] = {whole} is negative")
        out.append(whole)
    return out
