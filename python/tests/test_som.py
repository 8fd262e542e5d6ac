"""The native API: grids, schedules, training, measurements, labels, model files."""

import copy
import pickle
import threading
import time

import numpy as np
import pytest

from somkit import Grid, Quality, Schedule, Som, TrainReport


def test_hexagonal_neighbours_are_at_distance_one():
    for toroidal in (False, True):
        g = Grid(6, 5, "hexagonal", toroidal=toroidal)
        for unit in range(g.units):
            neighbours = g.neighbours(unit)
            assert all(g.distance(unit, n) == pytest.approx(1.0) for n in neighbours)
            if toroidal:
                assert len(neighbours) == 6
    g = Grid(4, 4, toroidal=True)
    assert g.distance(g.index(0, 0), g.index(3, 3)) == pytest.approx(np.sqrt(2))
    assert g.neighbour_counts().tolist() == [8] * 16
    assert Grid(3, 3).neighbour_counts().tolist() == [3, 5, 3, 5, 8, 5, 3, 5, 3]
    assert Grid.line(5).cols == 5 and len(Grid.line(5)) == 5
    assert Grid(2, 3).positions().shape == (6, 2)
    assert Grid(2, 3, "hexagonal").position(3) == pytest.approx((0.5, np.sqrt(3) / 2))
    assert pickle.loads(pickle.dumps(g)) == g


def test_schedules():
    assert Schedule.linear(0.3, 0.0).value(50, 100) == pytest.approx(0.15)
    assert Schedule.inverse(0.5, 50.0).value(50, 100) == pytest.approx(0.25)
    assert Schedule.exponential(2.0, 10.0).value(10, 100) == pytest.approx(2 / np.e)
    assert Schedule.constant(0.4).start == 0.4
    s = Schedule.inverse(1.0, 3.0)
    assert pickle.loads(pickle.dumps(s)) == s
    assert "inverse" in repr(s)


@pytest.mark.parametrize("mode", ["online", "batch"])
@pytest.mark.parametrize("topology,toroidal", [("rectangular", False), ("hexagonal", True)])
def test_training_improves_the_map(uniform32, mode, topology, toroidal):
    grid = Grid(8, 6, topology, toroidal)
    som = Som.initialised(grid, uniform32, init="uniform", seed=1)
    before = som.quality(uniform32)
    report = som.train(uniform32, 5, mode=mode, radius=Schedule.linear(3.0, 0.7),
                       record_quality=True)
    assert isinstance(report, TrainReport) and report.epochs_run == 5
    after = som.quality(uniform32)
    assert isinstance(after, Quality)
    # A random start fits 6-D data closely but keeps no topology; training orders it.
    assert after.topographic_error < 0.2 < before.topographic_error
    assert report.history[-1].quality.quantization_error == pytest.approx(
        after.quantization_error)
    assert report.history[0].sigma == pytest.approx(3.0 if mode == "batch" else 2.6, rel=0.1)


@pytest.mark.parametrize("kernel", ["gaussian", "bubble", "mexican_hat", "triangle"])
def test_every_neighbourhood_trains(uniform32, kernel):
    som = Som.initialised(Grid(5, 5), uniform32, init="samples", seed=2)
    lr = 0.05 if kernel == "mexican_hat" else 0.5
    som.train(uniform32, 2, learning_rate=Schedule.linear(lr, 0.01), neighbourhood=kernel)
    assert np.isfinite(som.codebook).all()
    som.train(uniform32, 2, mode="batch", neighbourhood=kernel, cutoff=2.0)
    assert np.isfinite(som.codebook).all()


def test_same_seed_same_bits_and_resumable_runs(uniform32):
    grid = Grid(7, 7)
    start = Som.initialised(grid, uniform32, init="pca")
    a, b, c = start.copy(), start.copy(), copy.deepcopy(start)
    kwargs = dict(learning_rate=Schedule.linear(0.5, 0.02), seed=9)
    a.train(uniform32, 4, **kwargs)
    b.train(uniform32, 4, **kwargs)
    np.testing.assert_array_equal(a.codebook, b.codebook)
    c.train(uniform32, 4, stop_epoch=2, **kwargs)
    c.train(uniform32, 4, start_epoch=2, **kwargs)
    np.testing.assert_array_equal(a.codebook, c.codebook)
    d = start.copy()
    d.train(uniform32, 4, learning_rate=Schedule.linear(0.5, 0.02), seed=10)
    assert not np.array_equal(a.codebook, d.codebook)


