"""numpy dtype and shape problems, and library errors, raise clear exceptions."""

import numpy as np
import pytest

import somkit
from somkit import Grid, MiniSom, Schedule, Som, SomkitError


@pytest.fixture
def som():
    return Som(Grid(3, 4), np.zeros((12, 3), dtype=np.float32))


def test_somkit_error_is_a_value_error():
    assert issubclass(SomkitError, ValueError)


@pytest.mark.parametrize("bad,kind", [
    (np.zeros((5, 3), dtype=np.complex64), TypeError),
    (np.array([["a", "b", "c"]]), TypeError),
    (np.array([[object(), 1, 2]], dtype=object), TypeError),
    (np.zeros((5, 3), dtype=bool), TypeError),
    (np.zeros(3, dtype=np.float32), ValueError),
    (np.zeros((2, 3, 1), dtype=np.float32), ValueError),
    ([[1.0, 2.0], [3.0]], ValueError),
])
def test_bad_data(som, bad, kind):
    with pytest.raises(kind) as e:
        som.bmus(bad)
    assert "data" in str(e.value)


def test_messages_name_the_problem(som):
    with pytest.raises(ValueError, match=r"2-D array \(samples × features\), got shape \(3,\)"):
        som.quantization_error(np.zeros(3))
    with pytest.raises(TypeError, match="complex"):
        som.hit_map(np.zeros((2, 3), dtype=complex))
    with pytest.raises(SomkitError, match="dimension mismatch: data has dimension 2, expected 3"):
        som.bmus(np.zeros((4, 2), dtype=np.float32))
    x = np.zeros((4, 3), dtype=np.float32)
    x[2, 1] = np.nan
    with pytest.raises(SomkitError, match="row 2, column 1"):
        som.train(x, 1)
    x[2, 1] = np.inf
    with pytest.raises(SomkitError, match="infinite value at row 2, column 1"):
        som.quality(x)
    with pytest.raises(SomkitError, match="empty"):
        som.bmus(np.zeros((0, 3), dtype=np.float32))


def test_codebook_shape(som):
    with pytest.raises(ValueError, match="codebook has 5 rows but the grid has 12 units"):
        Som(Grid(3, 4), np.zeros((5, 3)))
    with pytest.raises(ValueError, match=r"shape \(12, 3\)"):
        som.codebook = np.zeros((12, 4))
    with pytest.raises(SomkitError, match="finite"):
        som.codebook = np.full((12, 3), np.nan)


def test_parameters(som):
    x = np.random.default_rng(0).random((20, 3))
    with pytest.raises(ValueError, match="unknown neighbourhood 'gauss'"):
        som.train(x, 1, neighbourhood="gauss")
    with pytest.raises(ValueError, match="unknown training mode"):
        som.train(x, 1, mode="mini-batch")
    with pytest.raises(SomkitError, match="epochs"):
        som.train(x, 0)
    with pytest.raises(SomkitError, match="learning rate"):
        som.train(x, 1, learning_rate=Schedule.constant(-1.0))
    with pytest.raises(TypeError, match="somkit.Schedule or a number"):
        som.train(x, 1, radius="big")
    with pytest.raises(SomkitError, match="time unit"):
        som.train(x, 1, mode="batch", time_unit="iteration")
    with pytest.raises(TypeError, match="integers"):
        som.train_presentations(x, np.array([0.5, 1.5]))
    with pytest.raises(ValueError, match="negative"):
        som.train_presentations(x, [0, -1])
    with pytest.raises(SomkitError, match="presentation index"):
        som.train_presentations(x, [0, 20])
    with pytest.raises(SomkitError, match="cut-off"):
        som.train(x, 1, cutoff=0.0)
    with pytest.raises(IndexError):
        som.weights(12)
    with pytest.raises(SomkitError, match="no unit of the map carries a label"):
        som.classify(x)
    with pytest.raises(SomkitError, match="labels for"):
        som.vote_labels(x, ["a"])


def test_grids():
    with pytest.raises(SomkitError, match="even number of rows"):
        Grid(5, 4, "hexagonal", toroidal=True)
    with pytest.raises(SomkitError, match="invalid"):
        Grid(0, 4)
    with pytest.raises(ValueError, match="unknown topology"):
        Grid(3, 3, "triangular")
    with pytest.raises(IndexError):
        Grid(3, 3).index(3, 0)


def test_model_files(tmp_path):
    som = Som(Grid(2, 2), np.ones((4, 2)))
    data = bytearray(som.to_bytes())
    data[25] ^= 1
    with pytest.raises(SomkitError, match="checksum"):
        Som.from_bytes(bytes(data))
    with pytest.raises(SomkitError, match="magic"):
        Som.from_bytes(b"not a model")
    with pytest.raises(SomkitError):
        Som.load(tmp_path / "missing.som")


def test_minisom_errors():
    with pytest.raises(ValueError, match="not supported only hexagonal and rectangular"):
        MiniSom(3, 3, 2, topology="triangular")
    with pytest.raises(ValueError, match="not supported. Functions available"):
        MiniSom(3, 3, 2, neighborhood_function="cauchy")
    with pytest.raises(ValueError, match="not supported. Functions available"):
        MiniSom(3, 3, 2, decay_function="fast")
    with pytest.raises(ValueError, match="Distances available"):
        MiniSom(3, 3, 2, activation_distance="hamming")
    som = MiniSom(3, 3, 2)
    with pytest.raises(ValueError, match="Received 3 features, expected 2."):
        som.train([[1.0, 2.0, 3.0]], 10)
    with pytest.raises(ValueError, match="num_iteration must be > 1"):
        som.train([[1.0, 2.0]], 0)
    with pytest.raises(ValueError, match="same length"):
        som.labels_map([[1.0, 2.0]], ["a", "b"])
    with pytest.raises(ValueError, match="scaling"):
        som.distance_map(scaling="max")
    with pytest.raises(ValueError, match="out of boundaries"):
        som.train([[1.0, 2.0]], 5, fixed_points={0: (3, 0)})
    with pytest.raises(TypeError):
        som.train(np.array([[1 + 1j, 2]]), 5)


def test_assign_shapes():
    with pytest.raises(ValueError, match=r"robots must have 2 columns"):
        somkit.assign.exact(np.zeros((3, 3)), np.zeros((2, 2)))
    with pytest.raises(ValueError, match=r"targets must be a 2-D array"):
        somkit.assign.exact(np.zeros((3, 2)), np.zeros(2))
    with pytest.raises(SomkitError, match="cannot cover"):
        somkit.assign.exact(np.zeros((1, 2)), np.zeros((2, 2)))
    with pytest.raises(SomkitError, match="non-finite"):
        somkit.assign.som([[0.0, np.nan]], [[1.0, 1.0]])
