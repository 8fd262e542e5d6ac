"""A drop-in replacement for ``minisom.MiniSom`` (version 2.3.6) on somkit's native core.

``from somkit import MiniSom`` instead of ``from minisom import MiniSom``: the constructor
and the methods take the same arguments with the same defaults and return the same shapes.
Everything random (the initial weights, ``random_weights_init``, the presentation order of
``train(random_order=True)``) is drawn from ``numpy.random.RandomState(random_seed)``
exactly as MiniSom draws it, so with the gaussian or mexican-hat neighbourhood the same
seed gives the same map as MiniSom, up to float32 rounding.

Differences, all deliberate:

* The weights are float32 (MiniSom computes in float64). ``get_weights()`` returns a
  read-only array; assign a new array (``som._weights = w``) to change them.
* ``activation_distance='chebyshev'`` is max |x − w| (MiniSom forgets the absolute value);
  ``'cosine'`` is 1 − x·w/(‖x‖‖w‖), without MiniSom's 1e-8 in the denominator.
* ``neighborhood_function='bubble'`` is 1 where the grid distance d ≤ σ (a disc;
  MiniSom uses a strict square window |dx| < σ and |dy| < σ); ``'triangle'`` is
  max(0, 1 − d/σ) (MiniSom multiplies two unnormalised 1-D triangles, (σ − |dx|)·(σ − |dy|),
  whose peak σ² scales the learning rate). Both use the true grid distance on hexagonal
  maps, where MiniSom uses the array indices.
* Hexagonal maps: neighbours are the 6 units at distance 1 for every map size, in
  ``distance_map`` as in training (MiniSom's ``distance_map`` assumes one row parity and
  is wrong when ``y`` is even).
* ``train(..., fixed_points=...)``, callable decay functions and callable distances are
  not supported (``NotImplementedError`` / ``TypeError``); ``verbose=True`` prints the
  final quantization error but no progress bar.
"""

from __future__ import annotations

from collections import Counter, defaultdict
from warnings import warn

import numpy as np

from ._native import Grid, Schedule, Som

__all__ = ["MiniSom"]

_LR_DECAYS = ("inverse_decay_to_zero", "linear_decay_to_zero", "asymptotic_decay")
_SIGMA_DECAYS = ("inverse_decay_to_one", "linear_decay_to_one", "asymptotic_decay")
_NEIGHBOURHOODS = ("gaussian", "mexican_hat", "bubble", "triangle")
_DISTANCES = ("euclidean", "cosine", "manhattan", "chebyshev")


def _build_iteration_indexes(data_len, num_iterations, random_generator=None,
                             use_epochs=False):
    """MiniSom's sample order: ``arange(num_iterations) % data_len`` (shuffled by the
    generator when given) or, with ``use_epochs``, one shuffled ``arange(data_len)``
    repeated ``num_iterations`` times."""
    if use_epochs:
        per_epoch = np.arange(data_len)
        if random_generator is not None:
            random_generator.shuffle(per_epoch)
        return np.tile(per_epoch, num_iterations)
    iterations = np.arange(num_iterations) % data_len
    if random_generator is not None:
        random_generator.shuffle(iterations)
    return iterations


def _learning_rate_schedule(name, learning_rate, max_iter):
    """MiniSom's learning-rate decay over ``max_iter`` steps as a somkit schedule."""
    if name == "asymptotic_decay":
        return Schedule.inverse(learning_rate, max_iter / 2)
    if name == "inverse_decay_to_zero":
        return Schedule.inverse(learning_rate, max_iter / 100)
    return Schedule.linear(learning_rate, 0.0)


def _sigma_schedule(name, sigma, max_iter):
    """MiniSom's σ decay over ``max_iter`` steps as a somkit schedule."""
    if name == "asymptotic_decay":
        return Schedule.inverse(sigma, max_iter / 2)
    if name == "linear_decay_to_one":
        return Schedule.linear(sigma, 1.0)
    # inverse_decay_to_one: σ / (1 + t·(σ − 1)/T)
    if sigma == 1:
        return Schedule.constant(1.0)
    if sigma < 1:
        raise ValueError("inverse_decay_to_one needs sigma >= 1 (with sigma < 1 it grows "
                         "without bound); use linear_decay_to_one")
    return Schedule.inverse(sigma, max_iter / (sigma - 1))


