"""somkit.MiniSom against minisom.MiniSom 2.3.6: same seed, same code, same weights."""

import numpy as np
import pytest

import somkit

minisom = pytest.importorskip("minisom")

ATOL = 2e-5


def pair(*args, **kwargs):
    """The same map built by both libraries."""
    return somkit.MiniSom(*args, **kwargs), minisom.MiniSom(*args, **kwargs)


def assert_same_weights(ours, theirs, atol=ATOL):
    w = ours.get_weights()
    assert w.shape == theirs.get_weights().shape
    np.testing.assert_allclose(w, theirs.get_weights(), rtol=0, atol=atol)


@pytest.mark.parametrize("topology,x,y", [("rectangular", 6, 7), ("hexagonal", 5, 7),
                                          ("hexagonal", 6, 4)])
def test_initial_weights_are_minisoms(topology, x, y):
    ours, theirs = pair(x, y, 3, random_seed=42, topology=topology)
    assert_same_weights(ours, theirs, atol=1e-7)


@pytest.mark.parametrize("random_order,use_epochs", [(False, False), (True, False),
                                                     (True, True), (False, True)])
def test_train_gives_minisoms_weights(iris_like, random_order, use_epochs):
    data, _ = iris_like
    ours, theirs = pair(7, 7, 4, sigma=1.5, learning_rate=0.5, random_seed=3)
    iterations = 5 if use_epochs else 600
    for som in (ours, theirs):
        som.train(data, iterations, random_order=random_order, use_epochs=use_epochs)
    assert_same_weights(ours, theirs)


@pytest.mark.parametrize("decay,sigma_decay", [
    ("inverse_decay_to_zero", "inverse_decay_to_one"),
    ("linear_decay_to_zero", "linear_decay_to_one"),
    ("asymptotic_decay", "inverse_decay_to_one"),
])
def test_every_decay_function(iris_like, decay, sigma_decay):
    data, _ = iris_like
    ours, theirs = pair(6, 8, 4, sigma=2.0, learning_rate=0.3, random_seed=11,
                        decay_function=decay, sigma_decay_function=sigma_decay)
    for som in (ours, theirs):
        som.train_random(data, 400)
    assert_same_weights(ours, theirs)


@pytest.mark.parametrize("x,y", [(5, 7), (6, 4), (4, 6)])
def test_hexagonal_training_matches_for_both_row_parities(iris_like, x, y):
    data, _ = iris_like
    ours, theirs = pair(x, y, 4, sigma=1.2, random_seed=5, topology="hexagonal")
    for som in (ours, theirs):
        som.train(data, 500, random_order=True)
    assert_same_weights(ours, theirs)
    assert ours.winner(data[0]) == tuple(int(v) for v in theirs.winner(data[0]))


def test_mexican_hat(iris_like):
    data, _ = iris_like
    ours, theirs = pair(6, 6, 4, sigma=2.0, learning_rate=0.1, random_seed=2,
                        neighborhood_function="mexican_hat")
    for som in (ours, theirs):
        som.train_batch(data, 300)
    assert_same_weights(ours, theirs, atol=1e-4)


def test_random_and_pca_initialisation(iris_like):
    data, _ = iris_like
    ours, theirs = pair(5, 6, 4, random_seed=9)
    ours.random_weights_init(data)
    theirs.random_weights_init(data)
    assert_same_weights(ours, theirs, atol=1e-6)
    # The generator has advanced identically: training order matches too.
    ours.train_random(data, 200)
    theirs.train_random(data, 200)
    assert_same_weights(ours, theirs)
    ours.pca_weights_init(data)
    theirs.pca_weights_init(data)
    assert_same_weights(ours, theirs, atol=1e-6)


