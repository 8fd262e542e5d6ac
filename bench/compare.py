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
    python3 bench/compare.py --cases real --baseline RUNNER   # with an older somkit beside

Cases (--cases synthetic,real,python; all by default):
  synthetic    mnist-shape: 10,000 x 784 uniform random f32 (numpy seed 0), 50 x 50 map,
               gaussian: one online epoch (MiniSom `train`, 10,000 iterations, asymptotic
               decay of learning rate and sigma) and one batch epoch (MiniSom
               `train_batch_offline` with learning rate 1, i.e. Kohonen's batch map;
               somoclu's dense CPU kernel) plus a bare numpy f32 GEMM of the BMU shape.
               colours16: the report's 16 colours on a 50 x 50 map, 100 online epochs,
               sigma0 = 3, somkit with and without a cut-off of the gaussian at 3 sigma.
  real         the bundled MNIST digits (data/mnist-10k, pixels / 255): online 20 x 20 for 3
               epochs and 50 x 50 for 1 epoch (sigma0 = 5), batch 50 x 50 (1 epoch at
               sigma = 25); the same digits thresholded at 0.5 (binary), online 20 x 20 for 3
               epochs; 8 x 8 digits (the first 1,500, border cropped, 3 x 3 means: 64
               features) on 12 x 12 for 30 epochs (sigma0 = 3); the 16 colours on 50 x 50 for
               100 epochs at sigma0 = 12.5, exact and cut at 3 sigma; and TorchSOM's
               benchmark workload, 16,000 x 300 uniform (numpy seed 0) on 25 x 15 for 100
               epochs, online and batch (sigma0 = 5), beside TorchSOM's published figures.
               MiniSom runs that workload for one epoch only (its published 100 epochs took
               1,939 s), so somkit runs one epoch beside it too.
  python       somkit's Python package (python/, installed into bench/.venv on each run):
               the native API with the Rust runner's settings (the bindings' overhead) and
               `somkit.MiniSom` on the MiniSom worker's code (the drop-in's speed-up).

Online, every implementation presents the sequence MiniSom's `train(random_order=True)`
presents, from the same initial codebook (random samples, numpy seed 1 or 0).
`--baseline RUNNER` runs another build of `compare_runner` (an older somkit) right after
each somkit row, on the same files, and prints both with their ratio; `bench/baseline.sh`
builds commit 52ce4b8's runner and passes it here.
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


def mnist_digits():
    """The bundled 10,000 MNIST digits, pixels divided by 255 (f32, 10,000 x 784)."""
    import gzip
    import numpy as np
    path = os.path.join(ROOT, "data", "mnist-10k", "images-idx3-ubyte.gz")
    raw = gzip.open(path).read()
    return (np.frombuffer(raw, dtype=np.uint8, offset=16).reshape(-1, 784).astype(np.float32) / 255)


def digits_8x8(mnist, n=1500):
    """The first `n` digits as 8 x 8 images: the 2-pixel border cropped, 3 x 3 means."""
    n = min(n, len(mnist))
    x = mnist[:n].reshape(n, 28, 28)[:, 2:26, 2:26]
    return x.reshape(n, 8, 3, 8, 3).mean(axis=(2, 4)).reshape(n, 64).astype("float32")