class MiniSom:
    """A self-organizing map with MiniSom 2.3.6's interface, trained by somkit.

    Parameters are MiniSom's: ``x`` × ``y`` units with inputs of length ``input_len``;
    ``sigma`` and ``learning_rate`` are the initial radius and learning rate, decayed by
    ``sigma_decay_function`` and ``decay_function`` ('asymptotic_decay' by default:
    a / (1 + t / (T/2))); ``neighborhood_function`` is 'gaussian', 'mexican_hat',
    'bubble' or 'triangle'; ``topology`` 'rectangular' or 'hexagonal';
    ``activation_distance`` 'euclidean', 'cosine', 'manhattan' or 'chebyshev'.
    See the module documentation for the few deliberate differences.
    """

    Y_HEX_CONV_FACTOR = (3.0 / 2.0) / np.sqrt(3)

    def __init__(self, x, y, input_len, sigma=1, learning_rate=0.5,
                 decay_function="asymptotic_decay",
                 neighborhood_function="gaussian", topology="rectangular",
                 activation_distance="euclidean", random_seed=None,
                 sigma_decay_function="asymptotic_decay"):
        if sigma > np.sqrt(x * x + y * y):
            warn("Warning: sigma might be too high for the dimension of the map.")
        self._random_generator = np.random.RandomState(random_seed)
        self._learning_rate = learning_rate
        self._sigma = sigma
        self._input_len = input_len
        # MiniSom's random initialisation, drawn first from the same generator.
        weights = self._random_generator.rand(x, y, input_len) * 2 - 1
        weights /= np.linalg.norm(weights, axis=-1, keepdims=True)

        self._activation_map = np.zeros((x, y))
        self._neigx = np.arange(x)
        self._neigy = np.arange(y)

        if topology not in ("hexagonal", "rectangular"):
            msg = "%s not supported only hexagonal and rectangular available"
            raise ValueError(msg % topology)
        self.topology = topology
        self._xx, self._yy = np.meshgrid(self._neigx, self._neigy)
        self._xx = self._xx.astype(float)
        self._yy = self._yy.astype(float)
        if topology == "hexagonal":
            self._xx[::-2] -= 0.5
            self._yy *= self.Y_HEX_CONV_FACTOR

        if callable(decay_function):
            raise TypeError("somkit.MiniSom does not support callable decay functions; "
                            "use one of: " + ", ".join(_LR_DECAYS))
        if decay_function not in _LR_DECAYS:
            msg = "%s not supported. Functions available: %s"
            raise ValueError(msg % (decay_function, ", ".join(_LR_DECAYS)))
        self._decay_function = decay_function

        if sigma_decay_function not in _SIGMA_DECAYS:
            msg = "%s not supported. Functions available: %s"
            raise ValueError(msg % (sigma_decay_function, ", ".join(_SIGMA_DECAYS)))
        self._sigma_decay_function = sigma_decay_function

        if neighborhood_function not in _NEIGHBOURHOODS:
            msg = "%s not supported. Functions available: %s"
            raise ValueError(msg % (neighborhood_function, ", ".join(_NEIGHBOURHOODS)))
        if neighborhood_function in ("triangle", "bubble") and (
                divmod(sigma, 1)[1] != 0 or sigma < 1):
            warn("sigma should be an integer >=1 when triangle or bubble"
                 "are used as neighborhood function")
        self._neighborhood_function = neighborhood_function

        if callable(activation_distance):
            raise TypeError("somkit.MiniSom does not support callable distances; use one "
                            "of: " + ", ".join(_DISTANCES))
        if activation_distance not in _DISTANCES:
            msg = "%s not supported. Distances available: %s"
            raise ValueError(msg % (activation_distance, ", ".join(_DISTANCES)))
        self._activation_distance = activation_distance

        self._grid, self._to_unit = self._layout(x, y, topology)
        self._from_unit = np.empty(x * y, dtype=np.int64)
        self._from_unit[self._to_unit.ravel()] = np.arange(x * y)
        self._neighbour_counts = self._grid.neighbour_counts()
        self._native = Som(self._grid, self._to_native(weights),
                           distance=activation_distance)
        self._weights_cache = None
        self._euclidean_cache = None

    # ------------------------------------------------------------------ layout

    @staticmethod
    def _layout(x, y, topology):
        """The native grid and, for every MiniSom position (i, j), its native unit.

        Rectangular maps are an ``x × y`` grid, unit ``i·y + j``. MiniSom's hexagonal
        lattice has its offset rows along ``j`` (rows √3/2 apart, every other one shifted
        by one half along ``i``), so the native grid has ``y`` rows of ``x`` units; when
        ``y`` is even MiniSom shifts the odd rows left, the mirror image of the native
        lattice, so ``i`` is read backwards there.
        """
        if topology == "rectangular":
            return Grid(x, y), np.arange(x * y, dtype=np.int64).reshape(x, y)
        i = np.arange(x, dtype=np.int64)[:, None]
        j = np.arange(y, dtype=np.int64)[None, :]
        col = i if y % 2 == 1 else (x - 1 - i)
        return Grid(y, x, "hexagonal"), j * x + col

    @property
    def _shape(self):
        return self._to_unit.shape

    def _is_identity_layout(self):
        return self.topology == "rectangular"

    def _to_native(self, weights):
        """MiniSom-shaped ``x × y × input_len`` weights as a ``units × input_len`` codebook."""
        w = np.asarray(weights, dtype=np.float32)
        if w.shape != self._shape + (self._input_len,):
            raise ValueError("weights must have shape %s, got %s"
                             % (self._shape + (self._input_len,), w.shape))
        flat = w.reshape(-1, self._input_len)
        if self._is_identity_layout():
            return np.ascontiguousarray(flat)
        cb = np.empty_like(flat)
        cb[self._to_unit.ravel()] = flat
        return cb

    def _per_position(self, per_unit):
        """A per-unit array laid out as MiniSom's ``x × y (× …)``."""
        if self._is_identity_layout():
            return per_unit.reshape(self._shape + per_unit.shape[1:])
        return per_unit[self._to_unit]

    def _coords(self, units):
        """MiniSom positions (i, j) of native units, as a list of tuples of ints."""
        flat = self._from_unit[np.asarray(units)]
        i, j = np.divmod(flat, self._shape[1])
        return list(zip(i.tolist(), j.tolist()))

    def _changed(self):
        self._weights_cache = None
        self._euclidean_cache = None

    def _set_weights(self, weights):
        self._native.codebook = self._to_native(weights)
        self._changed()

    def _euclidean(self):
        """The map measuring euclidean distances (MiniSom's quantization, quantization and
        topographic errors and distance map always use the euclidean distance)."""
        if self._activation_distance == "euclidean":
            return self._native
        if self._euclidean_cache is None:
            m = self._native.copy()
            m.distance = "euclidean"
            self._euclidean_cache = m
        return self._euclidean_cache

    def _learning_rate_schedule(self, max_iter):
        return _learning_rate_schedule(self._decay_function, self._learning_rate, max_iter)

    def _sigma_schedule(self, max_iter):
        return _sigma_schedule(self._sigma_decay_function, self._sigma, max_iter)

    # ------------------------------------------------------------------ weights

    def get_weights(self):
        """The weights, an ``x × y × input_len`` float32 array (read-only)."""
        if self._weights_cache is None:
            w = self._per_position(self._native.codebook)
            w.setflags(write=False)
            self._weights_cache = w
        return self._weights_cache

    @property
    def _weights(self):
        return self.get_weights()

    @_weights.setter
    def _weights(self, weights):
        self._set_weights(weights)

    def get_euclidean_coordinates(self):
        """The positions of the neurons in the plane, as two ``x × y`` meshgrids xx, yy."""
        return self._xx.T, self._yy.T

    def convert_map_to_euclidean(self, xy):
        """The plane coordinates of the map position ``xy``."""
        return self._xx.T[xy], self._yy.T[xy]

    # ------------------------------------------------------------------ checks

    def _check_iteration_number(self, num_iteration):
        if num_iteration < 1:
            raise ValueError("num_iteration must be > 1")

    def _check_input_len(self, data):
        """Checks that the data in input is of the correct shape."""
        data_len = len(data[0])
        if self._input_len != data_len:
            msg = "Received %d features, expected %d." % (data_len, self._input_len)
            raise ValueError(msg)

    # ------------------------------------------------------------------ using the map

    def activate(self, x):
        """The distance of ``x`` to every neuron, an ``x × y`` array."""
        self._activation_map = self._per_position(self._native.distances(x))
        return self._activation_map

    def winner(self, x):
        """The position (i, j) of the neuron nearest to ``x``."""
        unit, _ = self._native.bmu(x)
        return self._coords([unit])[0]

    def quantization(self, data):
        """The weights of every sample's winning neuron (euclidean), ``N × input_len``."""
        self._check_input_len(data)
        units, _ = self._euclidean().bmus(data)
        return self._native.codebook[units]

    def quantization_error(self, data):
        """Mean distance between each sample and its best-matching neuron."""
        self._check_input_len(data)
        return self._euclidean().quantization_error(data)

    def topographic_error(self, data):
        """Share of samples whose best and second-best neurons are not adjacent
        (8 neighbours on rectangular maps, the 6 at distance 1 on hexagonal ones)."""
        self._check_input_len(data)
        if self._grid.units == 1:
            warn("The topographic error is not defined for a 1-by-1 map.")
            return np.nan
        return self._euclidean().topographic_error(data)

    def distance_map(self, scaling="sum"):
        """Each neuron's summed (``scaling='sum'``) or mean (``'mean'``) euclidean distance
        to its neighbours, normalised by the largest; an ``x × y`` array."""
        if scaling not in ("sum", "mean"):
            raise ValueError(f'scaling should be either "sum" or "mean" ("{scaling}" not '
                             'valid)')
        um = self._euclidean().u_matrix()
        if scaling == "sum":
            um = um * self._neighbour_counts
        um = self._per_position(um)
        return um / um.max()

    def activation_response(self, data):
        """How many times each neuron wins, an ``x × y`` float array."""
        self._check_input_len(data)
        return self._per_position(self._native.hit_map(data).astype(float))

    def win_map(self, data, return_indices=False):
        """A dict mapping each winning position (i, j) to the list of samples it won
        (their indices with ``return_indices=True``)."""
        self._check_input_len(data)
        units, _ = self._native.bmus(data)
        winmap = defaultdict(list)
        for i, (x, position) in enumerate(zip(data, self._coords(units))):
            winmap[position].append(i if return_indices else x)
        return winmap

    def labels_map(self, data, labels):
        """A dict mapping each winning position (i, j) to a Counter of the labels of the
        samples it won."""
        self._check_input_len(data)
        if not len(data) == len(labels):
            raise ValueError("data and labels must have the same length.")
        units, _ = self._native.bmus(data)
        winmap = defaultdict(list)
        for label, position in zip(labels, self._coords(units)):
            winmap[position].append(label)
        for position in winmap:
            winmap[position] = Counter(winmap[position])
        return winmap

    # ------------------------------------------------------------------ initialisation

    def random_weights_init(self, data):
        """Sets every neuron to a randomly picked sample (MiniSom's draws)."""
        self._check_input_len(data)
        weights = np.array(self.get_weights(), dtype=float)
        for position in np.ndindex(*self._shape):
            rand_i = self._random_generator.randint(len(data))
            weights[position] = data[rand_i]
        self._set_weights(weights)

    def pca_weights_init(self, data):
        """Spans the weights over the first two principal components of the data,
        centred at its mean (MiniSom's linear initialisation)."""
        if self._input_len == 1:
            raise ValueError("The data needs at least 2 features for pca initialization")
        self._check_input_len(data)
        if len(self._neigx) == 1 or len(self._neigy) == 1:
            warn("PCA initialization inappropriate:"
                 "One of the dimensions of the map is 1.")
        cov_mat = np.cov(data, rowvar=False)
        eigvals, eigvecs = np.linalg.eigh(cov_mat)
        order = np.argsort(eigvals)[::-1]
        pc1 = eigvecs[:, order[0]]
        pc2 = eigvecs[:, order[1]]
        data_mean = np.mean(data, axis=0)
        weights = np.empty(self._shape + (self._input_len,))
        for i, c1 in enumerate(np.linspace(-1, 1, len(self._neigx))):
            for j, c2 in enumerate(np.linspace(-1, 1, len(self._neigy))):
                weights[i, j] = data_mean + c1 * pc1 + c2 * pc2
        self._set_weights(weights)

    # ------------------------------------------------------------------ training

    def train(self, data, num_iteration, random_order=False, verbose=False,
              use_epochs=False, fixed_points=None):
        """Online training: ``num_iteration`` updates (``num_iteration`` epochs of
        ``len(data)`` updates with ``use_epochs``), samples in order or, with
        ``random_order``, in MiniSom's seeded random order."""
        self._check_iteration_number(num_iteration)
        self._check_input_len(data)
        if fixed_points:
            raise NotImplementedError("somkit.MiniSom does not support fixed_points")
        generator = self._random_generator if random_order else None
        iterations = _build_iteration_indexes(len(data), num_iteration, generator,
                                              use_epochs)
        self._native.train_presentations(
            data, iterations,
            learning_rate=self._learning_rate_schedule(num_iteration),
            radius=self._sigma_schedule(num_iteration),
            neighbourhood=self._neighborhood_function,
            time_unit="epoch" if use_epochs else "iteration")
        self._changed()
        if verbose:
            print("\n quantization error:", self.quantization_error(data))

    def train_random(self, data, num_iteration, verbose=False):
        """Online training picking samples in random order."""
        self.train(data, num_iteration, random_order=True, verbose=verbose)

    def train_batch(self, data, num_iteration, verbose=False):
        """Online training using the samples in order (MiniSom's name; see
        ``train_batch_offline`` for the batch map)."""
        self.train(data, num_iteration, random_order=False, verbose=verbose)

    def train_batch_offline(self, data, num_iteration, verbose=False):
        """Kohonen's batch map: every iteration each neuron moves towards the
        neighbourhood-weighted mean of all samples, by the decayed learning rate."""
        self._check_iteration_number(num_iteration)
        self._check_input_len(data)
        data = _as_float32(data)
        lr_schedule = self._learning_rate_schedule(num_iteration)
        sigma_schedule = self._sigma_schedule(num_iteration)
        for it in range(num_iteration):
            learning_rate = lr_schedule.value(it, num_iteration)
            sigma = sigma_schedule.value(it, num_iteration)
            old = self._native.codebook if learning_rate != 1 else None
            self._native.train(data, 1, mode="batch", radius=sigma,
                               neighbourhood=self._neighborhood_function)
            if old is not None:
                new = self._native.codebook
                self._native.codebook = (1 - learning_rate) * old + learning_rate * new
        self._changed()
        if verbose:
            print(f"Quantization Error: {self.quantization_error(data):.4f}")


def _as_float32(data):
    """Real-valued data as a C-contiguous float32 array (converted once); anything else is
    passed on for the native core to reject with a clear message."""
    arr = np.asarray(data)
    if arr.dtype.kind in "fiu":
        return np.ascontiguousarray(arr, dtype=np.float32)
    return data
