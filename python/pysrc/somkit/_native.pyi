"""Type stubs of somkit's native core (``somkit._native``)."""

from os import PathLike
from typing import Any, Iterable, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

ArrayLike = npt.ArrayLike
ScheduleLike = Union["Schedule", float]

class SomkitError(ValueError):
    """An error reported by the somkit library (a ValueError)."""

class Grid:
    """A rectangular or hexagonal, planar or toroidal grid of ``rows × cols`` units,
    numbered row-major."""

    def __init__(self, rows: int, cols: int, topology: str = "rectangular",
                 toroidal: bool = False) -> None: ...
    @staticmethod
    def line(units: int) -> Grid:
        """A one-dimensional map of ``units`` units."""
    @property
    def rows(self) -> int: ...
    @property
    def cols(self) -> int: ...
    @property
    def topology(self) -> str:
        """"rectangular" or "hexagonal"."""
    @property
    def toroidal(self) -> bool: ...
    @property
    def units(self) -> int: ...
    def __len__(self) -> int: ...
    def index(self, row: int, col: int) -> int:
        """The unit at ``row``, ``col``."""
    def coords(self, unit: int) -> Tuple[int, int]:
        """The (row, column) of a unit."""
    def position(self, unit: int) -> Tuple[float, float]:
        """The unit's (x, y) in the plane."""
    def positions(self) -> npt.NDArray[np.float64]:
        """Every unit's (x, y), a ``units × 2`` array."""
    def distance(self, a: int, b: int) -> float:
        """Grid distance between two units (wrapping on toroidal grids)."""
    def are_neighbours(self, a: int, b: int) -> bool: ...
    def neighbours(self, unit: int) -> list[int]: ...
    def neighbour_counts(self) -> npt.NDArray[np.int64]: ...
    def diameter(self) -> float: ...

class Schedule:
    """A value changing with training time t = 0 … T − 1."""

    @staticmethod
    def constant(value: float) -> Schedule: ...
    @staticmethod
    def linear(start: float, end: float) -> Schedule: ...
    @staticmethod
    def exponential(start: float, tau: float) -> Schedule:
        """start · exp(−t/τ)."""
    @staticmethod
    def inverse(start: float, tau: float) -> Schedule:
        """start / (1 + t/τ) (MiniSom's asymptotic decay with τ = T/2)."""
    def value(self, t: int, total: int) -> float: ...
    @property
    def start(self) -> float: ...

class Quality:
    """Quantization error, topographic error and loss of a map on a data set."""

    @property
    def quantization_error(self) -> float: ...
    @property
    def topographic_error(self) -> float: ...
    @property
    def loss(self) -> float: ...
    @property
    def topographic_product(self) -> Optional[float]: ...
    @property
    def trustworthiness(self) -> Optional[float]: ...
    @property
    def neighbourhood_preservation(self) -> Optional[float]: ...
    @property
    def neighbours(self) -> Optional[int]: ...
    @property
    def rank_samples(self) -> Optional[int]: ...
    @property
    def combined_error(self) -> Optional[float]: ...

class EpochReport:
    """Measurements after one epoch."""

    @property
    def epoch(self) -> int: ...
    @property
    def epochs(self) -> int: ...
    @property
    def learning_rate(self) -> float: ...
    @property
    def sigma(self) -> float: ...
    @property
    def quality(self) -> Optional[Quality]: ...
    @property
    def distortion(self) -> Optional[float]: ...

class TrainReport:
    """What a training call did."""

    @property
    def epochs_run(self) -> int: ...
    @property
    def history(self) -> list[EpochReport]: ...
    @property
    def stopped(self) -> bool: ...

