"""The parts of MiniSom 2.3.6 that its own test suite and code in the wild touch beyond
the public methods: writable ``_weights``, callables, fixed points, private methods."""

import gc
import sys

import numpy as np
import pytest

import somkit

minisom = pytest.importorskip("minisom")

ATOL = 2e-5


def pair(*args, **kwargs):
    return somkit.MiniSom(*args, **kwargs), minisom.MiniSom(*args, **kwargs)


def same(a, b, atol=ATOL):
    np.testing.assert_allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float),
                               rtol=0, atol=atol)


# ------------------------------------------------------------------ writable weights


def test_in_place_writes_to_weights_take_effect():
    ours, theirs = pair(5, 5, 1)
    for som in (ours, theirs):
        som._weights = np.zeros((5, 5, 1))
        som._weights[2, 3] = 5.0
        som._weights[1, 1] = 2.0
    for som in (ours, theirs):
        assert som.winner([5.0]) == (2, 3)
        assert som.quantization_error([[4], [1]]) == 1.0
    ours.get_weights()[4, 4] = 9.0
    assert ours.winner([9.0]) == (4, 4)


def test_an_assigned_array_is_the_weights_array():
    som = somkit.MiniSom(3, 3, 2, random_seed=0)
    w = np.zeros((3, 3, 2))
    som._weights = w
    assert som._weights is w and som.get_weights() is w
    w[1, 2] = [3.0, 3.0]
    assert som.winner([3.0, 3.0]) == (1, 2)
    som.train(np.random.default_rng(0).random((20, 2)), 50)
    assert np.abs(w).sum() > 0  # training wrote into the same array, as MiniSom does
    # A list or an array of another dtype or shape is copied in.
    som._weights = [[[1.0, 0.0]] * 3] * 3
    assert som._weights.dtype == np.float64 and som._weights.shape == (3, 3, 2)


def test_views_of_the_weights_stay_live():
    som = somkit.MiniSom(4, 4, 3, random_seed=1)
    row = som._weights[2]
    row[1] = [7.0, 7.0, 7.0]
    assert som.winner([7.0, 7.0, 7.0]) == (2, 1)
    som.pca_weights_init(np.random.default_rng(2).random((30, 3)))
    np.testing.assert_array_equal(row, som._weights[2])


def test_the_fast_path_forgets_weights_nobody_holds():
    som = somkit.MiniSom(4, 4, 3, random_seed=1)
    data = np.random.default_rng(3).random((40, 3))
    som._weights[0, 0] = [0.5, 0.5, 0.5]
    gc.collect()
    som.train(data, 10)
    assert som._exposed is None  # no array handed out any more: calls run natively
    held = som.get_weights()
    som.train(data, 10)
    assert som._exposed is held and sys.getrefcount(held) > 2


def test_weights_are_float64_in_minisoms_layout_for_hexagonal_maps():
    for x, y in [(5, 4), (4, 5)]:
        ours, theirs = pair(x, y, 2, topology="hexagonal", random_seed=4)
        w = theirs._weights.copy()
        w[1, 3] = [9.0, -9.0]
        ours._weights = w
        theirs._weights = w
        assert ours._weights.dtype == np.float64
        assert ours.winner([9.0, -9.0]) == theirs.winner([9.0, -9.0]) == (1, 3)
        same(ours.activate([0.2, 0.1]), theirs.activate([0.2, 0.1]))


# ------------------------------------------------------------------ callables and options


def test_callable_decay_functions_give_minisoms_weights(iris_like):
    data, _ = iris_like

    def decay(value, t, max_iter):
        return value * (1 - t / max_iter) ** 2

    ours, theirs = pair(5, 6, 4, sigma=1.5, random_seed=2, decay_function=decay)
    for som in (ours, theirs):
        som.train_random(data, 200)
    same(ours._weights, theirs._weights)
    ours, theirs = pair(5, 6, 4, sigma=1.5, random_seed=2, decay_function=decay)
    for som in (ours, theirs):
        som.train_batch_offline(data, 4)
    same(ours._weights, theirs._weights)


def test_callable_sigma_decay_equals_the_named_one(iris_like):
    data, _ = iris_like
    named = somkit.MiniSom(5, 5, 4, sigma=2.0, random_seed=7,
                           sigma_decay_function="linear_decay_to_one")
    called = somkit.MiniSom(5, 5, 4, sigma=2.0, random_seed=7,
                            sigma_decay_function=lambda s, t, T: s + t * (1 - s) / T)
    for som in (named, called):
        som.train(data, 300, random_order=True)
    same(named._weights, called._weights)


