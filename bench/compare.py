#!/usr/bin/env python3
"""Side-by-side SOM training: somkit against MiniSom 2.3.6 and somoclu 1.7.6.

Every implementation trains on the same data from the same initial codebook (and online,
in the same order of presentation as MiniSom's `train(random_order=True)`); the trained
codebooks are then scored by one common numpy implementation of the quantization error
(mean distance to the best-matching unit) and the topographic error (share of samples
whose two best units are not 8-neighbours). Each run happens in its own process so that
its peak memory (VmHWM) is its own.

    python3 bench/compare.py            # creates bench/.venv on first use
    python3 bench/compare.py --quick    # a smaller problem, for a smoke test

Cases:
  mnist-shape  10,000 x 784 uniform random f32 (numpy seed 0), 50 x 50 map, gaussian:
               one online epoch (MiniSom `train`, 10,000 iterations, asymptotic decay of
               learning rate and sigma) and one batch epoch (MiniSom
               `train_batch_offline` with learning rate 1, i.e. Kohonen's batch map;
               somoclu's dense CPU kernel) plus a bare numpy f32 GEMM of the BMU shape.
  colours16    the report's 16 colours on a 50 x 50 map, 100 online epochs (1,600
               iterations), somkit with and without a cut-off of the gaussian at 3 sigma.
  from Python  somkit's Python package (python/, installed into bench/.venv on each run):
               the native API with the Rust runner's settings (the bindings' overhead) and
               `somkit.MiniSom` on the MiniSom worker's code (the drop-in's speed-up);
               `--skip-python` leaves these rows out.
"""

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
VENV = os.path.join(HERE, ".venv")
VENV_PY = os.path.join(VENV, "bin", "python")


def ensure_venv():
    """Re-runs this script inside bench/.venv, creating it on first use."""
    if os.path.realpath(sys.prefix) == os.path.realpath(VENV):
        return
    if not os.path.exists(VENV_PY):
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
        pip = [VENV_PY, "-m", "pip", "install", "-q"]
        subprocess.check_call(pip + ["numpy", "scipy", "wheel", "setuptools", "minisom==2.3.6"])
        subprocess.check_call(pip + ["--no-build-isolation", "somoclu==1.7.6"])
    os.execv(VENV_PY, [VENV_PY] + sys.argv)


def peak_rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmHWM:"):
                return int(line.split()[1])
    return 0


# ---------------------------------------------------------------- workers (one process each)

def load_case(d):
    import numpy as np
    data = np.fromfile(d["data"], dtype=np.float32).reshape(d["n"], d["dim"])
    init = np.fromfile(d["init"], dtype=np.float32).reshape(d["rows"] * d["cols"], d["dim"])
    return data, init


