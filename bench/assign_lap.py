#!/usr/bin/env python3
"""Exact assignment solver against scipy's linear_sum_assignment, on the same instances.

Writes the instances (n robots and n targets uniform in the unit square, seed n) with the
Rust example, times scipy on the distance matrix built from the same file, then times
somkit-assign's solver (and the `lapjv` crate) on the same file, and prints the ratios.

    bench/.venv/bin/python bench/assign_lap.py [n ...]     # default: 1000 4000

Setup: python3 -m venv bench/.venv && bench/.venv/bin/pip install numpy scipy
"""
import json
import os
import subprocess
import sys
import time

import numpy as np
from scipy.optimize import linear_sum_assignment

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "bench", "out")
TARGET = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
EXE = os.path.join(TARGET, "release", "examples", "lap_time")


def scipy_time(path, repeats):
    with open(path) as f:
        inst = json.load(f)
    r = np.asarray(inst["robots"], dtype=np.float64)
    t = np.asarray(inst["targets"], dtype=np.float64)
    d = np.sqrt(((r[:, None, :] - t[None, :, :]) ** 2).sum(axis=2))
    best = float("inf")
    cost = None
    for _ in range(repeats):
        t0 = time.perf_counter()
        rows, cols = linear_sum_assignment(d)
        best = min(best, time.perf_counter() - t0)
        cost = float(d[rows, cols].sum())
    return best, cost


def main():
    sizes = [int(a) for a in sys.argv[1:]] or [1000, 4000]
    subprocess.run(
        ["cargo", "build", "--release", "-q", "-p", "somkit-assign", "--example", "lap_time"],
        cwd=ROOT,
        check=True,
    )
    subprocess.run([EXE, "write", OUT] + [str(n) for n in sizes], check=True)
    print("| n | scipy (s) | somkit-assign (s) | lapjv crate (s) | scipy / somkit | costs agree |")
    print("|---:|---:|---:|---:|---:|---|")
    for n in sizes:
        path = os.path.join(OUT, f"assign_lap_n{n}.json")
        repeats = 3 if n <= 2000 else 1
        sp, sp_cost = scipy_time(path, repeats)
        res = subprocess.run([EXE, "time", path, str(repeats)], check=True, capture_output=True, text=True)
        ours = json.loads(res.stdout)
        agree = abs(ours["somkit_cost"] - sp_cost) <= 1e-9 * sp_cost
        print(
            f"| {n} | {sp:.4f} | {ours['somkit_s']:.4f} | {ours['lapjv_crate_s']:.4f} | "
            f"{sp / ours['somkit_s']:.2f} | {agree} |"
        )


if __name__ == "__main__":
    main()
