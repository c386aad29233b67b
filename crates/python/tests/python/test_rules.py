"""Rule, SkopeRules against the real skope-rules 1.0.1 (xai venv, scripts/skope_ref.py: the
peer of crates/rules/tests/skope_parity.rs), and the Anchors explainer of a region."""

import json
import subprocess

import numpy as np
import pandas as pd
import pytest

import toposafe


@pytest.fixture(scope="module")
def split(sim_runs):
    return toposafe.load_split(sim_runs, label="safe", seed=1)


def test_rule_prints_parses_and_evaluates():
    r = toposafe.Rule.parse("mean_entropy > 2.5 and std_entropy <= 0.1", ["mean_entropy", "std_entropy"])
    assert str(r) == "mean_entropy > 2.5 and std_entropy <= 0.1" and len(r) == 2
    assert toposafe.Rule.parse(str(r), r.feature_names) == r
    df = pd.DataFrame({"std_entropy": [0.05, 0.2, 0.05], "mean_entropy": [3.0, 3.0, 2.0], "other": 1})
    # By hand: row 0 satisfies both, row 1 fails std, row 2 fails mean.
    assert r.evaluate(df).tolist() == [True, False, False]
    with pytest.raises(ValueError, match="X: no column 'std_entropy'"):
        r.evaluate(df.drop(columns="std_entropy"))
    with pytest.raises(ValueError):
        toposafe.Rule.parse("nope > 1", ["mean_entropy"])


def skope_peer(xai_python, root, tmp_path, X, target, extra):
    train = tmp_path / "train.csv"
    X.assign(y=target.astype(int)).to_csv(train, index=False)
    out = subprocess.run(
        [xai_python, str(root / "scripts/skope_ref.py"), "fit", "--train", str(train), "--oob", "pypi", *extra],
        capture_output=True, text=True, check=True,
    )
    return json.loads(out.stdout)


def test_skope_rules_match_skope_rules(split, xai_python, root, tmp_path):
    X = split.train.X
    target = split.train.y == -1  # rules describing collisions
    for n_estimators, precision_min in ((10, 0.5), (30, 0.3)):
        ref = skope_peer(xai_python, root, tmp_path, X, target,
                         ["--n-estimators", str(n_estimators), "--precision-min", str(precision_min)])
        model = toposafe.SkopeRules(n_estimators=n_estimators, precision_min=precision_min,
                                    random_state=12, compat="paper").fit(X, target)
        ours = [(str(r), p, rec, n) for r, (p, rec, n) in model.rules_]
        theirs = [(str(toposafe.Rule.parse(t, split.feature_names)), float(p), float(rec), n) for t, p, rec, n in ref["rules"]]
        assert ours == theirs
        assert len(ours) > 0


def test_skope_estimator_shape(split):
    X, target = split.train.X, split.train.y == -1
    m = toposafe.SkopeRules(n_estimators=10)
    assert m.get_params()["n_estimators"] == 10 and m.set_params(recall_min=0.05) is m
    m.fit(X, target)
    scores = m.decision_function(split.test.X)
    covered = np.zeros(len(split.test.X), dtype=bool)
    for rule, _ in m.rules_:
        covered |= rule.evaluate(split.test.X)
    assert np.array_equal(m.predict(split.test.X) == 1, covered)
    assert np.array_equal(scores > 0, covered)
    with pytest.raises(ValueError, match="binary target"):
        toposafe.SkopeRules().fit(X, split.train.y)
    with pytest.raises(ValueError, match="not fitted yet"):
        toposafe.SkopeRules().predict(X)


def test_anchors_of_a_region(split):
    svm = toposafe.AdjustableSVM().fit(split.train.X, split.train.y)
    region = toposafe.SafetyRegion(svm, method="cp").calibrate(split.calib.X, split.calib.y)
    explainer = toposafe.AnchorsExplainer(region, split.train.X, seed=3)
    labels = region.predict(split.test.X)
    # Points near the border, where the region's decision is the one worth explaining.
    margin = np.abs(region.decision_function(split.test.X))
    picked = np.argsort(margin)[:4]
    for i in picked:
        x = split.test.X.iloc[i]
        a = explainer.explain(x, index=int(i))
        assert a.label == labels[i]
        assert a.rule.evaluate(split.test.X.iloc[[i]]).tolist() == [True]
        again = explainer.explain(x.to_numpy(), index=int(i))
        assert str(again) == str(a) and again.precision == a.precision
        if a.valid:
            # Independent of the explainer: among the training rows the anchor covers, the
            # region mostly gives the point's label.
            covered = a.rule.evaluate(split.train.X)
            assert covered.any()
            agree = np.mean(region.predict(split.train.X[covered]) == a.label)
            assert agree >= 0.8, (str(a), agree)
            assert a.validation_lower_bound >= 0.95
    with pytest.raises(TypeError, match="expected a toposafe SafetyRegion or AdjustableSVM"):
        toposafe.AnchorsExplainer(object(), split.train.X)
    with pytest.raises(ValueError, match="x: 2 values; expected 4"):
        explainer.explain([1.0, 2.0])
    with pytest.raises(ValueError, match="grid"):
        toposafe.AnchorsExplainer(region, split.train.X, grid="octiles")


def test_same_rules_as_the_cli(cli, sim_runs, split, tmp_path):
    # `toposafe rules skope` searches the hyper-parameters, then refits with the best ones on the
    # training part: SkopeRules with those parameters must find the same rules, precisions,
    # recalls and supports (both models: rules of collisions and of their absence).
    out = tmp_path / "skope"
    cli("rules", "skope", "--dataset", sim_runs, "--label", "safe", "--seed", 1, "--n-iter", 2, "--out", out)
    result = json.loads((out / "skope_rules.json").read_text())
    assert result["oob"] == "out_of_bag"
    for model in result["models"]:
        target = split.train.y == (-1 if model["model"] == "bad_outcome" else 1)
        ours = toposafe.SkopeRules(random_state=result["random_state"], **model["best_params"]).fit(split.train.X, target)
        theirs = [(r["rule"], r["precision"], r["recall"], r["support"]) for r in model["rules"]]
        assert [(str(r), p, rec, n) for r, (p, rec, n) in ours.rules_] == theirs, model["model"]
        assert theirs