def worker(spec):
    import numpy as np
    d = json.loads(spec)
    data, init = load_case(d)
    rows, cols, dim = d["rows"], d["cols"], d["dim"]
    kind = d["kind"]
    if kind == "numpy-gemm":
        w = init.copy()
        best = float("inf")
        for _ in range(3):
            t = time.perf_counter()
            data @ w.T
            best = min(best, time.perf_counter() - t)
        out = {"seconds": best}
        codebook = None
    elif kind.startswith("minisom"):
        from minisom import MiniSom
        som = MiniSom(rows, cols, dim, sigma=d["sigma0"], learning_rate=d["lr0"],
                      neighborhood_function="gaussian", topology="rectangular",
                      activation_distance="euclidean", random_seed=0,
                      decay_function="asymptotic_decay",
                      sigma_decay_function="asymptotic_decay")
        som._weights = init.reshape(rows, cols, dim).astype(np.float64).copy()
        t = time.perf_counter()
        if kind == "minisom-online":
            som.train(data, d["epochs"] * d["n"], random_order=True)
        else:
            som._learning_rate = 1.0
            som.train_batch_offline(data, d["epochs"])
        out = {"seconds": time.perf_counter() - t}
        codebook = som.get_weights().reshape(rows * cols, dim)
    elif kind.startswith("somkit-python"):
        # somkit from Python (python/): the native API with the Rust runner's settings.
        import somkit
        som = somkit.Som(somkit.Grid(rows, cols), init)
        if kind == "somkit-python-online":
            order = minisom_order(d["n"], d["epochs"] * d["n"], rows, cols, dim)
            half = len(order) / 2
            t = time.perf_counter()
            som.train_presentations(data, order, learning_rate=somkit.Schedule.inverse(d["lr0"], half),
                                    radius=somkit.Schedule.inverse(d["sigma0"], half))
        else:
            t = time.perf_counter()
            som.train(data, d["epochs"], mode="batch", radius=somkit.Schedule.linear(d["sigma0"], 1.0))
        out = {"seconds": time.perf_counter() - t}
        codebook = som.codebook
    elif kind.startswith("somkit-minisom"):
        # The MiniSom worker's code with `from somkit import MiniSom`.
        from somkit import MiniSom
        som = MiniSom(rows, cols, dim, sigma=d["sigma0"], learning_rate=d["lr0"],
                      neighborhood_function="gaussian", topology="rectangular",
                      activation_distance="euclidean", random_seed=0,
                      decay_function="asymptotic_decay",
                      sigma_decay_function="asymptotic_decay")
        som._weights = init.reshape(rows, cols, dim).astype(np.float64).copy()
        t = time.perf_counter()
        if kind == "somkit-minisom-online":
            som.train(data, d["epochs"] * d["n"], random_order=True)
        else:
            som._learning_rate = 1.0
            som.train_batch_offline(data, d["epochs"])
        out = {"seconds": time.perf_counter() - t}
        codebook = som.get_weights().reshape(rows * cols, dim)
    elif kind == "somoclu-batch":
        import somoclu
        som = somoclu.Somoclu(cols, rows, kerneltype=0, maptype="planar",
                              gridtype="rectangular", neighborhood="gaussian",
                              std_coeff=0.5, initialcodebook=init.copy(), verbose=0)
        t = time.perf_counter()
        # somoclu's gaussian uses sigma = std_coeff * radius: radius0 = 2 sigma0.
        som.train(data, epochs=d["epochs"], radius0=2 * d["sigma0"], radiusN=2,
                  radiuscooling="linear", scale0=1.0, scaleN=1.0,
                  scalecooling="exponential")  # a linear scale with one epoch divides by zero
        out = {"seconds": time.perf_counter() - t}
        codebook = som.codebook.reshape(rows * cols, dim)
    else:
        raise SystemExit(f"unknown worker {kind}")
    if codebook is not None:
        np.asarray(codebook, dtype=np.float32).tofile(d["out"])
    out["peak_rss_kib"] = peak_rss_kib()
    print(json.dumps(out))


# ---------------------------------------------------------------- the parent

def run_worker(spec, env=None):
    res = subprocess.run([sys.executable, __file__, "--worker", json.dumps(spec)],
                         capture_output=True, text=True, env=env)
    if res.returncode != 0:
        raise SystemExit(f"{spec['kind']} failed:\n{res.stderr}")
    return json.loads(res.stdout.strip().splitlines()[-1])


def minisom_order(n, presentations, rows, cols, dim, seed=0):
    """The sample sequence MiniSom's `train(random_order=True)` presents with
    `random_seed=seed`: its generator first draws the random initial weights, then shuffles
    `arange(presentations) % n`."""
    import numpy as np
    rs = np.random.RandomState(seed)
    rs.rand(rows, cols, dim)
    order = np.arange(presentations) % n
    rs.shuffle(order)
    return order.astype(np.uint32)


def run_somkit(spec, runner):
    args = [runner, spec["data"], str(spec["n"]), str(spec["dim"]), spec["init"],
            str(spec["rows"]), str(spec["cols"]), spec["mode"], str(spec["epochs"]),
            str(spec["sigma0"]), str(spec["lr0"]), spec["out"]]
    if "cutoff" in spec:
        args.append(str(spec["cutoff"]))
    env = dict(os.environ)
    if spec["mode"] == "online":
        # Present the very sequence MiniSom presents, so that results compare one to one.
        order = minisom_order(spec["n"], spec["epochs"] * spec["n"], spec["rows"], spec["cols"], spec["dim"])
        path = spec["out"] + ".order"
        order.tofile(path)
        env["SOMKIT_ORDER"] = path
    res = subprocess.run(args, capture_output=True, text=True, env=env)
    if res.returncode != 0:
        raise SystemExit(f"somkit failed:\n{res.stderr}")
    return json.loads(res.stdout.strip().splitlines()[-1])


