"""Held-out calibration of P(compliant | sigma, eta, tau) models, for the design surrogate's choice
(docs/design.md): toposafe's kernel surrogate (crates/pipeline/examples/surrogate_calibration.rs,
run by this script in the same invocation) against scikit-learn's SVC with Platt scaling (the
project's SVM family), a Gaussian-process classifier and gradient boosting (isotonic-calibrated),
fitted on the same training runs, scored on the same held-out runs: mean log loss and Brier score
(lower is better), and the fit time.

usage: target/pyenv/peers/bin/python scripts/surrogate_calibration.py TRAIN_RUNS_CSV TEST_RUNS_CSV SIGMA_MAX
"""

import subprocess
import sys
import time

import numpy as np
import pandas as pd
from sklearn.calibration import CalibratedClassifierCV
from sklearn.ensemble import HistGradientBoostingClassifier
from sklearn.gaussian_process import GaussianProcessClassifier
from sklearn.gaussian_process.kernels import RBF, ConstantKernel
from sklearn.metrics import brier_score_loss, log_loss
from sklearn.svm import SVC


def load(path, sigma_max):
    d = pd.read_csv(path)
    x = np.column_stack([d.safety_margin / sigma_max, d.eta, d.tau])
    y = ((d.collisions == 0) & (d.deadlocks == 0)).astype(int).to_numpy()
    return x, y


def main():
    train, test, sigma_max = sys.argv[1], sys.argv[2], float(sys.argv[3])
    xt, yt = load(train, sigma_max)
    xv, yv = load(test, sigma_max)
    out = subprocess.run(
        ["target/release/examples/surrogate_calibration", train, test, str(sigma_max)],
        capture_output=True, text=True, check=True,
    ).stdout
    print("model,log_loss,brier,fit_seconds")
    print(out.strip())
    models = {
        "sklearn_svc_platt": SVC(kernel="rbf", C=1.0, gamma="scale", probability=True, random_state=0),
        "sklearn_gaussian_process": GaussianProcessClassifier(
            ConstantKernel(1.0) * RBF([0.2, 0.2, 0.2]), random_state=0
        ),
        "sklearn_gradient_boosting_isotonic": CalibratedClassifierCV(
            HistGradientBoostingClassifier(random_state=0), method="isotonic", cv=5
        ),
    }
    for name, m in models.items():
        t = time.perf_counter()
        m.fit(xt, yt)
        secs = time.perf_counter() - t
        p = np.clip(m.predict_proba(xv)[:, 1], 1e-15, 1 - 1e-15)
        print(f"{name},{log_loss(yv, p):.4f},{brier_score_loss(yv, p):.4f},{secs:.2f}")
    base = np.full(len(yv), yt.mean())
    print(f"constant_rate,{log_loss(yv, base):.4f},{brier_score_loss(yv, base):.4f},0")


if __name__ == "__main__":
    main()
