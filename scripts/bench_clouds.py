"""The entropy benchmarks' input: robot-like clouds of 20 float32 positions in a 4 x 4 m square
(seed 2025), and their `cloud,x,y` CSV for `toposafe entropy` / the topo criterion bench. Shared by
scripts/bench_entropy.py (gudhi, venv peers) and scripts/bench_entropy_peers.py (ripser.py and
giotto-ph, venv entropy); numpy only."""
import pathlib

import numpy as np


def write_clouds(n, path):
    """n clouds as a (n, 20, 2) float32 array, also written to `path` (shortest round-trip)."""
    pts = np.random.default_rng(2025).uniform(-2.0, 2.0, size=(n, 20, 2)).astype(np.float32)
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as f:
        f.write("cloud,x,y\n")
        for i, cloud in enumerate(pts):
            for x, y in cloud:
                f.write(f"c{i},{float(x)!r},{float(y)!r}\n")
    return pts