class Som:
    """A self-organizing map: a grid, a ``units × dim`` float32 codebook and a distance.

    Data arguments are ``N × dim`` arrays: C-contiguous float32 is read in place, any other
    real dtype or layout is converted once per call. NaN raises unless
    ``allow_missing=True``. The GIL is released during training and searches."""

    def __init__(self, grid: Grid, codebook: ArrayLike, distance: str = "euclidean") -> None: ...
    @staticmethod
    def initialised(grid: Grid, data: ArrayLike,
                    init: Union[str, float, ArrayLike, None] = None, seed: int = 0,
                    distance: str = "euclidean", allow_missing: bool = False) -> Som:
        """A map initialised from data: "pca" (default), "uniform", "samples", a number or
        a vector."""
    @staticmethod
    def load(path: Union[str, PathLike[str]]) -> Som: ...
    @staticmethod
    def from_bytes(data: bytes) -> Som: ...
    def save(self, path: Union[str, PathLike[str]]) -> None: ...
    def to_bytes(self) -> bytes: ...
    def copy(self) -> Som: ...
    def __copy__(self) -> Som: ...
    def __deepcopy__(self, memo: Any) -> Som: ...
    @property
    def grid(self) -> Grid: ...
    @property
    def dim(self) -> int: ...
    @property
    def units(self) -> int: ...
    @property
    def distance(self) -> str: ...
    @distance.setter
    def distance(self, name: str) -> None: ...
    @property
    def codebook(self) -> npt.NDArray[np.float32]:
        """A copy of the ``units × dim`` codebook; assign an array to replace it."""
    @codebook.setter
    def codebook(self, codebook: ArrayLike) -> None: ...
    def weights(self, unit: int) -> npt.NDArray[np.float32]: ...
    def train(self, data: ArrayLike, epochs: int, *, mode: str = "online",
              learning_rate: Optional[ScheduleLike] = None,
              radius: Optional[ScheduleLike] = None, neighbourhood: str = "gaussian",
              cutoff: Optional[float] = None, order: str = "shuffled",
              time_unit: Optional[str] = None, seed: int = 0,
              record_quality: bool = False, record_distortion: bool = False,
              allow_missing: bool = False, start_epoch: Optional[int] = None,
              stop_epoch: Optional[int] = None) -> TrainReport:
        """Online or batch training for ``epochs`` epochs."""
    def train_presentations(self, data: ArrayLike, presentations: ArrayLike, *,
                            learning_rate: Optional[ScheduleLike] = None,
                            radius: Optional[ScheduleLike] = None,
                            neighbourhood: str = "gaussian", cutoff: Optional[float] = None,
                            time_unit: str = "iteration",
                            allow_missing: bool = False) -> TrainReport:
        """Online training over an explicit sequence of sample indices."""
    def bmus(self, data: ArrayLike, allow_missing: bool = False
             ) -> Tuple[npt.NDArray[np.int64], npt.NDArray[np.float64]]: ...
    def bmu(self, x: ArrayLike, allow_missing: bool = False) -> Tuple[int, float]: ...
    def distances(self, x: ArrayLike) -> npt.NDArray[np.float64]: ...
    def hit_map(self, data: ArrayLike, allow_missing: bool = False) -> npt.NDArray[np.uint64]: ...
    def u_matrix(self) -> npt.NDArray[np.float64]: ...
    def component_plane(self, feature: int) -> npt.NDArray[np.float32]: ...
    def quality(self, data: ArrayLike, allow_missing: bool = False, topology: bool = False,
                neighbours: int = 10, max_samples: int = 2000, seed: int = 0) -> Quality:
        """With ``topology=True`` also the topographic product, trustworthiness,
        neighbourhood preservation (on a seeded subset of ``max_samples`` above that size)
        and the combined error."""
    def quantization_error(self, data: ArrayLike, allow_missing: bool = False) -> float: ...
    def topographic_error(self, data: ArrayLike, allow_missing: bool = False) -> float: ...
    def distortion(self, data: ArrayLike, sigma: float, neighbourhood: str = "gaussian",
                   cutoff: Optional[float] = None, allow_missing: bool = False) -> float: ...
    def vote_labels(self, data: ArrayLike, labels: Iterable[Any],
                    allow_missing: bool = False) -> None: ...
    def classify(self, data: ArrayLike, allow_missing: bool = False) -> list[str]: ...
    @property
    def label_votes(self) -> Optional[Tuple[list[str], npt.NDArray[np.uint64]]]: ...
    def cluster(self, k: Optional[int] = None, method: str = "ward",
                data: Optional[ArrayLike] = None, k_max: int = 10, seed: int = 0,
                allow_missing: bool = False) -> Clusters:
        """Clusters of the units: ``"ward"`` (contiguous regions) or ``"kmeans"``; k given,
        or the k from 2 to ``k_max`` of lowest Davies–Bouldin index."""
    def explore(self, data: ArrayLike, labels: Optional[Iterable[Any]] = None,
                path: Union[str, PathLike] = "explore.html",
                image_shape: Optional[Sequence[int]] = None, title: Optional[str] = None,
                feature_names: Optional[Sequence[str]] = None, neighbours: int = 10,
                rank_samples: int = 2000, seed: int = 0,
                allow_missing: bool = False) -> dict[str, Any]:
        """Writes the self-contained HTML map explorer to ``path``."""

class Clusters:
    """A clustering of the map's units, numbered by their lowest unit."""

    @property
    def k(self) -> int: ...
    @property
    def method(self) -> str: ...
    @property
    def units(self) -> npt.NDArray[np.int64]: ...
    @property
    def samples(self) -> Optional[npt.NDArray[np.int64]]: ...
    @property
    def davies_bouldin(self) -> Optional[float]: ...
    @property
    def tried(self) -> list[Tuple[int, Optional[float]]]: ...

def assign_exact(robots: ArrayLike, targets: ArrayLike,
                 demands: Optional[Sequence[int]] = None) -> dict[str, Any]: ...
def assign_som(robots: ArrayLike, targets: ArrayLike,
               demands: Optional[Sequence[int]] = None, *, preset: Optional[str] = None,
               beta: Optional[float] = None, alpha: Optional[float] = None,
               g0: Optional[float] = None, radius: Optional[float] = None,
               eta: Optional[float] = None, epsilon: Optional[float] = None,
               converge: bool = True, max_epochs: Optional[int] = None,
               scaling: Optional[str] = None, seed: int = 0,
               record_trajectories: bool = True) -> dict[str, Any]: ...
def assign_random(robots: ArrayLike, targets: ArrayLike, seed: int = 0,
                  demands: Optional[Sequence[int]] = None) -> dict[str, Any]: ...
def assign_enumerate(robots: ArrayLike, targets: ArrayLike, *, bins: int = 100,
                     range: Optional[Tuple[float, float]] = None,
                     queries: Optional[Sequence[Sequence[int]]] = None,
                     limit: Optional[int] = None,
                     demands: Optional[Sequence[int]] = None) -> dict[str, Any]: ...
def linear_sum_assignment(cost_matrix: ArrayLike, maximize: bool = False
                          ) -> Tuple[npt.NDArray[np.int64], npt.NDArray[np.int64]]: ...
def arrangement_count(robots: int, targets: int) -> Optional[int]: ...