def quality(data, codebook, rows, cols):
    """QE and TE (8-neighbourhood, planar rectangular grid) computed in float64."""
    import numpy as np
    x = data.astype(np.float64)
    w = codebook.astype(np.float64)
    w2 = (w * w).sum(1)
    qe, te = 0.0, 0
    for s in range(0, len(x), 1000):
        xb = x[s:s + 1000]
        d2 = (xb * xb).sum(1)[:, None] - 2 * xb @ w.T + w2[None, :]
        two = np.argsort(d2, axis=1)[:, :2]
        first = d2[np.arange(len(xb)), two[:, 0]]
        qe += np.sqrt(np.maximum(first, 0)).sum()
        r0, c0 = np.divmod(two[:, 0], cols)
        r1, c1 = np.divmod(two[:, 1], cols)
        te += int((np.maximum(abs(r0 - r1), abs(c0 - c1)) > 1).sum())
    return qe / len(x), te / len(x)


def build_runner():
    subprocess.check_call(["cargo", "build", "--release", "-q", "-p", "somkit",
                           "--example", "compare_runner"], cwd=ROOT)
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    return os.path.join(target, "release", "examples", "compare_runner")


def install_somkit_python():
    """(Re)installs the Python package from python/ into this venv (a no-op rebuild when
    nothing changed)."""
    subprocess.check_call([sys.executable, "-m", "pip", "install", "-q", os.path.join(ROOT, "python")])


def colours16():
    import numpy as np
    path = os.path.join(ROOT, "data", "colors", "colors16.csv")
    rows = [line.strip().split(",") for line in open(path) if line.strip()]
    return np.array([[float(v) for v in r[1:4]] for r in rows[1:]], dtype=np.float32)