@pytest.mark.parametrize("learning_rate", [0.5, 1.0])
def test_train_batch_offline(iris_like, learning_rate):
    data, _ = iris_like
    ours, theirs = pair(6, 6, 4, sigma=2.5, learning_rate=learning_rate, random_seed=4)
    for som in (ours, theirs):
        som.pca_weights_init(data)
        som.train_batch_offline(data, 6)
    assert_same_weights(ours, theirs, atol=1e-4)


@pytest.mark.parametrize("topology", ["rectangular", "hexagonal"])
def test_measurements_on_the_same_weights(iris_like, topology):
    data, labels = iris_like
    ours, theirs = pair(7, 5, 4, sigma=1.5, random_seed=1, topology=topology)
    theirs.train_random(data, 800)
    ours._weights = theirs.get_weights()
    w32 = theirs.get_weights().astype(np.float32).astype(np.float64)
    theirs._weights = w32  # both now hold exactly the float32 weights

    assert ours.winner(data[3]) == tuple(int(v) for v in theirs.winner(data[3]))
    np.testing.assert_allclose(ours.activate(data[3]), theirs.activate(data[3]),
                               rtol=1e-5, atol=1e-6)
    np.testing.assert_allclose(ours.quantization(data), theirs.quantization(data),
                               atol=1e-6)
    assert ours.quantization_error(data) == pytest.approx(theirs.quantization_error(data),
                                                          rel=1e-5)
    assert ours.topographic_error(data) == pytest.approx(theirs.topographic_error(data))
    np.testing.assert_array_equal(ours.activation_response(data),
                                  theirs.activation_response(data))
    ours_wm = ours.win_map(data, return_indices=True)
    theirs_wm = theirs.win_map(data, return_indices=True)
    assert {k: v for k, v in ours_wm.items()} == {
        tuple(int(c) for c in k): v for k, v in theirs_wm.items()}
    ours_lm = ours.labels_map(data, labels)
    theirs_lm = theirs.labels_map(data, labels)
    assert dict(ours_lm) == {tuple(int(c) for c in k): v for k, v in theirs_lm.items()}
    for scaling in ("sum", "mean"):
        np.testing.assert_allclose(ours.distance_map(scaling), theirs.distance_map(scaling),
                                   rtol=1e-5)


def test_hexagonal_distance_map_uses_the_true_neighbours():
    """MiniSom's hexagonal distance map assumes one row parity; with an even y it
    compares neurons that are not neighbours. somkit uses the 6 units at distance 1."""
    ours = somkit.MiniSom(4, 4, 2, topology="hexagonal", random_seed=0)
    xx, yy = ours.get_euclidean_coordinates()
    w = np.stack([xx, yy], axis=-1)  # weights = plane positions: neighbours at 1
    ours._weights = w
    dm = ours.distance_map(scaling="mean")
    np.testing.assert_allclose(dm, np.ones((4, 4)), rtol=1e-6)


@pytest.mark.parametrize("distance", ["manhattan", "cosine", "euclidean"])
def test_activation_distances(iris_like, distance):
    data, _ = iris_like
    ours, theirs = pair(6, 6, 4, random_seed=8, activation_distance=distance)
    for som in (ours, theirs):
        som.train_random(data, 300)
    atol = 1e-3 if distance == "cosine" else ATOL  # MiniSom adds 1e-8 to the cosine
    assert_same_weights(ours, theirs, atol=atol)


def test_chebyshev_takes_the_absolute_value():
    som = somkit.MiniSom(1, 2, 2, activation_distance="chebyshev", random_seed=0)
    som._weights = np.array([[[0.0, 0.0], [5.0, 5.0]]])
    # |(4, 4) − (5, 5)| = 1 beats |(4, 4) − (0, 0)| = 4; MiniSom's max(x − w) picks unit 1
    # only by accident of sign, so check a point where it would not: (−9, 0).
    assert som.winner([4.0, 4.0]) == (0, 1)
    assert som.winner([-9.0, 0.0]) == (0, 0)
    np.testing.assert_allclose(som.activate([-9.0, 0.0]), [[9.0, 14.0]])