def test_callable_activation_distance_gives_minisoms_weights(iris_like):
    data, _ = iris_like

    def euclidean(x, w):
        return np.linalg.norm(np.subtract(x, w), axis=-1)

    ours, theirs = pair(5, 5, 4, sigma=1.0, random_seed=1, activation_distance=euclidean)
    for som in (ours, theirs):
        som.train_random(data, 150)
    same(ours._weights, theirs._weights)
    assert ours.winner(data[3]) == theirs.winner(data[3])
    same(ours.activation_response(data), theirs.activation_response(data))
    assert dict(ours.win_map(data, return_indices=True)) == \
        dict(theirs.win_map(data, return_indices=True))


def test_callable_neighbourhood_equals_the_named_one(iris_like):
    data, _ = iris_like
    named = somkit.MiniSom(6, 5, 4, sigma=1.3, random_seed=9)
    called = somkit.MiniSom(6, 5, 4, sigma=1.3, random_seed=9)
    called.neighborhood = called._gaussian.__func__.__get__(called)  # the same, rebound
    gaussian = named._gaussian
    other = somkit.MiniSom(6, 5, 4, sigma=1.3, random_seed=9,
                           neighborhood_function=lambda c, s: gaussian(c, s))
    for som in (named, called, other):
        som.train(data, 200, random_order=True)
    same(named._weights, called._weights)
    same(named._weights, other._weights)


def test_fixed_points_give_minisoms_weights(iris_like):
    data, _ = iris_like
    fixed = {0: (0, 0), 7: (3, 2), 60: (1, 4)}
    ours, theirs = pair(4, 5, 4, sigma=1.0, random_seed=3)
    for som in (ours, theirs):
        som.train(data, 120, random_order=True, fixed_points=fixed)
    same(ours._weights, theirs._weights)


def test_distortion_measure_update_and_neighborhood_are_minisoms(iris_like):
    data, _ = iris_like
    ours, theirs = pair(5, 4, 4, sigma=1.4, random_seed=5)
    assert ours.distortion_measure(data) == pytest.approx(theirs.distortion_measure(data),
                                                          rel=1e-5)
    for som in (ours, theirs):
        som.update(data[0], (2, 1), 3, 10)
    same(ours._weights, theirs._weights)
    same(ours.neighborhood((1, 2), 1.1), theirs.neighborhood((1, 2), 1.1), atol=1e-12)


def test_private_formulas_are_minisoms():
    ours, theirs = pair(4, 6, 3, topology="hexagonal")
    for name in ("_inverse_decay_to_zero", "_linear_decay_to_zero", "_inverse_decay_to_one",
                 "_linear_decay_to_one", "_asymptotic_decay"):
        assert getattr(ours, name)(0.7, 3, 11) == getattr(theirs, name)(0.7, 3, 11)
    for name in ("_gaussian", "_mexican_hat", "_bubble", "_triangle"):
        same(getattr(ours, name)((2, 3), 1.5), getattr(theirs, name)((2, 3), 1.5), atol=1e-12)
    x, w = np.array([0.3, -0.2, 0.9]), np.random.default_rng(0).random((4, 6, 3))
    for name in ("_euclidean_distance", "_manhattan_distance"):
        same(getattr(ours, name)(x, w), getattr(theirs, name)(x, w), atol=1e-12)
    data = np.random.default_rng(1).random((7, 3))
    ours._weights = theirs._weights = w
    same(ours._distance_from_weights(data), theirs._distance_from_weights(data))
    for i in (0, 5, 23):
        assert ours._get_euclidean_coordinates_from_index(i) == \
            theirs._get_euclidean_coordinates_from_index(i)


def test_activate_with_a_scalar_like_minisom():
    ours, theirs = pair(5, 5, 1, random_seed=2)
    same(ours.activate(0.3), theirs.activate(0.3))
    ours, theirs = pair(3, 4, 2, random_seed=2)
    same(ours.activate(0.5), theirs.activate(0.5))
    assert ours.winner(0.5) == theirs.winner(0.5)


def test_distance_map_matches_minisom_on_rectangular_maps():
    # The rectangular and "mean" parts of MiniSom's test_distance_map (its hexagonal 2 x 2
    # part expects MiniSom's wrong answer, see python/README.md).
    for weights, scaling in [(np.array([[[1., 0.], [0., 1.]], [[1., 0.], [0., 1.]]]), "sum"),
                             (np.array([[1, 0, 1], [0, 1, 0], [1, 0, 1]]), "mean")]:
        x, y = weights.shape[:2]
        dim = weights.shape[2] if weights.ndim == 3 else 1
        ours, theirs = pair(x, y, dim, random_seed=1)
        ours._weights = theirs._weights = weights
        np.testing.assert_array_equal(ours.distance_map(scaling=scaling),
                                      theirs.distance_map(scaling=scaling))


def test_pickling_keeps_handed_out_writes(tmp_path):
    import pickle

    som = somkit.MiniSom(3, 3, 2, random_seed=0)
    som._weights[0, 0] = [4.0, 4.0]
    loaded = pickle.loads(pickle.dumps(som))
    assert loaded.winner([4.0, 4.0]) == (0, 0)
