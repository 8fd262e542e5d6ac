"""MiniSom 2.3.6's formulas as plain numpy functions, shared by ``somkit.MiniSom``'s
private methods and by its Python training path (used when a decay, distance or
neighbourhood is a Python callable, or with ``fixed_points``).

Decays take ``(value, t, max_iter)``; distances take a sample ``x`` and weights ``w`` of
shape ``x × y × input_len`` and return an ``x × y`` array; neighbourhoods take a map
position ``c = (i, j)`` and ``sigma`` and return an ``x × y`` array.
"""

import numpy as np

# ----------------------------------------------------------------------------- decays


def inverse_decay_to_zero(learning_rate, t, max_iter):
    """learning_rate · C / (C + t) with C = max_iter / 100."""
    C = max_iter / 100.0
    return learning_rate * C / (C + t)


def linear_decay_to_zero(learning_rate, t, max_iter):
    """learning_rate · (1 − t / max_iter)."""
    return learning_rate * (1 - t / max_iter)


def inverse_decay_to_one(sigma, t, max_iter):
    """sigma / (1 + t · (sigma − 1) / max_iter)."""
    C = (sigma - 1) / max_iter
    return sigma / (1 + (t * C))


def linear_decay_to_one(sigma, t, max_iter):
    """sigma + t · (1 − sigma) / max_iter."""
    return sigma + (t * (1 - sigma) / max_iter)


def asymptotic_decay(dynamic_parameter, t, max_iter):
    """value / (1 + t / (max_iter / 2))."""
    return dynamic_parameter / (1 + t / (max_iter / 2))


# -------------------------------------------------------------------------- distances
# somkit's definitions (the ones its native core trains with): chebyshev takes the
# absolute value and cosine is 1 when a vector is zero.


def euclidean_distance(x, w):
    return np.linalg.norm(np.subtract(x, w), axis=-1)


def manhattan_distance(x, w):
    return np.linalg.norm(np.subtract(x, w), ord=1, axis=-1)


def chebyshev_distance(x, w):
    return np.max(np.abs(np.subtract(x, w)), axis=-1)


def cosine_distance(x, w):
    x = np.asarray(x, dtype=float)
    w = np.asarray(w, dtype=float)
    num = (w * x).sum(axis=-1)
    den = np.linalg.norm(w, axis=-1) * np.linalg.norm(x)
    with np.errstate(invalid="ignore", divide="ignore"):
        d = 1 - num / den
    return np.where(den > 0, d, 1.0)


# --------------------------------------------------------------------- neighbourhoods


def gaussian(xx, yy, c, sigma):
    """exp(−d²/2σ²) on the lattice coordinates ``xx``, ``yy`` (MiniSom's meshgrids)."""
    d = 2 * sigma * sigma
    ax = np.exp(-np.power(xx - xx.T[c], 2) / d)
    ay = np.exp(-np.power(yy - yy.T[c], 2) / d)
    return (ax * ay).T


def mexican_hat(xx, yy, c, sigma):
    """exp(−d²/2σ²) · (1 − d²/σ²)."""
    p = np.power(xx - xx.T[c], 2) + np.power(yy - yy.T[c], 2)
    d = 2 * sigma * sigma
    return (np.exp(-p / d) * (1 - 2 / d * p)).T


def minisom_bubble(neigx, neigy, c, sigma):
    """MiniSom's bubble: 1 inside the square window |Δi| < σ and |Δj| < σ."""
    ax = np.logical_and(neigx > c[0] - sigma, neigx < c[0] + sigma)
    ay = np.logical_and(neigy > c[1] - sigma, neigy < c[1] + sigma)
    return np.outer(ax, ay) * 1.0


def minisom_triangle(neigx, neigy, c, sigma):
    """MiniSom's triangle: max(0, σ − |Δi|) · max(0, σ − |Δj|)."""
    triangle_x = (-abs(c[0] - neigx)) + sigma
    triangle_y = (-abs(c[1] - neigy)) + sigma
    triangle_x[triangle_x < 0] = 0.0
    triangle_y[triangle_y < 0] = 0.0
    return np.outer(triangle_x, triangle_y)


def grid_distances(xx, yy, c):
    """The distance of every neuron to position ``c`` on the lattice, ``x × y``."""
    return np.sqrt(np.power(xx - xx.T[c], 2) + np.power(yy - yy.T[c], 2)).T


def somkit_bubble(xx, yy, c, sigma):
    """somkit's bubble: 1 where the lattice distance d ≤ σ (a disc)."""
    return (grid_distances(xx, yy, c) <= sigma) * 1.0


def somkit_triangle(xx, yy, c, sigma):
    """somkit's triangle: max(0, 1 − d/σ) of the lattice distance d."""
    return np.maximum(0.0, 1.0 - grid_distances(xx, yy, c) / sigma)


# ------------------------------------------------------------------------ iteration


def build_iteration_indexes(data_len, num_iterations, random_generator=None,
                            use_epochs=False):
    """MiniSom's sample order: ``arange(num_iterations) % data_len`` (shuffled by the
    generator when given) or, with ``use_epochs``, one shuffled ``arange(data_len)``
    repeated ``num_iterations`` times."""
    if use_epochs:
        per_epoch = np.arange(data_len)
        if random_generator:
            random_generator.shuffle(per_epoch)
        return np.tile(per_epoch, num_iterations)
    iterations = np.arange(num_iterations) % data_len
    if random_generator:
        random_generator.shuffle(iterations)
    return iterations