def test_inputs_are_read_in_any_layout(uniform32):
    som = Som.initialised(Grid(5, 6), uniform32, init="pca")
    units, dist = som.bmus(uniform32)
    fortran = np.asfortranarray(uniform32)
    as64 = uniform32.astype(np.float64)
    strided = np.repeat(uniform32, 2, axis=0)[::2]
    for variant in (fortran, as64, strided, uniform32.tolist()):
        u2, d2 = som.bmus(variant)
        np.testing.assert_array_equal(units, u2)
        np.testing.assert_allclose(dist, d2)
    assert units.dtype == np.int64 and dist.dtype == np.float64
    ints = (uniform32 * 10).astype(np.int32)
    assert som.bmus(ints)[0].shape == (500,)


def test_measurements(uniform32):
    som = Som.initialised(Grid(6, 6), uniform32, init="pca")
    som.train(uniform32, 3, mode="batch")
    hits = som.hit_map(uniform32)
    assert hits.dtype == np.uint64 and hits.sum() == len(uniform32)
    units, dist = som.bmus(uniform32)
    assert np.bincount(units, minlength=36).tolist() == hits.tolist()
    unit, d = som.bmu(uniform32[7])
    assert (unit, d) == (units[7], pytest.approx(dist[7]))
    all_d = som.distances(uniform32[7])
    assert all_d.argmin() == unit and all_d.shape == (36,)
    q = som.quality(uniform32)
    assert q.quantization_error == pytest.approx(dist.mean())
    assert som.quantization_error(uniform32) == q.quantization_error
    assert som.topographic_error(uniform32) == q.topographic_error
    assert q.loss == pytest.approx(np.sqrt((dist ** 2).sum()), rel=1e-5)
    assert som.u_matrix().shape == (36,)
    np.testing.assert_array_equal(som.component_plane(2), som.codebook[:, 2])
    np.testing.assert_array_equal(som.weights(5), som.codebook[5])
    assert som.distortion(uniform32, sigma=1.0) > 0


def test_missing_values(uniform32):
    x = uniform32.copy()
    x[::7, 2] = np.nan
    som = Som.initialised(Grid(5, 5), x, init="pca", allow_missing=True)
    som.train(x, 2, mode="batch", allow_missing=True)
    assert np.isfinite(som.codebook).all()
    assert som.hit_map(x, allow_missing=True).sum() == len(x)
    assert 0 <= som.bmu(x[0], allow_missing=True)[0] < 25


def test_labels_and_classification(iris_like):
    data, target = iris_like
    som = Som.initialised(Grid(6, 6, "hexagonal"), data, init="pca")
    som.train(data, 10, mode="batch", radius=Schedule.linear(3.0, 0.5))
    som.vote_labels(data, target)
    classes, counts = som.label_votes
    assert classes == ["0", "1", "2"] and counts.shape == (36, 3)
    assert counts.sum() == len(data)
    predicted = som.classify(data)
    assert np.mean(np.array(predicted) == target.astype(str)) > 0.9


def test_save_load_pickle(tmp_path, iris_like):
    data, target = iris_like
    som = Som.initialised(Grid(4, 6, "hexagonal", toroidal=True), data, init="uniform",
                          seed=4, distance="manhattan")
    som.train(data, 2)
    som.vote_labels(data, target)
    path = tmp_path / "map.som"
    som.save(path)
    loaded = Som.load(str(path))
    np.testing.assert_array_equal(loaded.codebook, som.codebook)
    assert loaded.distance == "manhattan" and loaded.grid == som.grid
    assert loaded.classify(data) == som.classify(data)
    assert Som.from_bytes(som.to_bytes()).to_bytes() == som.to_bytes()
    assert pickle.loads(pickle.dumps(som)).to_bytes() == som.to_bytes()
    som.distance = "cosine"
    assert som.distance == "cosine"


def test_codebook_is_a_copy_and_settable():
    som = Som(Grid(2, 2), np.zeros((4, 3)))
    cb = som.codebook
    cb[0, 0] = 5.0
    assert som.codebook[0, 0] == 0.0
    som.codebook = cb
    assert som.codebook[0, 0] == 5.0 and som.codebook.dtype == np.float32


def test_presentations_follow_the_given_order(uniform32):
    som = Som.initialised(Grid(4, 4), uniform32, init=0.5)
    other = som.copy()
    order = np.arange(len(uniform32))
    som.train_presentations(uniform32, order, learning_rate=0.3, radius=1.0)
    other.train(uniform32, 1, order="sequential", learning_rate=0.3, radius=1.0)
    np.testing.assert_array_equal(som.codebook, other.codebook)


def test_training_releases_the_gil():
    """While one thread trains, the main thread keeps running Python code."""
    x = np.random.default_rng(3).random((4000, 64), dtype=np.float32)
    som = Som.initialised(Grid(30, 30), x, init="pca")
    done = threading.Event()

    def work():
        som.train(x, 3, learning_rate=0.3)
        done.set()

    thread = threading.Thread(target=work)
    thread.start()
    ticks = 0
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    thread.join()
    assert ticks > 20, "the main thread was blocked while the map trained"
