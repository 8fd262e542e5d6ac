"""The usage shown in MiniSom's README, run with ``from somkit import MiniSom``: same
shapes as MiniSom, comparable quality."""

import pickle

import numpy as np
import pytest

from somkit import MiniSom

# The data of MiniSom's "How to use it" section (a list of lists).
README_DATA = [[0.80, 0.55, 0.22, 0.03],
               [0.82, 0.50, 0.23, 0.03],
               [0.80, 0.54, 0.22, 0.03],
               [0.80, 0.53, 0.26, 0.03],
               [0.79, 0.56, 0.22, 0.03],
               [0.75, 0.60, 0.25, 0.03],
               [0.77, 0.59, 0.22, 0.03]]


def test_basic_usage_on_lists():
    som = MiniSom(6, 6, 4, sigma=0.3, learning_rate=0.5)  # initialization of 6x6 SOM
    som.train(README_DATA, 100)  # trains the SOM with 100 iterations
    i, j = som.winner(README_DATA[0])
    assert 0 <= i < 6 and 0 <= j < 6
    assert som.get_weights().shape == (6, 6, 4)
    assert som.quantization_error(README_DATA) < 0.1


def test_export_and_load_with_pickle(tmp_path):
    som = MiniSom(7, 7, 4, random_seed=1)
    som.train(README_DATA, 50, random_order=True)
    path = tmp_path / "som.p"
    with open(path, "wb") as outfile:
        pickle.dump(som, outfile)
    with open(path, "rb") as infile:
        loaded = pickle.load(infile)
    np.testing.assert_array_equal(loaded.get_weights(), som.get_weights())
    # The random state travels with it: both continue identically.
    som.train(README_DATA, 30, random_order=True)
    loaded.train(README_DATA, 30, random_order=True)
    np.testing.assert_array_equal(loaded.get_weights(), som.get_weights())


def test_iris_style_pipeline(iris_like):
    """MiniSom's iris example: PCA start, training, then every way of looking at the map."""
    data, target = iris_like
    label_names = np.array(["setosa", "versicolor", "virginica"])[target]
    n_neurons, m_neurons = 9, 9
    som = MiniSom(n_neurons, m_neurons, data.shape[1], sigma=1.5, learning_rate=0.5,
                  neighborhood_function="gaussian", random_seed=0, topology="rectangular")
    som.pca_weights_init(data)
    som.train(data, 1000, verbose=False)

    assert som.distance_map().shape == (9, 9)
    assert som.distance_map().max() == pytest.approx(1.0)
    assert som.distance_map(scaling="mean").shape == (9, 9)
    response = som.activation_response(data)
    assert response.shape == (9, 9) and response.sum() == len(data)
    w = som.winner(data[0])
    assert isinstance(w, tuple) and len(w) == 2
    assert som.activate(data[0]).shape == (9, 9)
    assert som.quantization(data).shape == data.shape

    win_map = som.win_map(data)
    assert sum(len(v) for v in win_map.values()) == len(data)
    assert all(isinstance(k, tuple) for k in win_map)
    indices = som.win_map(data, return_indices=True)
    assert sorted(i for v in indices.values() for i in v) == list(range(len(data)))
    labels_map = som.labels_map(data, label_names)
    assert sum(sum(c.values()) for c in labels_map.values()) == len(data)

    # Classification by the winning neuron's majority label, as in MiniSom's example.
    def classify(som, data):
        winmap = som.labels_map(data, label_names)
        default_class = np.sum(list(winmap.values())).most_common()[0][0]
        result = []
        for d in data:
            win_position = som.winner(d)
            if win_position in winmap:
                result.append(winmap[win_position].most_common()[0][0])
            else:
                result.append(default_class)
        return result

    accuracy = np.mean(np.array(classify(som, data)) == label_names)
    assert accuracy > 0.9
    assert som.quantization_error(data) < 0.5
    assert 0 <= som.topographic_error(data) <= 1


def test_hexagonal_example(iris_like):
    data, _ = iris_like
    som = MiniSom(8, 6, 4, sigma=1.0, topology="hexagonal", random_seed=2,
                  neighborhood_function="gaussian")
    som.train(data, 600, random_order=True)
    xx, yy = som.get_euclidean_coordinates()
    assert xx.shape == (8, 6) and yy.shape == (8, 6)
    wx, wy = som.convert_map_to_euclidean(som.winner(data[0]))
    assert np.isfinite(wx) and np.isfinite(wy)
    assert som.distance_map().shape == (8, 6)
    assert 0 <= som.topographic_error(data) <= 1


@pytest.mark.parametrize("neighbourhood", ["gaussian", "mexican_hat", "bubble", "triangle"])
def test_quality_comparable_to_minisom(iris_like, neighbourhood):
    """Same code with either library: quantization errors within 15 % of each other (the
    bubble and triangle kernels differ on purpose, see the README)."""
    minisom = pytest.importorskip("minisom")
    data, _ = iris_like
    errors = []
    # A large learning rate makes the mexican hat diverge in both libraries.
    learning_rate = 0.05 if neighbourhood == "mexican_hat" else 0.5
    for cls in (MiniSom, minisom.MiniSom):
        som = cls(8, 8, 4, sigma=2.0, learning_rate=learning_rate, random_seed=7,
                  neighborhood_function=neighbourhood)
        som.pca_weights_init(data)
        som.train(data, 2000, random_order=True)
        errors.append(som.quantization_error(data))
        assert np.isfinite(som.get_weights()).all()
        assert som.get_weights().shape == (8, 8, 4)
        assert som.distance_map().shape == (8, 8)
        assert som.activation_response(data).shape == (8, 8)
    ours, theirs = errors
    assert ours == pytest.approx(theirs, rel=0.15), errors


def test_one_by_one_map_has_no_topographic_error():
    som = MiniSom(1, 1, 4)
    with pytest.warns(UserWarning):
        assert np.isnan(som.topographic_error(README_DATA))


def test_warnings_like_minisom():
    with pytest.warns(UserWarning, match="sigma might be too high"):
        MiniSom(2, 2, 3, sigma=10)
    with pytest.warns(UserWarning, match="sigma should be an integer"):
        MiniSom(5, 5, 3, sigma=1.5, neighborhood_function="bubble")
