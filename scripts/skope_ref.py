#!/usr/bin/env python3
"""Reference runs of scikit-learn 1.3.0 trees and skope-rules 1.0.1 for the Rust tests and bench.

Run with the `xai` venv (numpy 1.25.1, scikit-learn 1.3.0, pandas, skope-rules 1.0.1, six).
skope-rules 1.0.1 does not import on this stack as shipped; `load_skope_rules` installs runtime
shims (same approach as the reference tooling's xai_ref.py; no package file is modified).

Input CSV: header row, feature columns, and a 0/1 column `y` (1 = the target class).

  cart   --data D.csv --criterion gini|squared_error [--max-depth K] [--seed S]
         -> JSON {feature, threshold, left, right, n_node_samples} of the fitted tree
  fit    --train T.csv [--test U.csv] [--oob fixed|pypi] [--seed 12] [--n-estimators 10]
         [--precision-min .5] [--recall-min .01] [--max-depth-duplication K]
         -> JSON {rules: [[rule, precision, recall, n]], test_pred: [...]}
  search --train T.csv [--test U.csv] [--oob ...] [--seed 12] [--search-seed 25]
         -> the paper's RandomizedSearchCV, then the refit model (same JSON + best_params, cv)
"""
import argparse
import collections
import collections.abc
import inspect
import json
import sys
import time
import types
import warnings

import numpy as np
import pandas as pd

warnings.filterwarnings("ignore")


def load_skope_rules(oob_mode):
    """skrules.SkopeRules with shims; oob_mode 'fixed' = true OOB masks, 'pypi' = rows n-1-i."""
    if not hasattr(collections, "Iterable"):
        collections.Iterable = collections.abc.Iterable
    import sklearn.externals
    try:
        import sklearn.externals.six  # noqa: F401
    except ImportError:
        try:
            import six as six_mod
        except ImportError:
            six_mod = types.ModuleType("six")
            six_mod.string_types = (str,)
        sys.modules["sklearn.externals.six"] = six_mod
        sklearn.externals.six = six_mod
    import skrules.skope_rules as srmod
    from sklearn.ensemble import BaggingClassifier, BaggingRegressor

    def indices_to_mask(indices, n):
        m = np.zeros(n, dtype=bool)
        m[np.asarray(indices, dtype=int)] = True
        return m

    def make_factory(cls):
        key = ("estimator" if "estimator" in inspect.signature(cls.__init__).parameters
               else "base_estimator")

        class MaskedSamples(cls):
            @property
            def estimators_samples_(self):
                return [indices_to_mask(i, self._n_samples) for i in super().estimators_samples_]

        target = MaskedSamples if oob_mode == "fixed" else cls

        def factory(base_estimator=None, **kw):
            return target(**{key: base_estimator}, **kw)
        return factory

    srmod.BaggingClassifier = make_factory(BaggingClassifier)
    srmod.BaggingRegressor = make_factory(BaggingRegressor)
    # fit() iterates `set(rules_from_tree)`, whose order follows PYTHONHASHSEED; rules tied in
    # (precision, recall) are then ordered (and de-duplicated) differently from run to run.
    # An insertion-ordered "set" (root-to-leaf paths, left first) makes the run deterministic and
    # is the order the Rust port uses. Its other uses (comparing class sets) are unaffected.
    srmod.set = lambda items=(): list(dict.fromkeys(items))
    return srmod.SkopeRules


PAPER_GRID = {"n_estimators": [10, 50, 100],
              "max_depth_duplication": [2, 3, 5, 7],
              "precision_min": [0.5, 0.6, 0.7, 0.8, 0.9]}


# A small grid for fast parity tests (same sampler and CV as the paper's search).
SMALL_GRID = {"n_estimators": [5, 10],
              "max_depth_duplication": [2, 3],
              "precision_min": [0.5, 0.6, 0.7]}


def read(path):
    df = pd.read_csv(path)
    y = df.pop("y").to_numpy().astype(int)
    return df, y


