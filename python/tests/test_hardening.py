"""Regression tests for the defects of the adversarial pass over the Python package, each
named after its defect: no Rust panic reaches Python (D1), NaN samples are refused
consistently (D5), and messages say what is wrong (D20)."""

import pickle

import numpy as np
import pytest

import somkit
from somkit import Grid, MiniSom, Schedule, Som, SomkitError, assign
from somkit import _native

# ------------------------------------------------------------------------------- D1

#: What an entry point may raise for a bad or extreme input: a typed, catchable error.
TYPED = (SomkitError, ValueError, TypeError, IndexError, OverflowError, MemoryError)

BIG = 1e300  # a coordinate whose squared distances overflow float64
F32_MAX = float(np.finfo(np.float32).max)


def never_panics(call):
    """Runs ``call``: it must return or raise a typed error, never pyo3's PanicException
    (a BaseException that ``except Exception`` does not catch)."""
    try:
        return call()
    except TYPED as e:
        return e


def test_d1_a_panic_arrives_as_somkit_error(capfd):
    for in_worker in (False, True):
        with pytest.raises(SomkitError, match="internal error in somkit's native core.*a panic"):
            _native._panic(in_worker)
    assert capfd.readouterr().err == ""  # the panic hook keeps the text, nothing is printed


def points(*rows):
    return np.array(rows, dtype=float)


EXTREME_POINTS = [
    (points([0, BIG], [1, 1]), points([0.5, 0.5], [0.1, 0.9])),
    (points([0, 1e155], [1, 1]), points([0.5, 0.5], [0.1, 0.9])),
    (points([-BIG, BIG], [BIG, -BIG], [0, 0]), points([BIG, BIG], [-BIG, -BIG])),
    (points([1.7e308, 0], [0, 0]), points([-1.7e308, 0], [0, 1])),
    (np.zeros((0, 2)), np.zeros((0, 2))),
    (np.zeros((3, 2)), np.zeros((0, 2))),
]


@pytest.mark.parametrize("robots,targets", EXTREME_POINTS)
def test_d1_assign_exact_never_panics(robots, targets):
    never_panics(lambda: assign.exact(robots, targets))
    never_panics(lambda: assign.exact(robots, targets, demands=[1] * len(targets)))


@pytest.mark.parametrize("robots,targets", EXTREME_POINTS)
def test_d1_assign_som_never_panics(robots, targets):
    never_panics(lambda: assign.som(robots, targets, max_epochs=20))


@pytest.mark.parametrize("robots,targets", EXTREME_POINTS)
def test_d1_assign_random_never_panics(robots, targets):
    never_panics(lambda: assign.random(robots, targets))


@pytest.mark.parametrize("robots,targets", EXTREME_POINTS)
def test_d1_assign_enumerate_never_panics(robots, targets):
    never_panics(lambda: assign.enumerate(robots, targets))


def test_d1_arrangement_count_never_panics():
    for k, m in [(0, 0), (10**6, 10**5), (2**62, 2**61), (5, 7)]:
        never_panics(lambda: assign.arrangement_count(k, m))


@pytest.mark.parametrize("costs", [
    np.full((3, 3), 1.7e308), np.array([[1.7e308, -1.7e308], [-1.7e308, 1.7e308]]),
    np.array([[1e-320, 5e-324], [0.0, 1e-310]]), np.zeros((0, 5)), np.zeros((1, 0)),
    np.full((2, 2), np.inf), np.array([[1e39, np.inf], [np.inf, -1e39]]),
])
def test_d1_linear_sum_assignment_never_panics(costs):
    for maximize in (False, True):
        never_panics(lambda: assign.linear_sum_assignment(costs, maximize=maximize))


EXTREME_DATA = [
    np.array([[F32_MAX, -F32_MAX], [-F32_MAX, F32_MAX]], dtype=np.float32),
    np.array([[1e20, -1e20], [-1e20, 1e20], [2e20, 2e20]], dtype=np.float32),
    np.array([[1e39, 0.0], [0.0, 1.0]]),            # float64 beyond float32
    np.array([[1e-45, 0.0], [0.0, 1e-40]], dtype=np.float32),  # subnormal
    np.zeros((0, 2), dtype=np.float32),
]


def some_map():
    return Som(Grid(2, 3, "hexagonal"), np.linspace(-1, 1, 12).reshape(6, 2))