def main():
    import numpy as np
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true", help="a small problem (smoke test)")
    p.add_argument("--skip-minisom-online", action="store_true",
                   help="skip MiniSom's online epoch (about 2.5 minutes)")
    p.add_argument("--skip-python", action="store_true",
                   help="skip the rows of somkit from Python (python/, built on first use)")
    args = p.parse_args()
    n, dim, side = (1000, 784, 20) if args.quick else (10_000, 784, 50)
    runner = build_runner()
    tmp = tempfile.mkdtemp(prefix="somkit-compare-")
    rng = np.random.default_rng(0)
    data = rng.random((n, dim), dtype=np.float32)
    init = data[rng.choice(n, side * side, replace=side * side > n)].copy()
    data.tofile(os.path.join(tmp, "data.f32"))
    init.tofile(os.path.join(tmp, "init.f32"))
    base = {"data": os.path.join(tmp, "data.f32"), "init": os.path.join(tmp, "init.f32"),
            "n": n, "dim": dim, "rows": side, "cols": side, "epochs": 1,
            "sigma0": 5.0, "lr0": 0.5}
    table = []

    def record(case, name, res, codebook_path, cb_data, map_side=side):
        qe = te = float("nan")
        if codebook_path:
            cb = np.fromfile(codebook_path, dtype=np.float32).reshape(map_side * map_side, -1)
            qe, te = quality(cb_data, cb, map_side, map_side)
        table.append((case, name, res["seconds"], res["peak_rss_kib"] / 1024, qe, te))
        print(f"  {case:<12} {name:<34} {res['seconds']:9.3f} s", file=sys.stderr, flush=True)

    gemm = run_worker({**base, "kind": "numpy-gemm"})
    record("mnist-shape", "numpy f32 GEMM (BMU shape)", gemm, None, data)
    # Online, one epoch.
    out = os.path.join(tmp, "somkit-online.f32")
    record("mnist-shape", "somkit online", run_somkit({**base, "mode": "online", "out": out}, runner), out, data)
    if not args.skip_minisom_online:
        out = os.path.join(tmp, "minisom-online.f32")
        record("mnist-shape", "MiniSom train (online)", run_worker({**base, "kind": "minisom-online", "out": out}), out, data)
    # Batch, one epoch at sigma0 = 25 (half the map).
    batch = {**base, "sigma0": side / 2}
    out = os.path.join(tmp, "somkit-batch.f32")
    record("mnist-shape", "somkit batch", run_somkit({**batch, "mode": "batch", "out": out}, runner), out, data)
    for threads in (2, 1):
        out = os.path.join(tmp, f"somoclu-{threads}.f32")
        env = {**os.environ, "OMP_NUM_THREADS": str(threads)}
        record("mnist-shape", f"somoclu batch ({threads} thread{'s' if threads > 1 else ''})",
               run_worker({**batch, "kind": "somoclu-batch", "out": out}, env), out, data)
    out = os.path.join(tmp, "minisom-batch.f32")
    record("mnist-shape", "MiniSom train_batch_offline", run_worker({**batch, "kind": "minisom-batch", "out": out}), out, data)

    # somkit from Python: the native API (same settings as the Rust runner: the overhead of
    # the bindings) and the MiniSom drop-in on the MiniSom worker's code.
    if not args.skip_python:
        install_somkit_python()
        for kind, name, spec in (
                ("somkit-python-online", "somkit from Python, online", base),
                ("somkit-python-batch", "somkit from Python, batch", batch),
                ("somkit-minisom-online", "somkit.MiniSom train (online)", base),
                ("somkit-minisom-batch", "somkit.MiniSom train_batch_offline", batch)):
            out = os.path.join(tmp, f"{kind}.f32")
            record("mnist-shape", name, run_worker({**spec, "kind": kind, "out": out}), out, data)

    # The report's 16 colours, 100 online epochs on 50 x 50.
    colours = colours16()
    cpath = os.path.join(tmp, "colours.f32")
    colours.tofile(cpath)
    cside = 50
    cinit = np.full((cside * cside, 3), 0.5, dtype=np.float32)
    cinit += rng.random(cinit.shape, dtype=np.float32) * 0.01
    cinit_path = os.path.join(tmp, "colours-init.f32")
    cinit.tofile(cinit_path)
    small = {**base, "data": cpath, "init": cinit_path, "n": len(colours), "dim": 3,
             "rows": cside, "cols": cside, "epochs": 100, "sigma0": 3.0, "lr0": 0.5}
    out = os.path.join(tmp, "somkit-colours.f32")
    record("colours16", "somkit online (100 epochs)", run_somkit({**small, "mode": "online", "out": out}, runner), out, colours, cside)
    out = os.path.join(tmp, "somkit-colours-cut.f32")
    record("colours16", "somkit online, cut-off 3σ (100 epochs)", run_somkit({**small, "mode": "online", "out": out, "cutoff": 3.0}, runner), out, colours, cside)
    out = os.path.join(tmp, "minisom-colours.f32")
    record("colours16", "MiniSom train (100 epochs)", run_worker({**small, "kind": "minisom-online", "out": out}), out, colours, cside)
    out = os.path.join(tmp, "somoclu-colours.f32")
    record("colours16", "somoclu batch (100 epochs)", run_worker({**small, "kind": "somoclu-batch", "out": out}), out, colours, cside)

    print(f"\nMachine: {os.cpu_count()} cores; data {n} x {dim}, map {side} x {side}\n")
    print("| case | implementation | seconds | peak memory (MiB) | QE | TE |")
    print("|---|---|---:|---:|---:|---:|")
    for case, name, s, mem, qe, te in table:
        qe_s = "" if qe != qe else f"{qe:.4f}"
        te_s = "" if te != te else f"{te:.4f}"
        print(f"| {case} | {name} | {s:.3f} | {mem:.0f} | {qe_s} | {te_s} |")
    by = {(c, nm): s for c, nm, s, *_ in table}
    def ratio(a, b):
        if a in by and b in by:
            print(f"{b[1]} / {a[1]}: {by[b] / by[a]:.1f}x")
    print()
    ratio(("mnist-shape", "numpy f32 GEMM (BMU shape)"), ("mnist-shape", "somkit batch"))
    ratio(("mnist-shape", "somkit online"), ("mnist-shape", "MiniSom train (online)"))
    ratio(("mnist-shape", "somkit batch"), ("mnist-shape", "somoclu batch (2 threads)"))
    ratio(("mnist-shape", "somkit batch"), ("mnist-shape", "MiniSom train_batch_offline"))
    ratio(("colours16", "somkit online (100 epochs)"), ("colours16", "MiniSom train (100 epochs)"))
    ratio(("colours16", "somkit online, cut-off 3σ (100 epochs)"), ("colours16", "MiniSom train (100 epochs)"))
    ratio(("colours16", "somkit online (100 epochs)"), ("colours16", "somoclu batch (100 epochs)"))
    ratio(("mnist-shape", "somkit online"), ("mnist-shape", "somkit from Python, online"))
    ratio(("mnist-shape", "somkit batch"), ("mnist-shape", "somkit from Python, batch"))
    ratio(("mnist-shape", "somkit.MiniSom train (online)"), ("mnist-shape", "MiniSom train (online)"))
    ratio(("mnist-shape", "somkit.MiniSom train_batch_offline"), ("mnist-shape", "MiniSom train_batch_offline"))


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--worker":
        worker(sys.argv[2])
    else:
        ensure_venv()
        main()
