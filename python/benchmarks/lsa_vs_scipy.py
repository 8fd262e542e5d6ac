#!/usr/bin/env python3
"""somkit.assign.linear_sum_assignment against scipy.optimize.linear_sum_assignment.

Dense n × n matrices of two kinds, each built once from a fixed seed and given to both
solvers: uniform costs in [0, 1) and the Euclidean distances between n random robots and
n random targets in the unit square. Each solver runs `repeats` times, alternating, and the
best time counts; the optimal costs must be identical.

    python python/benchmarks/lsa_vs_scipy.py [n ...]        # default: 1000 2000 4000

Needs numpy, scipy and somkit installed (python/run_tests.sh's venv has them all).
"""
import sys
import time

import numpy as np
from scipy.optimize import linear_sum_assignment as scipy_lsa

from somkit.assign import linear_sum_assignment as somkit_lsa


def matrices(n):
    """The uniform and the Euclidean n × n cost matrix, seed n."""
    rng = np.random.default_rng(n)
    uniform = rng.random((n, n))
    robots, targets = rng.random((n, 2)), rng.random((n, 2))
    euclidean = np.sqrt(((robots[:, None, :] - targets[None, :, :]) ** 2).sum(axis=2))
    return {"uniform": uniform, "euclidean": euclidean}


def best_time(solve, costs, repeats):
    best, result = float("inf"), None
    for _ in range(repeats):
        t0 = time.perf_counter()
        result = solve(costs)
        best = min(best, time.perf_counter() - t0)
    return best, result


def main():
    sizes = [int(a) for a in sys.argv[1:]] or [1000, 2000, 4000]
    print("| n | costs | scipy (s) | somkit (s) | scipy / somkit | optimal cost | identical |")
    print("|---:|---|---:|---:|---:|---:|---|")
    for n in sizes:
        repeats = 3 if n <= 2000 else 2
        for kind, costs in matrices(n).items():
            times = {"scipy": float("inf"), "somkit": float("inf")}
            results = {}
            for _ in range(repeats):
                for name, solve in (("scipy", scipy_lsa), ("somkit", somkit_lsa)):
                    t, r = best_time(solve, costs, 1)
                    times[name] = min(times[name], t)
                    results[name] = r
            cost = {k: float(costs[r, c].sum()) for k, (r, c) in results.items()}
            same = cost["scipy"] == cost["somkit"]
            print(f"| {n} | {kind} | {times['scipy']:.3f} | {times['somkit']:.3f} | "
                  f"{times['scipy'] / times['somkit']:.2f} | {cost['somkit']:.6f} | {same} |",
                  flush=True)


if __name__ == "__main__":
    main()