@pytest.mark.parametrize("data", EXTREME_DATA)
def test_d1_som_training_and_initialisation_never_panic(data):
    for init in ("pca", "uniform", "samples", 1e38):
        never_panics(lambda: Som.initialised(Grid(2, 3), data, init=init))
    for mode in ("online", "batch"):
        never_panics(lambda: some_map().train(data, 2, mode=mode))
    never_panics(lambda: some_map().train_presentations(data, [0, 1, 0]))


@pytest.mark.parametrize("data", EXTREME_DATA)
def test_d1_som_measurements_never_panic(data):
    som = some_map()
    for method in (som.bmus, som.hit_map, som.quality, som.quantization_error,
                   som.topographic_error, som.classify):
        never_panics(lambda: method(data))
    never_panics(lambda: som.distortion(data, 1e300))
    never_panics(lambda: som.vote_labels(data, ["a"] * len(data)))
    if len(data):
        never_panics(lambda: som.bmu(data[0]))
        never_panics(lambda: som.distances(data[0]))


@pytest.mark.parametrize("codebook", [np.full((6, 2), F32_MAX), np.full((6, 2), 1e39),
                                      np.zeros((6, 0)), np.zeros((0, 2))])
def test_d1_som_construction_and_maps_never_panic(codebook):
    made = never_panics(lambda: Som(Grid(2, 3), codebook))
    if isinstance(made, Som):
        for call in (made.u_matrix, made.to_bytes, lambda: made.component_plane(2**63),
                     lambda: made.weights(2**63), lambda: pickle.loads(pickle.dumps(made))):
            never_panics(call)
    som = some_map()
    never_panics(lambda: setattr(som, "codebook", codebook))


def test_d1_model_bytes_and_files_never_panic(tmp_path):
    good = some_map().to_bytes()
    for damaged in (b"", good[:10], good[:-1], good + b"x", bytes(len(good)),
                    good[:16] + b"\xff" * (len(good) - 16)):
        never_panics(lambda: Som.from_bytes(damaged))
    never_panics(lambda: Som.load(tmp_path))  # a folder
    never_panics(lambda: some_map().save(tmp_path / "missing" / "x.som"))


def test_d1_grids_and_schedules_never_panic():
    for rows, cols in [(0, 0), (2**40, 2**40), (2**63, 2), (1, 2**62)]:
        never_panics(lambda: Grid(rows, cols))
        never_panics(lambda: Grid(rows, cols, "hexagonal", toroidal=True))
    g = Grid(1, 2**62)
    for call in (lambda: g.distance(0, 2**62 - 1), lambda: g.neighbours(2**62 - 1),
                 g.diameter, lambda: g.position(2**62 - 1)):
        never_panics(call)
    for s in (Schedule.exponential(1e300, 1e-300), Schedule.inverse(BIG, 1e-300),
              Schedule.linear(-BIG, BIG)):
        never_panics(lambda: s.value(2**63 - 1, 2**63 - 1))
    never_panics(lambda: some_map().train(np.zeros((3, 2)), 2,
                                          radius=Schedule.exponential(1e300, 1e-300)))


@pytest.mark.parametrize("data", EXTREME_DATA)
def test_d1_minisom_never_panics(data):
    som = MiniSom(3, 2, 2, random_seed=1)
    for call in (lambda: som.train(data, 5), lambda: som.train_batch_offline(data, 2),
                 lambda: som.pca_weights_init(data), lambda: som.random_weights_init(data),
                 lambda: som.quantization_error(data), lambda: som.topographic_error(data),
                 lambda: som.activation_response(data), lambda: som.win_map(data),
                 som.distance_map):
        never_panics(call)
    if len(data):
        never_panics(lambda: som.winner(data[0]))
        never_panics(lambda: som.activate(data[0]))


# ------------------------------------------------------------------------------- D5


def test_d5_distances_nan_input():
    x = np.random.default_rng(0).random((50, 4)).astype(np.float32)
    som = Som.initialised(Grid(2, 2), x)
    sample = np.array([np.nan, 0.2, 0.3, 0.4], dtype=np.float32)
    for bad in (sample, np.full(4, np.nan, dtype=np.float32)):
        with pytest.raises(SomkitError, match="missing value \\(NaN\\) at component 0"):
            som.distances(bad)
        with pytest.raises(SomkitError, match="missing value \\(NaN\\) at component 0"):
            som.bmu(bad)  # bmu and distances agree: both refuse, as bmus does
        with pytest.raises(SomkitError, match="row 0, column 0"):
            som.bmus(bad[None, :])
    unit, distance = som.bmu(sample, allow_missing=True)
    units, distances = som.bmus(sample[None, :], allow_missing=True)
    assert (unit, distance) == (units[0], distances[0])
    with pytest.raises(SomkitError, match="infinite value at component 2"):
        som.distances(np.array([0, 0, np.inf, 0], dtype=np.float32))


