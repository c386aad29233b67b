#!/usr/bin/env python3
"""Times scikit-learn SVC(C=0.15, gamma=2) fit + calibration (PS 0-based index r = ceil(eps n/2),
CP numpy quantile) on the paper's collision split; the peer of crates/safety/examples/bench_regions.rs.
usage: sklearn_bench_regions.py SPLIT_DIR REPEATS"""
import math
import sys
import time

import numpy as np
import pandas as pd
from sklearn.svm import SVC

FEATURES = ["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"]


def labels(count):
    # the paper's mapping (count > 1 -> -1), as the Rust side uses with LabelMapping::Paper
    return np.where(count > 1, -1, 1)


def main():
    d, repeats = sys.argv[1], int(sys.argv[2])
    train, calib = pd.read_csv(f"{d}/train.csv"), pd.read_csv(f"{d}/calib.csv")
    xt, yt = train[FEATURES].to_numpy(), labels(train["output"].to_numpy())
    xc, yc = calib[FEATURES].to_numpy(), labels(calib["output"].to_numpy())
    eps = 0.1
    times, fits = [], []
    for _ in range(repeats):
        t = time.perf_counter()
        m = SVC(C=0.15, kernel="rbf", gamma=2.0).fit(xt, yt)
        fit = time.perf_counter() - t
        s = m.decision_function(xc)
        bad = np.sort(s[yc == -1])[::-1]
        rho_ps = bad[math.ceil(eps * len(s) * 0.5)]
        n = len(s)
        rho_cp = abs(np.quantile(-yc * s, math.ceil((n + 1) * (1 - eps)) / n))
        times.append(time.perf_counter() - t)
        fits.append(fit)
    print(
        f"sklearn  fit+calibrate median {np.median(times):.4f} s min {min(times):.4f} s (fit {np.median(fits):.4f} s) "
        f"over {repeats}; rho_ps {rho_ps:.5f} rho_cp {rho_cp:.5f}"
    )


if __name__ == "__main__":
    main()
