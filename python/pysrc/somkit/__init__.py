"""somkit: fast self-organizing maps (Kohonen maps) and SOM-based task assignment.

* :class:`Som` — the native map: rectangular or hexagonal, planar or toroidal grids,
  gaussian / bubble / mexican-hat / triangle neighbourhoods, constant / linear /
  exponential / inverse schedules, online and batch training, PCA and random
  initialisation, quality measures, U-matrix, hit maps, label votes, classification,
  save and load.
* :class:`MiniSom` — a drop-in replacement for ``minisom.MiniSom`` 2.3.6 built on the
  native map: ``from somkit import MiniSom``.
* :mod:`somkit.assign` — multi-robot task assignment (exact optimum, the K-neuron SOM of
  Zhu & Yang, random baseline, full enumeration).

The heavy work runs in Rust with the GIL released; float32 C-contiguous arrays are read
without copying.
"""

from ._native import (
    Clusters,
    EpochReport,
    Grid,
    Quality,
    Schedule,
    Som,
    SomkitError,
    TrainReport,
)
from . import assign
from .minisom import MiniSom

__version__ = "0.1.0"

__all__ = [
    "Clusters",
    "EpochReport",
    "Grid",
    "MiniSom",
    "Quality",
    "Schedule",
    "Som",
    "SomkitError",
    "TrainReport",
    "assign",
]
