"""The numeric range (docs/numeric-range.md) through every public entry point: data,
codebooks and coordinates beyond the bound raise somkit.SomkitError naming the value and
the bound; values at the bound give finite results. Regression tests of D1, D4 and D6."""

import struct
import zlib

import numpy as np
import pytest

from somkit import Grid, MiniSom, Schedule, Som, SomkitError, assign

#: somkit's bound for data of dimension 2 (max_magnitude(2) in the Rust library).
BOUND2 = 1.6e18
#: The bound for robot and target coordinates.
COORDINATE_BOUND = 1e100

BIG20 = np.array([[1e20, -1e20], [-1e20, 1e20], [2e20, 2e20], [-2e20, 0], [0, 1e20]],
                 dtype=np.float32)
AT_F32_LIMIT = np.array([[3e38, 3e38], [-3e38, -3e38]], dtype=np.float32)
#: Data in the corners of the box the bound allows: the largest distances it permits.
AT_BOUND = np.array([[BOUND2, BOUND2], [-BOUND2, -BOUND2], [BOUND2, -BOUND2],
                     [-BOUND2, BOUND2]], dtype=np.float32)

BEYOND = pytest.mark.parametrize("data", [BIG20, AT_F32_LIMIT], ids=["1e20", "3e38"])


def a_map():
    return Som(Grid(2, 3, "hexagonal"), np.linspace(-1, 1, 12).reshape(6, 2))


def refused(call, value_text="beyond ±1.6e18"):
    with pytest.raises(SomkitError, match=value_text.replace("+", r"\+")):
        call()


def finite(x):
    a = np.asarray(x, dtype=float)
    assert np.isfinite(a).all(), a
    return x


# ----------------------------------------------------------------------------- Som (D4, D6)


@BEYOND
def test_d4_som_training_refuses_data_beyond_the_bound(data):
    for init in ("pca", "uniform", "samples"):
        refused(lambda: Som.initialised(Grid(2, 2), data, init=init))
    for mode in ("online", "batch"):
        refused(lambda: a_map().train(data, 2, mode=mode))
    refused(lambda: a_map().train_presentations(data, [0, 1, 0]))


def test_d6_data_at_the_f32_limit_is_not_blamed_on_the_learning_rate():
    with pytest.raises(SomkitError) as e:
        a_map().train(AT_F32_LIMIT, 2, learning_rate=Schedule.constant(1e-4))
    assert "learning rate" not in str(e.value)
    assert "the value 3e38 at row 0, column 0 is beyond ±1.6e18" in str(e.value)


@BEYOND
def test_d4_som_measurements_refuse_data_beyond_the_bound(data):
    som = a_map()
    for method in (som.bmus, som.hit_map, som.quality, som.quantization_error,
                   som.topographic_error, som.classify):
        refused(lambda: method(data))
    refused(lambda: som.distortion(data, 1.0))
    refused(lambda: som.vote_labels(data, ["a"] * len(data)))
    refused(lambda: som.bmu(data[0]))
    refused(lambda: som.distances(data[0]))
    refused(lambda: som.bmus(data, allow_missing=True))


def test_d4_codebooks_beyond_the_bound_are_refused():
    refused(lambda: Som(Grid(2, 3), np.full((6, 2), 1e30)),
            "unit 0, component 0 is 1e30, but every weight must be finite and within ±1.6e18")
    som = a_map()
    refused(lambda: setattr(som, "codebook", np.full((6, 2), -1e19)), "within ±1.6e18")
    refused(lambda: Som.initialised(Grid(2, 2), AT_BOUND, init=1e30), "is 1e30")


def test_d4_a_model_file_with_weights_beyond_the_bound_is_refused(tmp_path):
    good = a_map().to_bytes()
    body = bytearray(good[:-4])
    body[-4:] = struct.pack("<f", 1e30)  # the last weight (the map has no label votes)
    bad = bytes(body) + struct.pack("<I", zlib.crc32(bytes(body)))
    refused(lambda: Som.from_bytes(bad), "unit 5, component 1 is 1e30")
    (tmp_path / "bad.som").write_bytes(bad)
    refused(lambda: Som.load(tmp_path / "bad.som"), "unit 5, component 1 is 1e30")