class Bench:
    """The files, runners and table of one run."""

    def __init__(self, runner, baseline, tmp):
        self.runner, self.baseline, self.tmp = runner, baseline, tmp
        self.table = []
        self.ratios = []
        self.somkit_only = False

    def save(self, name, array):
        path = os.path.join(self.tmp, name)
        array.astype("float32").tofile(path)
        return path

    def case(self, name, data, rows, cols, epochs, sigma0, lr0=0.5, init_seed=1):
        """A case's spec: data and a random-samples initial codebook written to files."""
        import numpy as np
        rng = np.random.default_rng(init_seed)
        k = rows * cols
        init = data[rng.choice(len(data), k, replace=k > len(data))].copy()
        return {"case": name, "data": self.save(f"{name}.f32", data),
                "init": self.save(f"{name}-init.f32", init), "n": len(data),
                "dim": data.shape[1], "rows": rows, "cols": cols, "epochs": epochs,
                "sigma0": sigma0, "lr0": lr0, "values": data}

    def record(self, spec, name, res, codebook_path):
        import numpy as np
        qe = te = float("nan")
        if codebook_path:
            cb = np.fromfile(codebook_path, dtype=np.float32).reshape(spec["rows"] * spec["cols"], -1)
            qe, te = quality(spec["values"], cb, spec["rows"], spec["cols"])
        self.table.append((spec["case"], name, res["seconds"], res.get("peak_rss_kib", 0) / 1024, qe, te))
        print(f"  {spec['case']:<14} {name:<44} {res['seconds']:9.3f} s", file=sys.stderr, flush=True)

    def published(self, case, name, seconds):
        self.table.append((case, name, seconds, float("nan"), float("nan"), float("nan")))

    def somkit(self, spec, mode, name, cutoff=None):
        """somkit's Rust runner, then the baseline runner (if any) on the same files."""
        tag = name.replace(" ", "-").replace(",", "").replace("σ", "s")
        extra = {} if cutoff is None else {"cutoff": cutoff}
        out = os.path.join(self.tmp, f"{spec['case']}-{tag}.f32")
        self.record(spec, name, run_somkit({**spec, "mode": mode, "out": out, **extra}, self.runner), out)
        if self.baseline:
            out_b = out + ".baseline"
            self.record(spec, name + " @52ce4b8", run_somkit({**spec, "mode": mode, "out": out_b, **extra}, self.baseline), out_b)
            self.ratios.append(((spec["case"], name), (spec["case"], name + " @52ce4b8")))

    def worker(self, spec, kind, name, env=None):
        if self.somkit_only:
            return
        out = os.path.join(self.tmp, f"{spec['case']}-{kind}.f32")
        worker_spec = {k: v for k, v in spec.items() if k != "values"}
        self.record(spec, name, run_worker({**worker_spec, "kind": kind, "out": out}, env), out)

    def ratio(self, fast, slow):
        self.ratios.append(((fast[0], fast[1]), (slow[0], slow[1])))


def synthetic_cases(b, args):
    import numpy as np
    n, dim, side = (1000, 784, 20) if args.quick else (10_000, 784, 50)
    rng = np.random.default_rng(0)
    data = rng.random((n, dim), dtype=np.float32)
    init = data[rng.choice(n, side * side, replace=side * side > n)].copy()
    base = {"case": "mnist-shape", "data": b.save("data.f32", data), "init": b.save("init.f32", init),
            "n": n, "dim": dim, "rows": side, "cols": side, "epochs": 1,
            "sigma0": 5.0, "lr0": 0.5, "values": data}
    gemm = {"seconds": float("nan")} if b.somkit_only else run_worker({**{k: v for k, v in base.items() if k != "values"}, "kind": "numpy-gemm"})
    b.record(base, "numpy f32 GEMM (BMU shape)", gemm, None)
    b.somkit(base, "online", "somkit online")
    if not args.skip_minisom_online:
        b.worker(base, "minisom-online", "MiniSom train (online)")
    batch = {**base, "sigma0": side / 2}
    b.somkit(batch, "batch", "somkit batch")
    for threads in (2, 1):
        env = {**os.environ, "OMP_NUM_THREADS": str(threads)}
        b.worker(batch, "somoclu-batch", f"somoclu batch ({threads} thread{'s' if threads > 1 else ''})", env)
    b.worker(batch, "minisom-batch", "MiniSom train_batch_offline")
    if "python" in args.cases:
        install_somkit_python()
        for kind, name, spec in (
                ("somkit-python-online", "somkit from Python, online", base),
                ("somkit-python-batch", "somkit from Python, batch", batch),
                ("somkit-minisom-online", "somkit.MiniSom train (online)", base),
                ("somkit-minisom-batch", "somkit.MiniSom train_batch_offline", batch)):
            b.worker(spec, kind, name)
        b.ratio(("mnist-shape", "somkit online"), ("mnist-shape", "somkit from Python, online"))
        b.ratio(("mnist-shape", "somkit batch"), ("mnist-shape", "somkit from Python, batch"))
        b.ratio(("mnist-shape", "somkit.MiniSom train (online)"), ("mnist-shape", "MiniSom train (online)"))
        b.ratio(("mnist-shape", "somkit.MiniSom train_batch_offline"), ("mnist-shape", "MiniSom train_batch_offline"))
    b.ratio(("mnist-shape", "numpy f32 GEMM (BMU shape)"), ("mnist-shape", "somkit batch"))
    b.ratio(("mnist-shape", "somkit online"), ("mnist-shape", "MiniSom train (online)"))
    b.ratio(("mnist-shape", "somkit batch"), ("mnist-shape", "somoclu batch (2 threads)"))
    b.ratio(("mnist-shape", "somkit batch"), ("mnist-shape", "MiniSom train_batch_offline"))
    # The report's 16 colours, 100 online epochs on 50 x 50 from a near-grey start.
    colours = colours16()
    cinit = np.full((2500, 3), 0.5, dtype=np.float32)
    cinit += rng.random(cinit.shape, dtype=np.float32) * 0.01
    small = {"case": "colours16", "data": b.save("colours.f32", colours),
             "init": b.save("colours-init.f32", cinit), "n": len(colours), "dim": 3,
             "rows": 50, "cols": 50, "epochs": 100, "sigma0": 3.0, "lr0": 0.5, "values": colours}
    b.somkit(small, "online", "somkit online (100 epochs)")
    b.somkit(small, "online", "somkit online, cut-off 3σ (100 epochs)", cutoff=3.0)
    b.worker(small, "minisom-online", "MiniSom train (100 epochs)")
    b.worker(small, "somoclu-batch", "somoclu batch (100 epochs)")
    b.ratio(("colours16", "somkit online (100 epochs)"), ("colours16", "MiniSom train (100 epochs)"))
    b.ratio(("colours16", "somkit online, cut-off 3σ (100 epochs)"), ("colours16", "MiniSom train (100 epochs)"))
    b.ratio(("colours16", "somkit online (100 epochs)"), ("colours16", "somoclu batch (100 epochs)"))


