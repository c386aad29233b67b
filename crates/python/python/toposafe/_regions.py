"""The adjustable RBF-SVM, safety regions (probabilistic scaling, conformal prediction) and the
train / test / calibration split of a runs table.

Convention everywhere: +1 = the good outcome (safe / efficient / compliant), -1 the bad one; a
score is larger for more confidently +1; a region is {x : score(x) > rho}."""

from collections import namedtuple

import numpy as np
import pandas as pd

from . import _native
from ._checks import Params, pm1, table

Part = namedtuple("Part", ["X", "y", "run_ids"])
Split = namedtuple("Split", ["feature_names", "train", "test", "calib"])
Split.__doc__ = """The three parts of a runs table; each is Part(X: DataFrame, y: +1 / -1 int8
array, run_ids: the seeds of its rows)."""


def load_split(dataset, label, features="topological", seed=None, split_dir=None, stratify=False):
    """The train / test / calibration parts of a runs table (runs.csv or the paper's
    dataset.csv) exactly as `toposafe regions --dataset ... --label ... --features ...` loads
    them: the 40/10/50 split drawn with `seed` (optionally stratified), or the paper's split
    files in `split_dir`.

    label: "safe" (+1 = no collision), "efficient" (+1 = no deadlock) or "compliant" (both).
    features: "topological", "topological-extended" or "behavior".
    """
    names, parts = _native.load_split(
        str(dataset), None if split_dir is None else str(split_dir), seed, stratify, label, features
    )
    built = {
        name: Part(pd.DataFrame(x, columns=names), y, ids) for name, (x, y, ids) in parts
    }
    return Split(names, built["train"], built["test"], built["calib"])


class AdjustableSVM(Params):
    """The paper's adjustable RBF-SVM (libsvm's SMO, as scikit-learn's SVC): kernel width sigma
    (gamma = 1 / (2 sigma^2)), C+ = eta (1 - tau) for the good class and C- = eta tau for the
    bad one. With C and gamma given it is the plain SVC (class weights weight_pos, weight_neg).

    >>> import numpy as np, toposafe
    >>> X = np.linspace(0, 1, 40).reshape(-1, 1)
    >>> svm = toposafe.AdjustableSVM().fit(X, np.where(X[:, 0] > 0.5, 1, -1))
    >>> svm.predict([[0.95], [0.05]]).tolist()
    [1, -1]
    """

    _PARAMS = ("sigma", "eta", "tau", "C", "gamma", "weight_pos", "weight_neg", "tol", "cache_mb")

    def __init__(self, sigma=0.5, eta=0.3, tau=0.5, C=None, gamma=None, weight_pos=1.0,
                 weight_neg=1.0, tol=1e-3, cache_mb=200.0):
        self.sigma = sigma
        self.eta = eta
        self.tau = tau
        self.C = C
        self.gamma = gamma
        self.weight_pos = weight_pos
        self.weight_neg = weight_neg
        self.tol = tol
        self.cache_mb = cache_mb


    def fit(self, X, y):
        m, names = table(X)
        labels = pm1(y, n=m.shape[0])
        c = None if self.C is None else float(self.C)
        g = None if self.gamma is None else float(self.gamma)
        self.model_ = _native.KernelModel.fit(
            m, labels, names, float(self.sigma), float(self.eta), float(self.tau), c, g,
            float(self.weight_pos), float(self.weight_neg), float(self.tol), float(self.cache_mb),
        )
        self.feature_names_in_ = np.array(names, dtype=object)
        self.n_features_in_ = len(names)
        self.classes_ = np.array([-1, 1])
        return self

    @classmethod
    def from_paper(cls, params_json):
        """The paper's exported SVM (`<exp>_svm_params.json` with `<exp>_train_alpha.csv`)."""
        svm = cls()
        svm._set_model(_native.KernelModel.load_paper(str(params_json)))
        return svm

    @classmethod
    def from_json(cls, text):
        """A model saved by `to_json` (or a `toposafe regions` model.json)."""
        import json

        try:
            d = json.loads(text)
        except ValueError as e:
            raise ValueError(f"model JSON: {e}") from None
        if isinstance(d, dict) and "model" in d:  # a `toposafe regions` model.json
            text = json.dumps(d["model"])
        svm = cls()
        svm._set_model(_native.KernelModel.from_json(text))
        return svm

    def _set_model(self, model):
        self.model_ = model
        self.feature_names_in_ = np.array(model.feature_names, dtype=object)
        self.n_features_in_ = len(model.feature_names)
        self.classes_ = np.array([-1, 1])

    def to_json(self):
        return self._native_model().to_json()

    def _native_model(self):
        if not hasattr(self, "model_"):
            raise ValueError("this AdjustableSVM is not fitted yet; call fit(X, y) first")
        return self.model_

    def decision_function(self, X):
        """Scores (larger = more confidently +1) of the rows of X."""
        model = self._native_model()
        m, _ = table(X, columns=list(model.feature_names))
        return model.decision_function(m)

    def predict(self, X):
        """+1 where the score is > 0 (the classic region), else -1."""
        return np.where(self.decision_function(X) > 0, 1, -1)

    @property
    def n_support_(self):
        return self._native_model().n_support


class SafetyRegion(Params):
    """A safety region S = {x : score(x) > rho} of a fitted classifier with rho calibrated so
    that the rate of bad outcomes inside is at most epsilon: "ps" (probabilistic scaling; the
    guarantee holds with probability 1 - delta over the calibration draw), "cp" (conformal
    prediction; in expectation) or "classic" (rho = 0, no guarantee). compat="paper" uses the
    paper's PS index and numpy CP quantile (no guarantee).

    classifier: an object with decision_function(X) (e.g. a fitted AdjustableSVM).
    """

    _PARAMS = ("classifier", "method", "epsilon", "delta", "compat")

    def __init__(self, classifier, method="ps", epsilon=0.1, delta=1e-6, compat=None):
        self.classifier = classifier
        self.method = method
        self.epsilon = epsilon
        self.delta = delta
        self.compat = compat


    def calibrate(self, X, y):
        """Sets rho_ from the calibration part (X, y); returns self."""
        scores = np.ascontiguousarray(self.classifier.decision_function(X), dtype=np.float64)
        labels = pm1(y, n=scores.shape[0])
        c = _native.calibrate(
            scores, labels, self.method, self.compat or "correct", float(self.epsilon), float(self.delta)
        )
        self.rho_ = c["rho"]
        self.calibration_ = c
        return self

    fit = calibrate

    def _check_calibrated(self):
        if not hasattr(self, "rho_"):
            raise ValueError("this SafetyRegion is not calibrated yet; call calibrate(X, y) first")

    def decision_function(self, X):
        """score(x) - rho: > 0 inside the region."""
        self._check_calibrated()
        return self.classifier.decision_function(X) - self.rho_

    def predict(self, X):
        """+1 inside the region (score > rho), else -1."""
        self._check_calibrated()
        return np.where(self.classifier.decision_function(X) > self.rho_, 1, -1)

    def evaluate(self, X, y):
        """Counts on a test part with +1 (the good outcome) as the positive class and 'inside'
        as the positive prediction: TP (good, inside), FP (bad, inside), TN, FN, and the rate of
        bad outcomes inside the region (FP / n, what epsilon bounds)."""
        inside = np.ascontiguousarray(self.predict(X) == 1)
        labels = pm1(y, n=inside.shape[0])
        counts = _native.confusion(labels, inside)
        counts["bad_inside_rate"] = counts["FP"] / len(labels)
        return counts
