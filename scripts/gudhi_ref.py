#!/usr/bin/env python3
"""Reference values from the real peers for the `topo` crate's tests (venv `peers`).

  gudhi_ref.py entropy CLOUDS.csv   # CSV `cloud,x,y` -> one CSV row per cloud (order of first appearance):
      cloud,n,diameter,deaths,pe_paper,pe_npsum,pe_drop,pe_paper_round4
    deaths    finite H0 deaths from gudhi (RipsComplex + persistence(), min_persistence 0), ';'-joined repr
    pe_paper  the paper's computation (utilsTopological.py): diameter = max of scipy distance_matrix,
              RipsComplex(max_edge_length=diameter), infinite death replaced by the diameter,
              L = Python builtin sum of the lengths, PE = -np.sum(p * np.log(p)), unrounded
    pe_npsum  the same with L = np.sum(lengths) (how the shared fixtures' unrounded column was made)
    pe_drop   infinite bar removed (gudhi.representations.DiagramSelector), builtin sum as the paper
    pe_paper_round4  round(pe_paper, 4) as the paper (numpy rounding of an np.float64)
  gudhi_ref.py stats SERIES.csv     # CSV `series,value` -> JSON lines of numpy/scipy/statsmodels statistics
      computed as getdataset_TopologicalFeatures.py does (mean, np.median, std, scipy iqr, np.percentile,
      scipy kurtosis/skew defaults, statsmodels acf(x, nlags=1)[1]).
The bench script scripts/bench_entropy.py imports paper_diagram / entropy_of from here.
Floats are printed with repr (shortest round trip); NaN as `nan`.
"""
import csv
import json
import sys
import warnings

import numpy as np


def read_groups(path, key, cols):
    groups = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            groups.setdefault(row[key], []).append([float(row[c]) for c in cols])
    return groups


def paper_diagram(points):
    import gudhi
    from scipy.spatial import distance_matrix

    maxd = float(np.max(distance_matrix(points, points)))
    tree = gudhi.RipsComplex(points=points, max_edge_length=maxd).create_simplex_tree()
    tree.persistence()
    return maxd, tree.persistence_intervals_in_dimension(0)


def entropy_of(diagram, total_sum):
    lengths = [bar[1] - bar[0] for bar in diagram]
    if not lengths:  # gudhi 3.11 gives no H0 bar at all for a single point
        return float("nan")
    with np.errstate(all="ignore"):
        total = total_sum(lengths)
        p = lengths / total
        return -np.sum(p * np.log(p))


def cmd_entropy(path):
    from gudhi.representations import DiagramSelector

    out = csv.writer(sys.stdout, lineterminator="\n")
    out.writerow(["cloud", "n", "diameter", "deaths", "pe_paper", "pe_npsum", "pe_drop", "pe_paper_round4"])
    for cloud, pts in read_groups(path, "cloud", ["x", "y"]).items():
        points = np.array(pts, dtype=np.float64)
        maxd, diag = paper_diagram(points)
        deaths = ";".join(repr(float(d)) for d in diag[:, 1] if np.isfinite(d))
        finite = DiagramSelector(use=True).fit_transform([diag.copy()])[0]
        capped = diag.copy()
        capped[np.isinf(capped)] = maxd
        pe_paper = entropy_of(capped, sum)
        pe_npsum = entropy_of(capped, np.sum)
        pe_drop = entropy_of(finite, sum) if len(finite) else float("nan")
        out.writerow([cloud, len(pts), repr(maxd), deaths, repr(float(pe_paper)), repr(float(pe_npsum)),
                      repr(float(pe_drop)), repr(float(round(pe_paper, 4)))])


def series_stats(x):
    """The statistics of one entropy series as getdataset_TopologicalFeatures.py computes them."""
    from scipy.stats import iqr, kurtosis, skew
    from statsmodels.tsa.stattools import acf

    return {
        "mean": x.mean(),
        "median": np.median(x),
        "std": x.std(),
        "iqr": iqr(x),
        "range": np.abs(np.max(x) - np.min(x)),
        "p10": np.percentile(x, 10),
        "p25": np.percentile(x, 25),
        "p75": np.percentile(x, 75),
        "p90": np.percentile(x, 90),
        "kurtosis": kurtosis(x),
        "skewness": skew(x),
        "acf1": acf(x, nlags=1)[1],
    }


def cmd_stats(path):
    warnings.simplefilter("ignore")
    for name, vals in read_groups(path, "series", ["value"]).items():
        x = np.array([v[0] for v in vals], dtype=np.float64)
        res = {"series": name, "steps": len(x), **series_stats(x)}
        print(json.dumps({k: (repr(float(v)) if k not in ("series", "steps") else v) for k, v in res.items()}))


if __name__ == "__main__":
    mode = sys.argv[1]
    if mode == "entropy":
        cmd_entropy(sys.argv[2])
    elif mode == "stats":
        cmd_stats(sys.argv[2])
    else:
        sys.exit(f"unknown mode {mode}")
