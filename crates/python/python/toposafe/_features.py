"""Persistent entropy of point clouds and the topological features of a run's positions."""

from collections import namedtuple

import numpy as np

from . import _native, _progress
from ._checks import float_array

Features = namedtuple("Features", ["series", "stats"])
Features.__doc__ = """The per-step entropy series (nats, one per step) and its statistics (a dict
keyed by the runs table's column names: mean_entropy, ..., acf1_entropy, plus steps)."""


def entropy(points, infinite_bar="cap", round=None, threads=0, progress=False):
    """H0 Vietoris-Rips persistent entropy (nats) of planar point clouds.

    points: one cloud as an (n, 2) array -> a float; a batch of clouds of the same size as a
        (clouds, n, 2) array (or a list of (n, 2) arrays) -> a float64 array of shape (clouds,).
    infinite_bar: "cap" (the paper's: the infinite bar is capped at the cloud's diameter) or
        "drop".
    round: decimals to round each entropy to (numpy's rule), None for full precision (the
        `toposafe entropy` command's default; the paper's features use 4).
    threads: worker threads for a batch (0 = one per CPU); results do not depend on it.

    >>> import toposafe
    >>> round(toposafe.entropy([[0, 0], [1, 0]]), 6)  # two equal bars: ln 2
    0.693147
    """
    arr = float_array(points, "points", ndim=(2, 3))
    single = arr.ndim == 2
    if single:
        if arr.shape[-1] != 2:
            raise ValueError(f"points: shape {arr.shape}; expected (n, 2)")
        if arr.shape[0] == 0:
            raise ValueError("points: an empty cloud; expected at least one point")
        arr = arr[np.newaxis]
    out = _progress.run(
        progress,
        lambda cb: _native.entropy_batch(arr, infinite_bar, round, threads, cb),
    )
    return float(out[0]) if single else out


def features(positions, infinite_bar="cap", round=4):
    """The paper's topological features of one run: the per-step persistent entropy of the
    agents' positions and its statistics, as `toposafe features` computes them from a
    positions file (default: 4 decimals per step, as the paper).

    positions: a (steps, agents, 2) array (x, y in metres), e.g. one of `simulate`'s positions.
    Returns Features(series, stats).

    >>> import numpy as np, toposafe
    >>> f = toposafe.features(np.array([[[0, 0], [1, 0]], [[0, 0], [2, 0]]]))
    >>> f.series.tolist(), f.stats["mean_entropy"]
    ([0.6931, 0.6931], 0.6931)
    """
    arr = float_array(positions, "positions", ndim=3)
    series, stats = _native.features(arr, infinite_bar, round)
    return Features(series, stats)
