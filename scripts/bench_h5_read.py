#!/usr/bin/env python3
"""The peer side of scripts/bench_h5_read.sh: h5py (libhdf5) reads every run's poses and
collisions / deadlocks of a navground data.h5 and keeps (x, y) as float64, as toposafe's reader
does; prints the time of the read alone."""
import sys
import time

import h5py
import numpy as np

t = time.perf_counter()
values, checksum = 0, 0.0
with h5py.File(sys.argv[1], "r") as f:
    groups = sorted((k for k in f if k.startswith("run_")), key=lambda k: int(k[4:]))
    for g in groups:
        grp = f[g]
        xy = np.asarray(grp["poses"])[:, :, :2].astype(np.float64)
        np.asarray(grp["collisions"])
        np.asarray(grp["deadlocks"])
        dict(grp.attrs)
        values += xy.size
        checksum += float(xy.sum())
s = time.perf_counter() - t
print(f"h5py {h5py.__version__} (libhdf5 {h5py.version.hdf5_version}): {len(groups)} runs, {values} coordinates, checksum {checksum:.6f}, {s:.3f} s")
