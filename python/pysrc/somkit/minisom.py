"""A drop-in replacement for ``minisom.MiniSom`` (version 2.3.6) on somkit's native core.

``from somkit import MiniSom`` instead of ``from minisom import MiniSom``: the constructor
and the methods take the same arguments with the same defaults and return the same shapes,
and MiniSom's private attributes and methods (``_weights``, ``_activation_map``,
``_gaussian``, ``_asymptotic_decay``, ``_euclidean_distance``, ``_distance_from_weights``,
…) exist too. Everything random (the initial weights, ``random_weights_init``, the
presentation order of ``train(random_order=True)``) is drawn from
``numpy.random.RandomState(random_seed)`` exactly as MiniSom draws it, so with the gaussian
or mexican-hat neighbourhood the same seed gives the same map as MiniSom, up to float32
rounding.

How the weights stay in step: the native map holds them (float32). ``_weights`` and
``get_weights()`` hand out a writable float64 array in MiniSom's ``x × y × input_len``
layout, made on first access. While such an array is alive, every call first copies it
into the native map (so writes to it, whole or in place, take effect) and every training
step writes the result back into it; once no reference to it is left, it is dropped and
the calls run at native speed again. Assigning ``som._weights = w`` copies ``w`` in.

Named decays, distances and neighbourhoods run natively. A Python callable for
``decay_function``, ``sigma_decay_function``, ``activation_distance`` or
``neighborhood_function``, or ``fixed_points``, runs MiniSom's own algorithm in numpy
(slower), with MiniSom's results.

Differences, all deliberate (python/README.md):

* The weights are float32 in the native map; results agree with MiniSom to float32
  precision.
* ``activation_distance='chebyshev'`` is max |x − w| (MiniSom forgets the absolute value);
  ``'cosine'`` is 1 − x·w/(‖x‖‖w‖), 1 when a vector is zero, without MiniSom's 1e-8.
* ``neighborhood_function='bubble'`` trains with 1 where the grid distance d ≤ σ (a disc;
  MiniSom uses a strict square window |Δi| < σ and |Δj| < σ); ``'triangle'`` with
  max(0, 1 − d/σ) (MiniSom multiplies two unnormalised 1-D triangles). ``neighborhood``
  returns what training uses; ``_bubble`` and ``_triangle`` are MiniSom's functions.
* Hexagonal maps: neighbours are the 6 units at distance 1 for every map size, in
  ``distance_map`` as in training (MiniSom's ``distance_map`` assumes one row parity and
  is wrong when ``y`` is even).
* ``winner`` of a sample with NaN raises ``SomkitError`` (MiniSom returns (0, 0), the
  argmin of all-NaN distances); ``activate`` gives all-NaN distances like MiniSom.
"""

from __future__ import annotations

import sys
from collections import Counter, defaultdict
from warnings import warn

import numpy as np

from . import _minisom_formulas as formulas
from ._minisom_methods import MiniSomMethods, _as_float32, _wrap_index__in_verbose
from ._native import Grid, Schedule, Som

__all__ = ["MiniSom", "fast_norm"]


def fast_norm(x):
    """The 2-norm of a 1-D numpy array."""
    return np.sqrt(np.dot(x, x.T))


def _build_iteration_indexes(data_len, num_iterations, verbose=False,
                             random_generator=None, use_epochs=False):
    """MiniSom's sample order (see ``MiniSom.train``); with ``verbose`` an iterator that
    prints its progress."""
    iterations = formulas.build_iteration_indexes(data_len, num_iterations,
                                                  random_generator, use_epochs)
    if verbose:
        return _wrap_index__in_verbose(iterations)
    return iterations


