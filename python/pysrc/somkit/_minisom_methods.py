"""MiniSom 2.3.6's private methods on ``somkit.MiniSom``, kept apart from the native paths:
its formulas (decays, neighbourhoods, distances) as the methods code in the wild calls, its
input checks, its numpy measures (``_distance_from_weights``, the topographic errors), and
its training loops in numpy, which run when a decay, distance or neighbourhood is a Python
callable, or with ``fixed_points``. The formulas themselves are in ``_minisom_formulas``.
"""

from datetime import timedelta
from sys import stdout
from time import time

import numpy as np

from . import _minisom_formulas as formulas
from ._native import SomkitError


def _wrap_index__in_verbose(iterations):
    """Yields the values of ``iterations``, printing the progress on standard output."""
    m = len(iterations)
    digits = len(str(m))
    progress = "\r [ {s:{d}} / {m} ] {s:3.0f}% - ? it/s".format(m=m, d=digits, s=0)
    stdout.write(progress)
    beginning = time()
    for i, it in enumerate(iterations):
        yield it
        sec_left = ((m - i + 1) * (time() - beginning)) / (i + 1)
        time_left = str(timedelta(seconds=sec_left))[:7]
        progress = "\r [ {i:{d}} / {m} ]".format(i=i + 1, d=digits, m=m)
        progress += " {p:3.0f}%".format(p=100 * (i + 1) / m)
        progress += " - {time_left} left ".format(time_left=time_left)
        stdout.write(progress)