def cmd_cart(a):
    from sklearn.tree import DecisionTreeClassifier, DecisionTreeRegressor
    X, y = read(a.data)
    cls = DecisionTreeClassifier if a.criterion == "gini" else DecisionTreeRegressor
    t = cls(criterion=a.criterion, max_depth=a.max_depth, random_state=a.seed)
    t.fit(X.to_numpy(), y if a.criterion == "gini" else y.astype(float))
    tr = t.tree_
    print(json.dumps({"feature": tr.feature.tolist(),
                      "threshold": [repr(float(t)) for t in tr.threshold],
                      "left": tr.children_left.tolist(), "right": tr.children_right.tolist(),
                      "n_node_samples": tr.n_node_samples.tolist()}))


def model_json(model, X_test):
    # floats as repr strings: JSON readers need not round-trip doubles exactly
    out = {"rules": [[r, repr(float(p[0])), repr(float(p[1])), int(p[2])] for r, p in model.rules_]}
    if X_test is not None:
        out["test_pred"] = model.predict(X_test.to_numpy()).astype(int).tolist()
    return out


def cmd_fit(a):
    SkopeRules = load_skope_rules(a.oob)
    X, y = read(a.train)
    X_test = read(a.test)[0] if a.test else None
    m = SkopeRules(feature_names=list(X.columns), random_state=a.seed,
                   n_estimators=a.n_estimators, precision_min=a.precision_min,
                   recall_min=a.recall_min, max_depth=a.max_depth,
                   max_depth_duplication=a.max_depth_duplication)
    t0 = time.perf_counter()
    m.fit(X, y)
    out = model_json(m, X_test)
    out["seconds"] = time.perf_counter() - t0
    print(json.dumps(out))


def cmd_search(a):
    from sklearn.model_selection import RandomizedSearchCV
    SkopeRules = load_skope_rules(a.oob)
    X, y = read(a.train)
    if a.flip:
        y = 1 - y
    X_test = read(a.test)[0] if a.test else None
    t0 = time.perf_counter()
    base = SkopeRules(feature_names=list(X.columns), random_state=a.seed)
    grid = PAPER_GRID if a.grid == "paper" else SMALL_GRID
    search = RandomizedSearchCV(base, grid, n_iter=a.n_iter, cv=5, scoring="f1",
                                return_train_score=True, random_state=a.search_seed)
    search.fit(X, y)
    model = SkopeRules(feature_names=list(X.columns), random_state=a.seed)
    model.set_params(**search.best_params_)
    model.fit(X, y)
    out = model_json(model, X_test)
    out["seconds"] = time.perf_counter() - t0
    out["best_params"] = search.best_params_
    out["cv_params"] = [dict(p) for p in search.cv_results_["params"]]
    out["cv_mean_f1"] = [repr(float(v)) for v in search.cv_results_["mean_test_score"]]
    print(json.dumps(out))


def main():
    ap = argparse.ArgumentParser()
    sub = ap.add_subparsers(dest="cmd", required=True)
    c = sub.add_parser("cart")
    c.add_argument("--data", required=True)
    c.add_argument("--criterion", default="gini")
    c.add_argument("--max-depth", type=int, default=None)
    c.add_argument("--seed", type=int, default=0)
    for name in ("fit", "search"):
        f = sub.add_parser(name)
        f.add_argument("--train", required=True)
        f.add_argument("--test")
        f.add_argument("--oob", choices=["fixed", "pypi"], default="fixed")
        f.add_argument("--seed", type=int, default=12)
        f.add_argument("--search-seed", type=int, default=25)
        f.add_argument("--n-estimators", type=int, default=10)
        f.add_argument("--precision-min", type=float, default=0.5)
        f.add_argument("--recall-min", type=float, default=0.01)
        f.add_argument("--max-depth", type=int, default=3)
        f.add_argument("--max-depth-duplication", type=int, default=None)
        f.add_argument("--grid", choices=["paper", "small"], default="paper")
        f.add_argument("--n-iter", type=int, default=10)
        f.add_argument("--flip", action="store_true", help="target class = y == 0")
    a = ap.parse_args()
    {"cart": cmd_cart, "fit": cmd_fit, "search": cmd_search}[a.cmd](a)


if __name__ == "__main__":
    main()
