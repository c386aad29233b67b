#!/usr/bin/env python3
"""Reads two data.h5 recordings with navground's own reader (navground.sim.RecordedExperiment,
venv `navground070`) and compares them run by run: seeds, maximal steps, time step, final time,
poses, collisions and deadlocks must be equal (arrays bit for bit).

  navground_compare_recordings.py A.h5 B.h5
Prints `identical: N runs` and exits 0, or the first difference and exits 1."""
import sys
import warnings

import numpy as np

warnings.simplefilter("ignore")
import navground.sim as sim  # noqa: E402

a, b = (sim.RecordedExperiment(p) for p in sys.argv[1:3])
if sorted(a.runs) != sorted(b.runs):
    sys.exit(f"run indices differ: {sorted(a.runs)} vs {sorted(b.runs)}")
for k in sorted(a.runs):
    ra, rb = a.runs[k], b.runs[k]
    for name in ["seed", "maximal_steps", "time_step", "final_sim_time", "recorded_steps"]:
        if getattr(ra, name) != getattr(rb, name):
            sys.exit(f"run {k}: {name} {getattr(ra, name)} vs {getattr(rb, name)}")
    for name in ["poses", "collisions", "deadlocks"]:
        x, y = np.asarray(getattr(ra, name)), np.asarray(getattr(rb, name))
        if x.shape != y.shape or x.dtype != y.dtype or x.tobytes() != y.tobytes():
            sys.exit(f"run {k}: {name} differ ({x.shape} {x.dtype} vs {y.shape} {y.dtype})")
print(f"identical: {len(a.runs)} runs")