class MiniSomMethods:
    """MiniSom's private methods, for ``somkit.MiniSom`` to inherit. They read the
    attributes ``MiniSom.__init__`` sets (``_xx``, ``_yy``, ``_neigx``, ``_neigy``,
    ``_input_len``, the decay, distance and neighbourhood functions) and its helpers
    ``_weights64``, ``_set_weights``, ``_shape`` and ``convert_map_to_euclidean``."""

    # ------------------------------------------------------------------ MiniSom's formulas

    def _inverse_decay_to_zero(self, learning_rate, t, max_iter):
        """learning_rate · C / (C + t), C = max_iter / 100."""
        return formulas.inverse_decay_to_zero(learning_rate, t, max_iter)

    def _linear_decay_to_zero(self, learning_rate, t, max_iter):
        """learning_rate · (1 − t / max_iter)."""
        return formulas.linear_decay_to_zero(learning_rate, t, max_iter)

    def _inverse_decay_to_one(self, sigma, t, max_iter):
        """sigma / (1 + t · (sigma − 1) / max_iter)."""
        return formulas.inverse_decay_to_one(sigma, t, max_iter)

    def _linear_decay_to_one(self, sigma, t, max_iter):
        """sigma + t · (1 − sigma) / max_iter."""
        return formulas.linear_decay_to_one(sigma, t, max_iter)

    def _asymptotic_decay(self, dynamic_parameter, t, max_iter):
        """value / (1 + t / (max_iter / 2))."""
        return formulas.asymptotic_decay(dynamic_parameter, t, max_iter)

    def _gaussian(self, c, sigma):
        """A gaussian centred in ``c``, an ``x × y`` array."""
        return formulas.gaussian(self._xx, self._yy, c, sigma)

    def _mexican_hat(self, c, sigma):
        """A mexican hat centred in ``c``."""
        return formulas.mexican_hat(self._xx, self._yy, c, sigma)

    def _bubble(self, c, sigma):
        """MiniSom's bubble: 1 in the square window |Δi| < σ, |Δj| < σ around ``c``."""
        return formulas.minisom_bubble(self._neigx, self._neigy, c, sigma)

    def _triangle(self, c, sigma):
        """MiniSom's triangle: max(0, σ − |Δi|) · max(0, σ − |Δj|) around ``c``."""
        return formulas.minisom_triangle(self._neigx, self._neigy, c, sigma)

    def _somkit_bubble(self, c, sigma):
        """The bubble somkit trains with: 1 where the grid distance to ``c`` is ≤ σ."""
        return formulas.somkit_bubble(self._xx, self._yy, c, sigma)

    def _somkit_triangle(self, c, sigma):
        """The triangle somkit trains with: max(0, 1 − d/σ) of the grid distance d."""
        return formulas.somkit_triangle(self._xx, self._yy, c, sigma)

    def _euclidean_distance(self, x, w):
        return formulas.euclidean_distance(x, w)

    def _manhattan_distance(self, x, w):
        return formulas.manhattan_distance(x, w)

    def _chebyshev_distance(self, x, w):
        return formulas.chebyshev_distance(x, w)

    def _cosine_distance(self, x, w):
        return formulas.cosine_distance(x, w)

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

    def _check_fixed_points(self, fixed_points, data):
        shape = self._shape
        for k in fixed_points.keys():
            if not isinstance(k, int):
                raise TypeError("fixed points indexes must be integers.")
            if k >= len(data) or k < 0:
                raise ValueError("an index of a fixed point cannot be grater than "
                                 "len(data) or less than 0.")
            if fixed_points[k][0] >= shape[0] or fixed_points[k][1] >= shape[1]:
                raise ValueError("coordinates for fixed point are out of boundaries.")
            if fixed_points[k][0] < 0 or fixed_points[k][1] < 0:
                raise ValueError("coordinates cannot be negative.")

    # ------------------------------------------------------------------ numpy measures

    def _distance_from_weights(self, data):
        """d[i, j], the euclidean distance between data[i] and the j-th weight."""
        input_data = np.array(data)
        weights = self._weights64()
        weights_flat = weights.reshape(-1, weights.shape[2])
        input_data_sq = np.power(input_data, 2).sum(axis=1, keepdims=True)
        weights_flat_sq = np.power(weights_flat, 2).sum(axis=1, keepdims=True)
        cross_term = np.dot(input_data, weights_flat.T)
        return np.sqrt(np.maximum(0, -2 * cross_term + input_data_sq + weights_flat_sq.T))

    def _topographic_error_hexagonal(self, data):
        """MiniSom's hexagonal topographic error, in numpy."""
        b2mu_inds = np.argsort(self._distance_from_weights(data), axis=1)[:, :2]
        b2mu_coords = np.array([[self._get_euclidean_coordinates_from_index(bmu[0]),
                                 self._get_euclidean_coordinates_from_index(bmu[1])]
                                for bmu in b2mu_inds])
        b2mu_neighbors = [np.isclose(1, np.linalg.norm(bmu1 - bmu2))
                          for bmu1, bmu2 in b2mu_coords]
        return 1 - np.mean(b2mu_neighbors)

    def _topographic_error_rectangular(self, data):
        """MiniSom's rectangular topographic error, in numpy."""
        t = 1.42
        b2mu_inds = np.argsort(self._distance_from_weights(data), axis=1)[:, :2]
        b2mu_x, b2mu_y = np.unravel_index(b2mu_inds, self._shape)
        dxdy = np.hstack([np.diff(b2mu_x), np.diff(b2mu_y)])
        return (np.linalg.norm(dxdy, axis=1) > t).mean()

    def _get_euclidean_coordinates_from_index(self, index):
        """The plane coordinates of the neuron with flat index ``index``."""
        if index < 0:
            return (-1, -1)
        y = self._shape[1]
        return self.convert_map_to_euclidean((int(index / y), index % y))

    # ------------------------------------------------------------------ training in numpy

    def _train_in_python(self, data, iterations, num_iteration, use_epochs, fixed_points,
                         verbose):
        """MiniSom's training loop in numpy, for callables and fixed points."""
        w = self._weights64()
        if verbose:
            iterations = _wrap_index__in_verbose(iterations)
        data_len = len(data)
        for t, iteration in enumerate(iterations):
            x = np.asarray(data[iteration], dtype=float)
            if iteration in fixed_points:
                win = fixed_points[iteration]
            else:
                activation = self._activation_distance(x, w)
                win = np.unravel_index(activation.argmin(), activation.shape)
            decay = int(t / data_len) if use_epochs else int(t)
            eta = self._learning_rate_decay_function(self._learning_rate, decay,
                                                     num_iteration)
            sig = self._sigma_decay_function(self._sigma, decay, num_iteration)
            g = self.neighborhood(win, sig) * eta
            w += np.einsum("ij, ijk->ijk", g, x - w)
        self._set_weights(w)

    def _train_batch_offline_in_python(self, data, num_iteration, verbose):
        """MiniSom's batch loop in numpy, for callables."""
        w = self._weights64()
        data = np.asarray(data, dtype=float)
        iterations = range(num_iteration)
        if verbose:
            iterations = _wrap_index__in_verbose(iterations)
        for iteration in iterations:
            learning_rate = self._learning_rate_decay_function(self._learning_rate,
                                                               iteration, num_iteration)
            sigma = self._sigma_decay_function(self._sigma, iteration, num_iteration)
            numerator = np.zeros_like(w)
            denominator = np.zeros(w.shape[:2])
            for sample in data:
                activation = self._activation_distance(sample, w)
                bmu = np.unravel_index(activation.argmin(), activation.shape)
                g = self.neighborhood(bmu, sigma)
                numerator += g[:, :, np.newaxis] * sample
                denominator += g
            safe = np.where(denominator[:, :, np.newaxis] > 0,
                            denominator[:, :, np.newaxis], 1.0)
            mask = denominator > 0
            w[mask] = (1 - learning_rate) * w[mask] + learning_rate * (numerator / safe)[mask]
        self._set_weights(w)


def _as_float32(data, name="data"):
    """Real-valued data as a C-contiguous float32 array (converted once); anything else is
    passed on for the native core to reject with a clear message. A finite value beyond
    the float32 range is an error that names it."""
    arr = np.asarray(data)
    if arr.dtype.kind not in "fiu":
        return data
    with np.errstate(over="ignore"):
        converted = np.ascontiguousarray(arr, dtype=np.float32)
    if converted is not arr and not np.isfinite(converted).all():
        overflow = np.isinf(converted) & np.isfinite(arr)
        if overflow.any():
            place = np.unravel_index(np.argmax(overflow), arr.shape)
            where = {1: "component %d", 2: "row %d, column %d"}.get(
                len(place), "position %s" % (place,))
            where = where % place if len(place) <= 2 else where
            raise SomkitError(
                "%s: the value %r at %s is not a finite float32 (beyond ±3.4e38, the "
                "range in which somkit computes); scale the data down"
                % (name, float(arr[place]), where))
    return converted