def online_pair(b, spec, label):
    """somkit and MiniSom's `train`, same start, same sequence."""
    b.somkit(spec, "online", f"somkit online {label}")
    b.worker(spec, "minisom-online", f"MiniSom train {label}")
    b.ratio((spec["case"], f"somkit online {label}"), (spec["case"], f"MiniSom train {label}"))


def real_cases(b, args):
    import numpy as np
    mnist = mnist_digits()
    if args.quick:
        mnist = mnist[:1000]
    online_pair(b, b.case("mnist-20x20", mnist, 20, 20, 3, 5.0), "(3 epochs)")
    online_pair(b, b.case("mnist-50x50", mnist, 50, 50, 1, 5.0), "(1 epoch)")
    batch = b.case("mnist-batch", mnist, 50, 50, 1, 25.0)
    b.somkit(batch, "batch", "somkit batch (1 epoch, σ 25)")
    b.worker(batch, "minisom-batch", "MiniSom train_batch_offline (1 epoch)")
    b.ratio(("mnist-batch", "somkit batch (1 epoch, σ 25)"), ("mnist-batch", "MiniSom train_batch_offline (1 epoch)"))
    binary = (mnist > 0.5).astype(np.float32)
    online_pair(b, b.case("mnist-binary", binary, 20, 20, 3, 5.0), "(3 epochs)")
    digits = digits_8x8(mnist)
    online_pair(b, b.case("digits-8x8", digits, 12, 12, 30, 3.0), "(30 epochs)")
    colours = b.case("colours-12.5", colours16(), 50, 50, 100, 12.5)
    b.somkit(colours, "online", "somkit online (100 epochs)")
    b.somkit(colours, "online", "somkit online, cut-off 3σ (100 epochs)", cutoff=3.0)
    b.worker(colours, "minisom-online", "MiniSom train (100 epochs)")
    for name in ("somkit online (100 epochs)", "somkit online, cut-off 3σ (100 epochs)"):
        b.ratio(("colours-12.5", name), ("colours-12.5", "MiniSom train (100 epochs)"))
    torchsom_cases(b, args)


