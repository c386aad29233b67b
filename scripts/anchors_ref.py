#!/usr/bin/env python3
"""Run the real anchor-exp 0.0.2.0 (AnchorTabularExplainer, as the paper called it) on given points.

Used by toposafe's tests and scripts/bench_anchors.sh as the reference peer (venv `xai`).
Output: one JSON object per line per explained point:
  {"point": i, "repeat": r, "names": [...], "precision": p, "coverage": c, "label": l, "seconds": s}

Models (the black box explained):
  box          +1 iff x0 > 200 and x1 <= 300 (the synthetic box of crates/rules/tests/anchors.rs)
  disc         +1 iff (x0-200)^2 + (x1-200)^2 < 150^2
  paper-svm    the paper's exported SVM: --svm-dir DIR --experiment EXP --method classic|ps|cp
               rho_bar(x) = b + eta sum_i alpha_i y_i exp(-|x_i - x|^2 / (2 sigma^2)), label sign(rho_bar - rho_eps)

Examples:
  $PY scripts/anchors_ref.py --train train.csv --points pts.csv --model box --threshold 0.95 --seed 0
  $PY scripts/anchors_ref.py --train train.csv --points pts.csv --model paper-svm \
      --svm-dir reference/paper-data/svm_models --experiment ExpTopologicalCollision --method cp \
      --threshold 0.5 --repeats 5
"""
import argparse
import json
import sys
import time
import warnings

import numpy as np


def read_matrix(path, features):
    with open(path) as f:
        header = f.readline().strip().split(",")
        idx = [header.index(c) for c in features]
        rows = [[float(v.split(",")[i]) if False else float(line.strip().split(",")[i]) for i in idx]
                for line in f if line.strip() for v in [line]]
    return np.array(rows, dtype=float)


def paper_svm(args, features):
    params = json.load(open("%s/%s_svm_params.json" % (args.svm_dir, args.experiment)))
    path = "%s/%s_train_alpha.csv" % (args.svm_dir, args.experiment)
    sv = read_matrix(path, features)
    ya = read_matrix(path, ["y", "alpha"])
    coef = params["eta"] * ya[:, 0] * ya[:, 1]
    gamma = 1.0 / (2.0 * params["sigma"] ** 2)
    b, rho = params["b"], params["rho_eps"][args.method]

    def predict(X):
        X = np.atleast_2d(X)
        d2 = ((X[:, None, :] - sv[None, :, :]) ** 2).sum(-1)
        return np.sign(b + np.exp(-gamma * d2) @ coef - rho).astype(int)
    return predict


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--train", required=True)
    p.add_argument("--points", required=True)
    p.add_argument("--features", default=None, help="comma list (default: all columns of --points)")
    p.add_argument("--model", choices=["box", "disc", "paper-svm"], required=True)
    p.add_argument("--svm-dir")
    p.add_argument("--experiment")
    p.add_argument("--method", default="ps")
    p.add_argument("--threshold", type=float, default=0.95)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--repeats", type=int, default=1, help="explain every point this many times")
    args = p.parse_args(argv)
    warnings.filterwarnings("ignore")
    from anchor import anchor_tabular

    with open(args.points) as f:
        cols = f.readline().strip().split(",")
    features = args.features.split(",") if args.features else cols
    Xtr = read_matrix(args.train, features)
    X = read_matrix(args.points, features)
    if args.model == "box":
        predict = lambda Z: np.where((np.atleast_2d(Z)[:, 0] > 200) & (np.atleast_2d(Z)[:, 1] <= 300), 1, -1)
    elif args.model == "disc":
        predict = lambda Z: np.where(((np.atleast_2d(Z)[:, 0] - 200) ** 2 + (np.atleast_2d(Z)[:, 1] - 200) ** 2)
                                     < 150 ** 2, 1, -1)
    else:
        predict = paper_svm(args, features)
    np.random.seed(args.seed)
    explainer = anchor_tabular.AnchorTabularExplainer([-1, 1], list(features), Xtr)
    for r in range(args.repeats):
        for i, x in enumerate(X):
            t0 = time.perf_counter()
            e = explainer.explain_instance(x, predict, threshold=args.threshold)
            dt = time.perf_counter() - t0
            print(json.dumps({"point": i, "repeat": r, "names": list(e.names()),
                              "precision": float(e.precision()), "coverage": float(e.coverage()),
                              "label": int(e.exp_map["prediction"]), "seconds": dt}))
            sys.stdout.flush()


if __name__ == "__main__":
    main()
