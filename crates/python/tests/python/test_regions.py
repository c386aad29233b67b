"""AdjustableSVM and SafetyRegion against `toposafe regions` on the same runs table and split
(identical thresholds and counts) and against scikit-learn's SVC (decision values within the
tolerance of crates/safety/tests/sklearn_parity.rs: 3e-3 at tol 1e-3)."""

import json

import numpy as np
import pandas as pd
import pytest

import toposafe


@pytest.fixture(scope="module")
def split(sim_runs):
    return toposafe.load_split(sim_runs, label="safe", seed=1)


@pytest.fixture(scope="module")
def cli_regions(cli, sim_runs, tmp_path_factory):
    out = tmp_path_factory.mktemp("regions") / "r"
    cli("regions", "--dataset", sim_runs, "--label", "safe", "--seed", 1, "--out", out)
    metrics = pd.read_csv(out / "metrics.csv").set_index("method")
    return json.loads((out / "regions.json").read_text()), metrics, (out / "model.json").read_text()


def test_split_has_both_classes_and_the_cli_sizes(split, cli_regions):
    regions, _, _ = cli_regions
    assert split.feature_names == ["mean_entropy", "median_entropy", "std_entropy", "iqr_entropy"]
    assert (len(split.train.y), len(split.test.y), len(split.calib.y)) == (
        regions["n_train"], regions["n_test"], regions["n_calib"])
    assert set(np.unique(split.train.y)) == {-1, 1}


def test_same_model_thresholds_and_counts_as_the_cli(split, cli_regions):
    regions, metrics, model_json = cli_regions
    svm = toposafe.AdjustableSVM().fit(split.train.X, split.train.y)
    theirs = toposafe.AdjustableSVM.from_json(model_json)
    assert np.array_equal(svm.decision_function(split.test.X), theirs.decision_function(split.test.X))
    for method in ("classic", "ps", "cp"):
        region = toposafe.SafetyRegion(svm, method=method, epsilon=0.1, delta=1e-6)
        region.calibrate(split.calib.X, split.calib.y)
        if method != "classic":
            assert region.rho_ == regions[method]["rho_eps"], method
        counts = region.evaluate(split.test.X, split.test.y)
        row = metrics.loc[method]
        assert [counts[k] for k in ("TP", "FP", "TN", "FN")] == [row[k] for k in ("TP", "FP", "TN", "FN")], method


def test_decision_values_match_sklearn(split):
    from sklearn.svm import SVC

    svm = toposafe.AdjustableSVM(sigma=0.5, eta=0.3, tau=0.5).fit(split.train.X, split.train.y)
    sk = SVC(C=0.3, gamma=2.0, kernel="rbf", class_weight={1: 0.5, -1: 0.5}, tol=1e-3)
    sk.fit(split.train.X.to_numpy(), split.train.y)
    assert list(sk.classes_) == [-1, 1]
    diff = np.abs(svm.decision_function(split.test.X) - sk.decision_function(split.test.X.to_numpy()))
    assert diff.max() <= 3e-3, diff.max()
    plain = toposafe.AdjustableSVM(C=0.3, gamma=2.0, weight_pos=0.5, weight_neg=0.5).fit(split.train.X, split.train.y)
    assert np.abs(plain.decision_function(split.test.X) - svm.decision_function(split.test.X)).max() <= 1e-12


def test_estimator_shape(split):
    svm = toposafe.AdjustableSVM(sigma=0.7)
    assert svm.get_params()["sigma"] == 0.7
    assert svm.set_params(eta=0.4) is svm and svm.eta == 0.4
    svm.fit(split.train.X, split.train.y)
    assert list(svm.feature_names_in_) == split.feature_names and svm.n_support_ > 0
    assert set(np.unique(svm.predict(split.test.X))) <= {-1, 1}
    # Columns are taken by name, whatever their order in the frame.
    shuffled = split.test.X[split.feature_names[::-1]]
    assert np.array_equal(svm.decision_function(shuffled), svm.decision_function(split.test.X))
    region = toposafe.SafetyRegion(svm, method="cp").calibrate(split.calib.X, split.calib.y)
    inside = region.predict(split.test.X) == 1
    assert np.array_equal(inside, region.decision_function(split.test.X) > 0)


def test_bad_inputs(split):
    X, y = split.train.X, split.train.y
    with pytest.raises(ValueError, match=r"y: label 3 is 0; expected \+1"):
        toposafe.AdjustableSVM().fit(X, np.where(np.arange(len(y)) == 3, 0, y))
    with pytest.raises(ValueError, match="y: 5 labels for"):
        toposafe.AdjustableSVM().fit(X, y[:5])
    with pytest.raises(ValueError, match="expected rows of both classes"):
        toposafe.AdjustableSVM().fit(X, np.ones(len(y), dtype=int))
    bad = X.copy()
    bad.iloc[2, 1] = np.nan
    with pytest.raises(ValueError, match="X: row 2, column 'median_entropy' is nan; expected a finite number"):
        toposafe.AdjustableSVM().fit(bad, y)
    with pytest.raises(TypeError, match="dtype"):
        toposafe.AdjustableSVM().fit(np.array([["a"], ["b"]]), [1, -1])
    with pytest.raises(ValueError, match="X: no rows"):
        toposafe.AdjustableSVM().fit(X.iloc[:0], y[:0])
    with pytest.raises(ValueError, match="sigma"):
        toposafe.AdjustableSVM(sigma=-1).fit(X, y)
    with pytest.raises(ValueError, match="not fitted yet"):
        toposafe.AdjustableSVM().predict(X)
    svm = toposafe.AdjustableSVM().fit(X, y)
    with pytest.raises(ValueError, match="X: no column 'mean_entropy'"):
        svm.predict(X.rename(columns={"mean_entropy": "m"}))
    with pytest.raises(ValueError, match="X: 3 columns; expected 4"):
        svm.predict(X.to_numpy()[:, :3])
    with pytest.raises(ValueError, match='method "svm"; expected "ps"'):
        toposafe.SafetyRegion(svm, method="svm").calibrate(split.calib.X, split.calib.y)
    with pytest.raises(ValueError, match="epsilon"):
        toposafe.SafetyRegion(svm, epsilon=1.5).calibrate(split.calib.X, split.calib.y)
    with pytest.raises(ValueError, match="not calibrated yet"):
        toposafe.SafetyRegion(svm).predict(X)
    with pytest.raises(FileNotFoundError):
        toposafe.load_split("/no/such/runs.csv", label="safe")
    with pytest.raises(ValueError, match='label "good"'):
        toposafe.load_split(__file__, label="good")
