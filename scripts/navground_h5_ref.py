#!/usr/bin/env python3
"""Reference values for `toposafe import navground`, computed from navground's own data.h5 by the
real peers (venv `peers`: h5py, gudhi, numpy, scipy, statsmodels, pyyaml).

  navground_h5_ref.py runs DATA.h5 PARAM,PARAM,...   # one CSV row per run group, in run order:
      group,seed,<params>,steps,collisions,deadlocks,mean,median,std,iqr,range,p10,p25,p75,p90,
      kurtosis,skewness,acf1
    params     the first agent's behaviour property from the run's recorded world (attribute
               `world`, read by PyYAML), as float32 (navground's type), printed as repr(float)
    collisions rows of `collisions` (one record per overlapping pair per step)
    deadlocks  the paper's count: agents of `deadlocks` with 0 < t < maximal_steps * time_step - 5
    entropy    per step of `poses`: gudhi_ref.paper_diagram of (x, y) as float64, infinite bar
               capped at the diameter, builtin sum, -np.sum(p * log p), round(., 4); statistics
               by gudhi_ref.series_stats (numpy / scipy / statsmodels as the paper)
  navground_h5_ref.py fake OUT.h5 CASE   # a bad recording: CASE = agents-change (run_1 has 18
      agents, run_0 20), no-poses (run_0 has no poses), not-navground (an HDF5 file with one
      dataset `x` and no run groups)
Floats are printed with repr (shortest round trip).
"""
import csv
import os
import sys
import warnings

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import gudhi_ref  # noqa: E402


def run_groups(f):
    return sorted((k for k in f.keys() if k.startswith("run_")), key=lambda k: int(k[4:]))


def cmd_runs(path, params):
    import h5py
    import yaml

    warnings.simplefilter("ignore")
    params = [p for p in params.split(",") if p]
    out = csv.writer(sys.stdout, lineterminator="\n")
    stats_names = ["mean", "median", "std", "iqr", "range", "p10", "p25", "p75", "p90",
                   "kurtosis", "skewness", "acf1"]
    out.writerow(["group", "seed", *params, "steps", "collisions", "deadlocks", *stats_names])
    with h5py.File(path, "r") as f:
        for g in run_groups(f):
            grp = f[g]
            a = grp.attrs
            values = []
            if params:
                world = yaml.safe_load(a["world"])
                b = world["agents"][0]["behavior"]
                values = [repr(float(np.float32(b[p]))) for p in params]
            poses = np.asarray(grp["poses"])
            series = []
            for k in range(poses.shape[0]):
                pts = poses[k, :, :2].astype(np.float64)
                maxd, diag = gudhi_ref.paper_diagram(pts)
                capped = diag.copy()
                capped[np.isinf(capped)] = maxd
                series.append(round(gudhi_ref.entropy_of(capped, sum), 4))
            st = gudhi_ref.series_stats(np.array(series, dtype=np.float64))
            t_max = float(a["maximal_steps"]) * float(np.float32(a["time_step"]))
            stuck = np.asarray(grp["deadlocks"], dtype=np.float64)
            deadlocks = int(np.sum((stuck > 0) & (stuck < t_max - 5)))
            collisions = int(grp["collisions"].shape[0]) if grp["collisions"].ndim == 2 else 0
            out.writerow([g, int(a["seed"]), *values, int(a["steps"]), collisions, deadlocks,
                          *(repr(float(st[n])) for n in stats_names)])


def cmd_fake(path, case):
    import h5py

    rng = np.random.default_rng(7)
    with h5py.File(path, "w") as f:
        if case == "not-navground":
            f["x"] = np.arange(4.0)
            return
        f.attrs["experiment"] = "steps: 10\n"
        for i, agents in enumerate([20, 18 if case == "agents-change" else 20]):
            g = f.create_group(f"run_{i}")
            for k, v in [("seed", i), ("steps", 10), ("maximal_steps", 10)]:
                g.attrs[k] = np.uint32(v)
            g.attrs["time_step"] = np.float32(0.1)
            if not (case == "no-poses" and i == 0):
                g["poses"] = rng.uniform(-2, 2, (10, agents, 3)).astype(np.float32)
            g["collisions"] = np.zeros((0, 3), dtype=np.uint32)
            g["deadlocks"] = np.full(agents, -1.0, dtype=np.float32)


if __name__ == "__main__":
    if sys.argv[1] == "runs":
        cmd_runs(sys.argv[2], sys.argv[3] if len(sys.argv) > 3 else "")
    elif sys.argv[1] == "fake":
        cmd_fake(sys.argv[2], sys.argv[3])
    else:
        sys.exit(f"unknown mode {sys.argv[1]}")