def test_d5_minisom_activate_nan_input_is_nan_like_minisom():
    som = MiniSom(3, 3, 4, random_seed=0)
    activation = som.activate(np.array([np.nan, 0.2, 0.3, 0.4]))
    assert activation.shape == (3, 3) and np.isnan(activation).all()
    with pytest.raises(SomkitError, match="NaN"):
        som.winner(np.array([np.nan, 0.2, 0.3, 0.4]))


# ------------------------------------------------------------------------------- D20


def test_d20e_messages_show_no_debug_text():
    x = np.random.default_rng(0).random((20, 2))
    with pytest.raises(SomkitError) as e:
        some_map().train(x, 2, radius=Schedule.inverse(0.0, 5.0))
    assert "radius (sigma) = inverse from 0 with tau 5" in str(e.value)
    assert "{" not in str(e.value)
    with pytest.raises(SomkitError, match="learning rate = linear from -1 to 0"):
        some_map().train(x, 2, learning_rate=Schedule.linear(-1.0, 0.0))
    with pytest.raises(ValueError, match="unknown scaling 'box'"):
        assign.som(np.zeros((2, 2)), np.ones((1, 2)), scaling="box")


def test_d20f_minisom_with_no_input_is_refused_clearly():
    for args in [(3, 3, 0), (0, 3, 2), (3, -1, 2), (2.5, 3, 2)]:
        with pytest.raises(ValueError, match="must be a whole number >= 1"):
            MiniSom(*args)


def test_d20g_som_preset_names_match_the_command_line():
    robots, targets = np.random.default_rng(3).random((5, 2)), np.random.default_rng(4).random((4, 2))
    paper = assign.som(robots, targets, preset="paper", seed=2)
    default = assign.som(robots, targets, seed=2)
    assert paper.cost == default.cost and (paper.assignment == default.assignment).all()
    assign.som(robots, targets, preset="report")
    with pytest.raises(ValueError, match="expected 'paper' .* or 'report'"):
        assign.som(robots, targets, preset="fast")


def test_d20h_demands_must_be_whole_numbers():
    robots, targets = np.random.default_rng(5).random((4, 2)), np.random.default_rng(6).random((2, 2))
    for bad, kind, text in [([1.5, 1], ValueError, "demands\\[0\\] = 1.5 is not a whole"),
                            ([1, -1], ValueError, "demands\\[1\\] = -1 is negative"),
                            ([True, 1], TypeError, "bool"), (["2", 1], TypeError, "not a number")]:
        with pytest.raises(kind, match=text):
            assign.exact(robots, targets, demands=bad)
        with pytest.raises(kind, match=text):
            assign.som(robots, targets, demands=bad)
    two = assign.exact(robots, targets, demands=[2.0, np.int64(1)])
    assert np.bincount(two.assignment, minlength=2)[0] >= 2


def test_d20i_start_epoch_after_stop_epoch_is_refused():
    x = np.random.default_rng(0).random((20, 2))
    with pytest.raises(ValueError, match="start_epoch 4 is after stop_epoch 2"):
        some_map().train(x, 5, start_epoch=4, stop_epoch=2)
    with pytest.raises(ValueError, match="start_epoch 7 is after stop_epoch 5"):
        some_map().train(x, 5, start_epoch=7)
    report = some_map().train(x, 5, start_epoch=3, stop_epoch=3)
    assert report.epochs_run == 0


def test_d20m_float64_beyond_float32_is_named():
    som = some_map()
    x = np.array([[0.5, 0.5], [0.25, 1e39]])
    for call in (lambda: som.bmus(x), lambda: som.train(x, 1), lambda: som.bmu(x[1]),
                 lambda: MiniSom(2, 2, 2).train(x, 3),
                 lambda: MiniSom(2, 2, 2).quantization_error(x)):
        with pytest.raises(SomkitError, match=r"1e\+?39 at (row 1, column 1|component 1) is "
                                              r"not a finite float32 \(beyond ±3.4e38"):
            call()
    # A genuine infinity keeps its own message.
    with pytest.raises(SomkitError, match="infinite value at row 1, column 1"):
        som.bmus(np.array([[0.5, 0.5], [0.25, np.inf]]))
