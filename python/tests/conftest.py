"""Shared data for the somkit tests."""

import numpy as np
import pytest


def clusters(n_per=50, dim=4, centres=3, seed=0, spread=0.35):
    """An iris-like data set: ``centres`` gaussian clusters in ``dim`` dimensions,
    standardised, with integer labels."""
    rng = np.random.RandomState(seed)
    means = rng.uniform(-2, 2, size=(centres, dim))
    x = np.concatenate([m + spread * rng.randn(n_per, dim) for m in means])
    y = np.repeat(np.arange(centres), n_per)
    x = (x - x.mean(0)) / x.std(0)
    return x, y


@pytest.fixture
def iris_like():
    """150 × 4 standardised float64 samples in 3 classes, and the labels."""
    return clusters()


@pytest.fixture
def uniform32():
    """500 × 6 uniform float32 samples."""
    return np.random.default_rng(1).random((500, 6), dtype=np.float32)
