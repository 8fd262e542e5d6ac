"""The bindings give the Rust library's results on the same seeds.

``examples/reference.rs`` trains three maps with the somkit library directly and saves
them; here the same data, configuration and seeds go through the Python API, and the
codebooks must be identical bit for bit (the model format stores raw float32 weights).
"""

import json
import os
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

from somkit import Grid, Schedule, Som

CRATE = Path(__file__).resolve().parents[1]


def reference_data(n, dim):
    """The values of ``reference_data`` in examples/reference.rs, in float32."""
    i = np.arange(n * dim, dtype=np.int64)
    v = ((i * 7919 + 13) % 1009).astype(np.float32) / np.float32(1009.0)
    return v.reshape(n, dim)


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """Runs the Rust example once; its output directory."""
    out = os.environ.get("SOMKIT_REFERENCE_DIR")
    if out:
        return Path(out)
    cargo = shutil.which("cargo")
    if cargo is None:
        pytest.skip("cargo is needed to build the Rust reference")
    out = tmp_path_factory.mktemp("reference")
    subprocess.run([cargo, "run", "--quiet", "--release", "--example", "reference", "--",
                    str(out)], cwd=CRATE, check=True)
    return out


def load(reference, name):
    return Som.load(reference / name)


def assert_quality(som, data, expected):
    q = som.quality(data)
    assert [q.quantization_error, q.topographic_error, q.loss] == expected


def test_online(reference):
    data = reference_data(300, 5)
    expected = json.loads((reference / "reference.json").read_text())
    som = Som.initialised(Grid(10, 12), data, init="pca", seed=0)
    som.train(data, 3, learning_rate=Schedule.linear(0.5, 0.01),
              radius=Schedule.linear(4.0, 1.0), seed=7)
    labels = [f"c{i % 3}" for i in range(300)]
    som.vote_labels(data, labels)
    rust = load(reference, "online.som")
    np.testing.assert_array_equal(som.codebook, rust.codebook)
    assert som.to_bytes() == rust.to_bytes()
    assert_quality(som, data, expected["online"])
    assert som.bmus(data)[0].tolist() == expected["online_bmus"]
    assert som.classify(data) == expected["online_classes"]


def test_batch(reference):
    data = reference_data(300, 5)
    expected = json.loads((reference / "reference.json").read_text())
    som = Som.initialised(Grid(8, 6, "hexagonal", toroidal=True), data, init="uniform",
                          seed=3)
    som.train(data, 5, mode="batch", radius=Schedule.linear(3.0, 0.5), cutoff=2.0)
    rust = load(reference, "batch.som")
    np.testing.assert_array_equal(som.codebook, rust.codebook)
    assert som.to_bytes() == rust.to_bytes()
    assert_quality(som, data, expected["batch"])


def test_presentations(reference):
    data = reference_data(300, 5)
    expected = json.loads((reference / "reference.json").read_text())
    som = Som.initialised(Grid.line(15), data, init="samples", seed=5,
                          distance="manhattan")
    order = (np.arange(700) * 113 + 5) % 300
    som.train_presentations(data, order, learning_rate=Schedule.inverse(0.05, 1.5),
                            radius=Schedule.exponential(3.0, 2.0),
                            neighbourhood="mexican_hat", time_unit="epoch")
    rust = load(reference, "presentations.som")
    np.testing.assert_array_equal(som.codebook, rust.codebook)
    assert som.to_bytes() == rust.to_bytes()
    assert_quality(som, data, expected["presentations"])
