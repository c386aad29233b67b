"""Rules (conjunctions of `feature <= t` / `feature > t`), SkopeRules and Anchors."""

import numpy as np

from . import _native
from ._checks import Params, flags, float_array, table


class Rule:
    """A conjunction of conditions over named columns, printed in the paper's form
    (`mean_entropy > 2.9 and std_entropy <= 0.04`; the empty rule covers everything).

    >>> import pandas as pd, toposafe
    >>> r = toposafe.Rule.parse("x <= 1.5 and y > 2.5", ["x", "y"])
    >>> str(r), r.evaluate(pd.DataFrame({"x": [1, 2], "y": [3, 3]})).tolist()
    ('x <= 1.5 and y > 2.5', [True, False])
    """

    def __init__(self, native):
        self._r = native

    @classmethod
    def parse(cls, text, feature_names):
        """The rule `text` over the columns `feature_names`."""
        return cls(_native.Rule.parse(text, [str(n) for n in feature_names]))

    @property
    def feature_names(self):
        """The columns the rule is written over."""
        return self._r.feature_names

    def text(self, decimals=None):
        """The rule with thresholds at full precision, or rounded to `decimals`."""
        return self._r.text(decimals)

    def evaluate(self, X):
        """A bool array: True for the rows of X (a DataFrame with the rule's columns, or an array
        with them in `feature_names` order) the rule covers."""
        m, _ = table(X, "X", columns=self.feature_names)
        return self._r.evaluate(m)

    def __len__(self):
        return len(self._r)

    def __str__(self):
        return str(self._r)

    def __repr__(self):
        return f"Rule({str(self)!r})"

    def __eq__(self, other):
        return isinstance(other, Rule) and str(self) == str(other) and self.feature_names == other.feature_names

    def __hash__(self):
        return hash(str(self))


class SkopeRules(Params):
    """SkopeRules (skope-rules 1.0.1's algorithm, bit for bit under compat="paper"): bagged
    decision trees whose paths become rules, kept when their out-of-bag precision and recall
    reach the thresholds, deduplicated, best first.

    fit(X, y): y is the binary target, True (or 1) = the class the rules describe (e.g.
    `y == -1` for rules of collisions). compat=None uses the true out-of-bag rows; "paper" the
    PyPI build's mirrored rows (what the paper ran).

    >>> import numpy as np, pandas as pd, toposafe
    >>> X = pd.DataFrame({"x": np.arange(40.0)})
    >>> m = toposafe.SkopeRules(random_state=1).fit(X, X["x"] >= 30)
    >>> all(p >= 0.5 for _, (p, _, _) in m.rules_)
    True
    """

    def __init__(
        self,
        precision_min=0.5,
        recall_min=0.01,
        n_estimators=10,
        max_samples=0.8,
        max_depth=3,
        max_depth_duplication=None,
        max_features=1.0,
        min_samples_split=2,
        bootstrap=False,
        random_state=12,
        compat=None,
    ):
        self.precision_min = precision_min
        self.recall_min = recall_min
        self.n_estimators = n_estimators
        self.max_samples = max_samples
        self.max_depth = max_depth
        self.max_depth_duplication = max_depth_duplication
        self.max_features = max_features
        self.min_samples_split = min_samples_split
        self.bootstrap = bootstrap
        self.random_state = random_state
        self.compat = compat

    _PARAMS = (
        "precision_min", "recall_min", "n_estimators", "max_samples", "max_depth",
        "max_depth_duplication", "max_features", "min_samples_split", "bootstrap", "random_state", "compat",
    )


    def fit(self, X, y):
        m, names = table(X)
        target = flags(y, n=m.shape[0])
        depths = self.max_depth if isinstance(self.max_depth, (list, tuple)) else [self.max_depth]
        self.model_ = _native.SkopeModel.fit(
            m, target, names, float(self.precision_min), float(self.recall_min),
            int(self.n_estimators), float(self.max_samples), list(depths),
            self.max_depth_duplication,
            float(self.max_features), int(self.min_samples_split), bool(self.bootstrap),
            int(self.random_state), self.compat or "correct",
        )
        self.feature_names_in_ = np.array(names, dtype=object)
        self.rules_ = [(Rule(r), (p, rec, n)) for r, p, rec, n in self.model_.rules()]
        return self

    def _rows(self, X):
        self._check_fitted()
        return table(X, columns=list(self.feature_names_in_))[0]

    def _check_fitted(self):
        if not hasattr(self, "model_"):
            raise ValueError("this SkopeRules is not fitted yet; call fit(X, y) first")

    def decision_function(self, X):
        """skope-rules' score: the sum of the precisions of the rules covering each row."""
        rows = self._rows(X)
        return self.model_.decision_function(rows)

    def predict(self, X):
        """1 where at least one rule covers the row, else 0."""
        return (self.decision_function(X) > 0).astype(int)