def torchsom_cases(b, args):
    """TorchSOM's benchmark workload: 16,000 x 300 uniform samples on a 25 x 15 map."""
    import numpy as np
    n = 1600 if args.quick else 16_000
    data = np.random.default_rng(0).random((n, 300), dtype=np.float32)
    epochs = 100
    full = b.case("torchsom", data, 25, 15, epochs, 5.0, init_seed=0)
    one = {**full, "epochs": 1}
    b.somkit(full, "online", f"somkit online ({epochs} epochs)")
    b.somkit(full, "batch", f"somkit batch ({epochs} epochs)")
    online_pair(b, {**one, "case": "torchsom-1"}, "(1 epoch)")
    b.somkit({**one, "case": "torchsom-1"}, "batch", "somkit batch (1 epoch)")
    b.worker({**one, "case": "torchsom-1"}, "minisom-batch", "MiniSom train_batch_offline (1 epoch)")
    b.ratio(("torchsom-1", "somkit batch (1 epoch)"), ("torchsom-1", "MiniSom train_batch_offline (1 epoch)"))
    for name, seconds in (("TorchSOM, T4 GPU (published)", 11.6),
                          ("TorchSOM, 8-core Xeon (published)", 30.4),
                          ("MiniSom (published)", 1939.0)):
        b.published("torchsom", f"{name}, {epochs} epochs", seconds)
        b.ratio(("torchsom", f"somkit online ({epochs} epochs)"), ("torchsom", f"{name}, {epochs} epochs"))
        b.ratio(("torchsom", f"somkit batch ({epochs} epochs)"), ("torchsom", f"{name}, {epochs} epochs"))


def print_table(b):
    print("| case | implementation | seconds | peak memory (MiB) | QE | TE |")
    print("|---|---|---:|---:|---:|---:|")
    for case, name, s, mem, qe, te in b.table:
        mem_s = "" if mem != mem else f"{mem:.0f}"
        qe_s = "" if qe != qe else f"{qe:.4f}"
        te_s = "" if te != te else f"{te:.4f}"
        print(f"| {case} | {name} | {s:.3f} | {mem_s} | {qe_s} | {te_s} |")
    by = {(c, nm): (s, qe, te) for c, nm, s, _, qe, te in b.table}
    print()
    for fast, slow in b.ratios:
        if fast in by and slow in by:
            note = ""
            (_, qa, ta), (_, qb, tb) = by[fast], by[slow]
            if qa == qa and qb == qb:
                note = f"   (QE {qa:.4f} vs {qb:.4f}, TE {ta:.4f} vs {tb:.4f})"
            print(f"{fast[0]}: {slow[1]} / {fast[1]}: {by[slow][0] / by[fast][0]:.2f}x{note}")


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--quick", action="store_true", help="smaller problems (a smoke test)")
    p.add_argument("--cases", default="synthetic,real,python",
                   help="comma-separated groups: synthetic, real, python (default: all)")
    p.add_argument("--skip-minisom-online", action="store_true",
                   help="skip MiniSom's online epoch of the synthetic case (about 2.5 minutes)")
    p.add_argument("--skip-python", action="store_true", help="the same as leaving out 'python'")
    p.add_argument("--somkit-only", action="store_true",
                   help="only the somkit rows (and the baseline's), for quick comparisons")
    p.add_argument("--baseline", metavar="RUNNER",
                   help="another compare_runner binary to run after every somkit row")
    args = p.parse_args()
    args.cases = {c.strip() for c in args.cases.split(",") if c.strip()}
    if args.skip_python:
        args.cases.discard("python")
    runner = build_runner()
    b = Bench(runner, args.baseline, tempfile.mkdtemp(prefix="somkit-compare-"))
    b.somkit_only = args.somkit_only
    started = time.perf_counter()
    if args.cases & {"synthetic", "python"}:
        synthetic_cases(b, args)
    if "real" in args.cases:
        real_cases(b, args)
    with open("/proc/loadavg") as f:
        load = " ".join(f.read().split()[:3])
    print(f"\nMachine: {os.cpu_count()} cores; load average at the end {load}; "
          f"{time.perf_counter() - started:.0f} s in all\n")
    print_table(b)


if __name__ == "__main__":
    if len(sys.argv) > 2 and sys.argv[1] == "--worker":
        worker(sys.argv[2])
    else:
        ensure_venv()
        main()