def _native_schedule(function, start, max_iter):
    """The somkit schedule equal to one of MiniSom's decays over ``max_iter`` steps, or
    None when the native core cannot express it (a callable, or σ < 1 decaying "to one",
    which grows)."""
    name = getattr(getattr(function, "__func__", None), "__name__", None)
    if name == "_asymptotic_decay":
        return Schedule.inverse(start, max_iter / 2)
    if name == "_inverse_decay_to_zero":
        return Schedule.inverse(start, max_iter / 100)
    if name == "_linear_decay_to_zero":
        return Schedule.linear(start, 0.0)
    if name == "_linear_decay_to_one":
        return Schedule.linear(start, 1.0)
    if name == "_inverse_decay_to_one":
        if start == 1:
            return Schedule.constant(1.0)
        if start > 1:
            return Schedule.inverse(start, max_iter / (start - 1))
    return None


class MiniSom(MiniSomMethods):
    """A self-organizing map with MiniSom 2.3.6's interface, trained by somkit.

    Parameters are MiniSom's: ``x`` × ``y`` units with inputs of length ``input_len``;
    ``sigma`` and ``learning_rate`` are the initial radius and learning rate, decayed by
    ``sigma_decay_function`` and ``decay_function`` ('asymptotic_decay' by default:
    a / (1 + t / (T/2))); ``neighborhood_function`` is 'gaussian', 'mexican_hat',
    'bubble' or 'triangle'; ``topology`` 'rectangular' or 'hexagonal';
    ``activation_distance`` 'euclidean', 'cosine', 'manhattan' or 'chebyshev'. The
    decays, the distance and the neighbourhood may also be Python callables (as in
    MiniSom: ``f(value, t, max_iter)``, ``f(x, w)``, ``f(c, sigma)``). See the module
    documentation for the few deliberate differences.
    """

    Y_HEX_CONV_FACTOR = (3.0 / 2.0) / np.sqrt(3)

    def __init__(self, x, y, input_len, sigma=1, learning_rate=0.5,
                 decay_function="asymptotic_decay",
                 neighborhood_function="gaussian", topology="rectangular",
                 activation_distance="euclidean", random_seed=None,
                 sigma_decay_function="asymptotic_decay"):
        for name, value in (("x", x), ("y", y), ("input_len", input_len)):
            if int(value) != value or value < 1:
                raise ValueError(f"{name} must be a whole number >= 1, got {value!r}")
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
            if neighborhood_function in ("triangle",):
                warn("triangle neighborhood function does not take in account hexagonal "
                     "topology")

        self._learning_rate_decay_function = self._choose(
            decay_function, {"inverse_decay_to_zero": self._inverse_decay_to_zero,
                             "linear_decay_to_zero": self._linear_decay_to_zero,
                             "asymptotic_decay": self._asymptotic_decay},
            "Functions")
        self._sigma_decay_function = self._choose(
            sigma_decay_function, {"inverse_decay_to_one": self._inverse_decay_to_one,
                                   "linear_decay_to_one": self._linear_decay_to_one,
                                   "asymptotic_decay": self._asymptotic_decay},
            "Functions")
        self.neighborhood = self._choose(
            neighborhood_function, {"gaussian": self._gaussian,
                                    "mexican_hat": self._mexican_hat,
                                    "bubble": self._somkit_bubble,
                                    "triangle": self._somkit_triangle},
            "Functions")
        if neighborhood_function in ("triangle", "bubble") and (
                divmod(sigma, 1)[1] != 0 or sigma < 1):
            warn("sigma should be an integer >=1 when triangle or bubble"
                 "are used as neighborhood function")
        self._activation_distance = self._choose(
            activation_distance, {"euclidean": self._euclidean_distance,
                                  "cosine": self._cosine_distance,
                                  "manhattan": self._manhattan_distance,
                                  "chebyshev": self._chebyshev_distance},
            "Distances")

        self._grid, self._to_unit = self._layout(x, y, topology)
        self._from_unit = np.empty(x * y, dtype=np.int64)
        self._from_unit[self._to_unit.ravel()] = np.arange(x * y)
        self._neighbour_counts = self._grid.neighbour_counts()
        native_distance = (activation_distance if isinstance(activation_distance, str)
                           else "euclidean")
        self._native = Som(self._grid, self._to_native(weights), distance=native_distance)
        self._exposed = None
        self._euclidean_cache = None

    @staticmethod
    def _choose(choice, named, kind):
        """A callable as given, or the function a name stands for (MiniSom's error
        otherwise)."""
        if callable(choice):
            return choice
        if choice not in named:
            msg = "%s not supported. %s available: %s"
            raise ValueError(msg % (choice, kind, ", ".join(named)))
        return named[choice]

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
        """MiniSom-shaped ``x × y × input_len`` weights (``x × y`` when input_len is 1) as
        a ``units × input_len`` float32 codebook."""
        w = np.asarray(_as_float32(weights, "weights"), dtype=np.float32)
        if self._input_len == 1 and w.shape == self._shape:
            w = w.reshape(self._shape + (1,))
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

    # ------------------------------------------------------------------ weights

    @property
    def _weights(self):
        """The weights, a writable float64 ``x × y × input_len`` array whose writes take
        effect (see the module documentation)."""
        if self._exposed is None:
            self._exposed = self._per_position(self._native.codebook).astype(np.float64)
        return self._exposed

    @_weights.setter
    def _weights(self, weights):
        self._native.codebook = self._to_native(weights)
        self._euclidean_cache = None
        # A float64 array of the full shape becomes the weights array itself, so later
        # writes to it take effect as in MiniSom; anything else is copied in.
        full = (isinstance(weights, np.ndarray) and weights.dtype == np.float64
                and weights.shape == self._shape + (self._input_len,))
        self._exposed = weights if full else None

    def get_weights(self):
        """The weights of the neurons (``_weights``)."""
        return self._weights

    def _sync(self):
        """Copies a handed-out weights array into the native map, and forgets it once
        nobody else holds it (a reference here, one in the caller's frame and
        getrefcount's own argument)."""
        w = self._exposed
        if w is None:
            return
        self._native.codebook = self._to_native(w)
        self._euclidean_cache = None
        if sys.getrefcount(w) <= 3:
            self._exposed = None

    def _native_changed(self):
        """After the native map changed: the handed-out array, if any, gets the new
        weights in place."""
        self._euclidean_cache = None
        if self._exposed is not None:
            self._exposed[...] = self._per_position(self._native.codebook)

    def _set_weights(self, weights):
        """Replaces every weight, in place for whoever holds ``_weights`` (as MiniSom's
        initialisations write into its array)."""
        self._native.codebook = self._to_native(weights)
        self._native_changed()

    def _weights64(self):
        """A float64 copy of the current weights in MiniSom's layout."""
        self._sync()
        return self._per_position(self._native.codebook).astype(np.float64)

    def _euclidean(self):
        """The map measuring euclidean distances (MiniSom's quantization, quantization and
        topographic errors and distance map always use the euclidean distance)."""
        self._sync()
        if self._native.distance == "euclidean":
            return self._native
        if self._euclidean_cache is None:
            m = self._native.copy()
            m.distance = "euclidean"
            self._euclidean_cache = m
        return self._euclidean_cache

    def get_euclidean_coordinates(self):
        """The positions of the neurons in the plane, as two ``x × y`` meshgrids xx, yy."""
        return self._xx.T, self._yy.T

    def convert_map_to_euclidean(self, xy):
        """The plane coordinates of the map position ``xy``."""
        return self._xx.T[xy], self._yy.T[xy]

    def __getstate__(self):
        self._sync()
        state = self.__dict__.copy()
        state["_exposed"] = None
        state["_euclidean_cache"] = None
        return state

    # ------------------------------------------------------------------ which path

    _NATIVE_DISTANCES = {"_euclidean_distance": "euclidean", "_cosine_distance": "cosine",
                         "_manhattan_distance": "manhattan",
                         "_chebyshev_distance": "chebyshev"}
    _NATIVE_KERNELS = {"_gaussian": "gaussian", "_mexican_hat": "mexican_hat",
                       "_somkit_bubble": "bubble", "_somkit_triangle": "triangle"}

    def _own(self, function, table):
        """The native name of one of this map's own methods, or None for anything else
        (a callable, or a method of another map)."""
        if getattr(function, "__self__", None) is not self:
            return None
        return table.get(function.__func__.__name__)

    def _native_distance(self):
        """The native distance name when activation runs natively, else None."""
        name = self._own(self._activation_distance, self._NATIVE_DISTANCES)
        return name if name == self._native.distance else None

    def _native_kernel(self):
        return self._own(self.neighborhood, self._NATIVE_KERNELS)

    # ------------------------------------------------------------------ samples

    def _sample(self, x):
        """One sample as a float vector of length input_len (a scalar is broadcast, as
        MiniSom's distances broadcast it)."""
        v = np.asarray(x, dtype=float)
        if v.ndim == 0 or v.size == 1:
            return np.full(self._input_len, float(v.reshape(-1)[0]))
        return v.reshape(-1) if v.size == self._input_len else v

    # ------------------------------------------------------------------ using the map

    def _activate(self, x):
        """Sets ``_activation_map`` to the distance of ``x`` to every neuron."""
        if self._native_distance() is None:
            self._activation_map = self._activation_distance(x, self._weights64())
            return
        v = self._sample(x)
        if np.isnan(v).any():
            self._activation_map = np.full(self._shape, np.nan)
            return
        self._sync()
        self._activation_map = self._per_position(self._native.distances(v))

    def activate(self, x):
        """The distance of ``x`` to every neuron, an ``x × y`` array."""
        self._activate(x)
        return self._activation_map

    def winner(self, x):
        """The position (i, j) of the neuron nearest to ``x``."""
        if self._native_distance() is None:
            self._activate(x)
            return tuple(int(k) for k in np.unravel_index(self._activation_map.argmin(),
                                                          self._activation_map.shape))
        self._sync()
        unit, _ = self._native.bmu(self._sample(x))
        return self._coords([unit])[0]

    def _winners(self, data):
        """The winning native unit of every sample."""
        data = _as_float32(data)
        if self._native_distance() is None:
            w = self._weights64()
            return np.array([self._to_unit[np.unravel_index(
                self._activation_distance(x, w).argmin(), self._shape)] for x in data],
                dtype=np.int64)
        self._sync()
        units, _ = self._native.bmus(data)
        return units

    def update(self, x, win, t, max_iteration):
        """One MiniSom update of every neuron towards ``x``, around the winner ``win``, at
        decay time ``t`` of ``max_iteration``."""
        eta = self._learning_rate_decay_function(self._learning_rate, t, max_iteration)
        sig = self._sigma_decay_function(self._sigma, t, max_iteration)
        g = self.neighborhood(win, sig) * eta
        w = self._weights64()
        w += np.einsum("ij, ijk->ijk", g, x - w)
        self._set_weights(w)

    def quantization(self, data):
        """The weights of every sample's winning neuron (euclidean), ``N × input_len``."""
        self._check_input_len(data)
        units, _ = self._euclidean().bmus(_as_float32(data))
        return self._native.codebook[units].astype(np.float64)

    def quantization_error(self, data):
        """Mean distance between each sample and its best-matching neuron."""
        self._check_input_len(data)
        return self._euclidean().quantization_error(_as_float32(data))

    def distortion_measure(self, data):
        """Σᵢ Σ_c neighborhood(winner(dᵢ), σ)_c · ‖dᵢ − w_c‖, with the initial σ."""
        w = self._weights64()
        winners = self._coords(self._winners(data))
        distortion = 0
        for d, win in zip(np.asarray(data, dtype=float), winners):
            distortion += np.multiply(self.neighborhood(win, self._sigma),
                                      np.linalg.norm(d - w, axis=2)).sum()
        return distortion

    def topographic_error(self, data):
        """Share of samples whose best and second-best neurons are not adjacent
        (8 neighbours on rectangular maps, the 6 at distance 1 on hexagonal ones)."""
        self._check_input_len(data)
        if self._grid.units == 1:
            warn("The topographic error is not defined for a 1-by-1 map.")
            return np.nan
        return self._euclidean().topographic_error(_as_float32(data))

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
        if self._native_distance() is None:
            hits = np.bincount(self._winners(data), minlength=self._grid.units)
        else:
            self._sync()
            hits = self._native.hit_map(_as_float32(data))
        return self._per_position(hits.astype(float))

    def win_map(self, data, return_indices=False):
        """A dict mapping each winning position (i, j) to the list of samples it won
        (their indices with ``return_indices=True``)."""
        self._check_input_len(data)
        winmap = defaultdict(list)
        for i, (x, position) in enumerate(zip(data, self._coords(self._winners(data)))):
            winmap[position].append(i if return_indices else x)
        return winmap

    def labels_map(self, data, labels):
        """A dict mapping each winning position (i, j) to a Counter of the labels of the
        samples it won."""
        self._check_input_len(data)
        if not len(data) == len(labels):
            raise ValueError("data and labels must have the same length.")
        winmap = defaultdict(list)
        for label, position in zip(labels, self._coords(self._winners(data))):
            winmap[position].append(label)
        for position in winmap:
            winmap[position] = Counter(winmap[position])
        return winmap

    # ------------------------------------------------------------------ initialisation

    def random_weights_init(self, data):
        """Sets every neuron to a randomly picked sample (MiniSom's draws)."""
        self._check_input_len(data)
        weights = self._weights64()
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
        ``random_order``, in MiniSom's seeded random order. ``fixed_points`` maps sample
        indices to the position (i, j) that wins them."""
        self._check_iteration_number(num_iteration)
        self._check_input_len(data)
        generator = self._random_generator if random_order else None
        iterations = formulas.build_iteration_indexes(len(data), num_iteration, generator,
                                                      use_epochs)
        if fixed_points:
            self._check_fixed_points(fixed_points, data)
        lr = _native_schedule(self._learning_rate_decay_function, self._learning_rate,
                              num_iteration)
        sigma = _native_schedule(self._sigma_decay_function, self._sigma, num_iteration)
        kernel = self._native_kernel()
        native = (not fixed_points and lr is not None and sigma is not None
                  and kernel is not None and self._native_distance() is not None)
        if native:
            self._sync()
            self._native.train_presentations(
                _as_float32(data), iterations, learning_rate=lr, radius=sigma,
                neighbourhood=kernel, time_unit="epoch" if use_epochs else "iteration")
            self._native_changed()
        else:
            self._train_in_python(data, iterations, num_iteration, use_epochs,
                                  fixed_points or {}, verbose)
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
        kernel = self._native_kernel()
        if kernel is None or self._native_distance() is None:
            self._train_batch_offline_in_python(data, num_iteration, verbose)
        else:
            self._train_batch_offline_natively(data, num_iteration, kernel)
        if verbose:
            print(f"Quantization Error: {self.quantization_error(data):.4f}")

    def _train_batch_offline_natively(self, data, num_iteration, kernel):
        data = _as_float32(data)
        self._sync()
        for it in range(num_iteration):
            learning_rate = self._learning_rate_decay_function(self._learning_rate, it,
                                                               num_iteration)
            sigma = self._sigma_decay_function(self._sigma, it, num_iteration)
            old = self._native.codebook if learning_rate != 1 else None
            self._native.train(data, 1, mode="batch", radius=sigma, neighbourhood=kernel)
            if old is not None:
                new = self._native.codebook
                self._native.codebook = (1 - learning_rate) * old + learning_rate * new
        self._native_changed()
