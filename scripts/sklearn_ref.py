#!/usr/bin/env python3
"""Reference decision values from scikit-learn's SVC (the peer of safety::fit_svm).

usage: sklearn_ref.py TRAIN_CSV POINTS_CSV C GAMMA W_POS W_NEG TOL
TRAIN_CSV: feature columns then `y` (+1 / -1); POINTS_CSV: the same feature columns.
Prints one decision value per point (positive = class +1), then `nsv N` on the last line.
"""
import sys

import numpy as np
import pandas as pd
from sklearn.svm import SVC


def main():
    train_csv, points_csv, c, gamma, w_pos, w_neg, tol = sys.argv[1:8]
    train = pd.read_csv(train_csv)
    points = pd.read_csv(points_csv)
    x = train.drop(columns=["y"]).to_numpy(dtype=float)
    y = train["y"].to_numpy(dtype=int)
    model = SVC(
        C=float(c),
        kernel="rbf",
        gamma=float(gamma),
        class_weight={1: float(w_pos), -1: float(w_neg)},
        tol=float(tol),
        cache_size=200,
    )
    model.fit(x, y)
    assert list(model.classes_) == [-1, 1]
    d = model.decision_function(points.to_numpy(dtype=float))
    out = [repr(float(v)) for v in d]
    out.append(f"nsv {int(model.n_support_.sum())}")
    print("\n".join(out))


if __name__ == "__main__":
    main()