def test_data_at_the_bound_gives_finite_results_everywhere():
    for init in ("pca", "uniform", "samples", BOUND2):
        for mode in ("online", "batch"):
            som = Som.initialised(Grid(3, 3), AT_BOUND, init=init)
            som.train(AT_BOUND, 3, mode=mode)
            finite(som.codebook)
            units, distances = som.bmus(AT_BOUND)
            finite(distances)
            finite(som.u_matrix())
            finite(som.distances(AT_BOUND[0]))
            finite(som.bmu(AT_BOUND[1])[1])
            finite(som.distortion(AT_BOUND, 1.0))
            q = som.quality(AT_BOUND)
            finite([q.quantization_error, q.topographic_error, q.loss])


# -------------------------------------------------------------------------- MiniSom (D4)


@BEYOND
def test_d4_minisom_gives_a_finite_result_or_somkit_error(data):
    """MiniSom's native paths refuse such data; its numpy paths (float64) stay finite."""
    som = MiniSom(3, 2, 2, random_seed=1)
    calls = [lambda: som.train(data, 5), lambda: som.train_batch(data, 5),
             lambda: som.train_random(data, 5), lambda: som.pca_weights_init(data),
             lambda: som.random_weights_init(data), lambda: som.quantization_error(data),
             lambda: som.topographic_error(data), lambda: som.activation_response(data),
             lambda: som.distortion_measure(data), lambda: som.winner(data[0]),
             lambda: som.activate(data[0]), lambda: som.quantization(data),
             som.distance_map]
    for call in calls:
        try:
            result = call()
        except SomkitError as e:
            assert "±1.6e18" in str(e), e  # the data's bound, or the codebook's
            continue
        if result is not None and not isinstance(result, (dict, tuple)):
            finite(result)
        finite(som.get_weights())


def test_minisom_at_the_bound_is_finite():
    som = MiniSom(3, 3, 2, random_seed=1)
    som.pca_weights_init(AT_BOUND)
    som.train(AT_BOUND, 20)
    finite(som.get_weights())
    finite(som.quantization_error(AT_BOUND))
    finite(som.distance_map())
    finite(som.activate(AT_BOUND[0]))


# ------------------------------------------------------------------------- assign (D1)


def points(*rows):
    return np.array(rows, dtype=float)


HUGE = [
    (points([0, 1e155], [1, 1]), points([0.5, 0.5], [0.1, 0.9]), "robot 0 has the coordinate y = 1e155"),
    (points([0, 0], [1, 1]), points([-1e300, 0.5]), "target 0 has the coordinate x = -1e300"),
    (points([1.7e308, 0], [0, 0]), points([0, 1]), "robot 0 has the coordinate x = 1.7e308"),
]


@pytest.mark.parametrize("robots,targets,text", HUGE)
def test_d1_exact_huge_coordinates(robots, targets, text):
    for call in (lambda: assign.exact(robots, targets),
                 lambda: assign.exact(robots, targets, demands=[1] * len(targets)),
                 lambda: assign.som(robots, targets, max_epochs=20),
                 lambda: assign.random(robots, targets),
                 lambda: assign.enumerate(robots, targets)):
        with pytest.raises(SomkitError, match=text + ", beyond ±1e100"):
            call()


def test_d1_coordinates_at_the_bound_give_finite_costs():
    b = COORDINATE_BOUND
    robots = points([-b, -b], [b, b], [-b, b], [b, -b])
    targets = points([b, b], [-b, -b], [0, b])
    finite(assign.exact(robots, targets).cost)
    finite(assign.som(robots, targets, max_epochs=50).cost)
    finite(assign.random(robots, targets).cost)
    e = assign.enumerate(robots, targets)
    finite([e.min, e.max, e.mean, e.std_dev])
