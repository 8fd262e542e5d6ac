#!/usr/bin/env python3
"""The time of somkit.MiniSom's native paths: one online epoch (`train`, len(data)
iterations, random order) and one `train_batch_offline` iteration, on uniform float32
data, the settings of bench/compare.py's Python rows (gaussian, asymptotic decays).

    python python/benchmarks/minisom_fast_path.py [samples dim side repeats]
    # default: 10000 784 50 3, as bench/compare.py

Prints the best of `repeats` runs of each, in seconds, as one JSON line; run it with two
installs of somkit (say, before and after a change) alternately to compare them.
"""
import json
import sys
import time

import numpy as np

from somkit import MiniSom


def main():
    n, dim, side, repeats = (int(a) for a in (sys.argv[1:] or [10000, 784, 50, 3]))
    data = np.random.default_rng(0).random((n, dim), dtype=np.float32)
    best = {"train": float("inf"), "train_batch_offline": float("inf")}
    for _ in range(repeats):
        som = MiniSom(side, side, dim, sigma=side / 2, learning_rate=0.5, random_seed=1)
        t0 = time.perf_counter()
        som.train(data, n, random_order=True)
        best["train"] = min(best["train"], time.perf_counter() - t0)
        som = MiniSom(side, side, dim, sigma=side / 2, learning_rate=1.0, random_seed=1)
        t0 = time.perf_counter()
        som.train_batch_offline(data, 1)
        best["train_batch_offline"] = min(best["train_batch_offline"],
                                          time.perf_counter() - t0)
    print(json.dumps({"samples": n, "dim": dim, "side": side, **best}))


if __name__ == "__main__":
    main()