class Anchor:
    """One anchor: the rule, the region's label of the point (+1 inside), its precision and
    coverage as anchor-exp estimates them, and the validity check on fresh samples (`valid`:
    the one-sided Clopper-Pearson lower bound of the precision reaches the threshold)."""

    def __init__(self, d):
        self.rule = Rule(d["rule"])
        self.label = int(d["label"])
        self.precision = d["precision"]
        self.coverage = d["coverage"]
        self.valid = bool(d["valid"])
        self.validation_samples = d.get("validation_samples")
        self.validation_precision = d.get("validation_precision")
        self.validation_lower_bound = d.get("validation_lower_bound")
        self._text = d["text"]

    def __str__(self):
        return self._text

    def __repr__(self):
        return f"Anchor({self._text!r}, label={self.label}, valid={self.valid})"


class AnchorsExplainer:
    """Anchors (anchor-exp's algorithm) for any safety region of this package: why the region
    labels a point inside (+1) or outside (-1).

    region: a calibrated SafetyRegion, or a fitted AdjustableSVM (its classic region, score > 0).
    X_train: the rows the samples are drawn from (the region's training part).
    threshold, beam_size, grid ("quartiles", "deciles" or a number of quantiles): default as
    `toposafe rules anchors` (threshold 0.95, 20 quantiles for up to 6 features, else deciles);
    compat="paper" uses the paper's settings. seed: the RNG seed (point i uses stream (seed, i)).
    """

    def __init__(self, region, X_train, threshold=None, beam_size=None, grid=None, compat=None, seed=0):
        from ._regions import AdjustableSVM, SafetyRegion

        if isinstance(region, SafetyRegion):
            region._check_calibrated()
            self._model, self._rho = region.classifier._native_model(), region.rho_
        elif isinstance(region, AdjustableSVM):
            self._model, self._rho = region._native_model(), 0.0
        else:
            raise TypeError(
                f"region: {type(region).__name__}; expected a toposafe SafetyRegion or AdjustableSVM"
            )
        self.feature_names = list(self._model.feature_names)
        m, _ = table(X_train, "X_train", columns=self.feature_names)
        g = None if grid is None else str(grid)
        self._explainer = _native.Explainer(m, self.feature_names, threshold, beam_size, g, compat or "correct")
        self.seed = int(seed)

    def explain(self, x, index=0):
        """The Anchor of one point `x` (a Series / dict with the feature columns, or a 1-D array in
        `feature_names` order); `index` selects the RNG stream."""
        if hasattr(x, "keys"):
            x = [x[n] for n in self.feature_names]
        point = float_array(x, "x", ndim=1)
        if point.shape[0] != len(self.feature_names):
            raise ValueError(f"x: {point.shape[0]} values; expected {len(self.feature_names)} ({', '.join(self.feature_names)})")
        if not np.isfinite(point).all():
            raise ValueError("x: not finite; expected finite feature values")
        return Anchor(self._explainer.explain(self._model, self._rho, point, self.seed, int(index)))
