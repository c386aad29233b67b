"""toposafe.design against `toposafe design` on the same inputs (the same design.json), and its
bad inputs."""

import json

import pytest

import toposafe

SMALL = dict(steps=100, budget=40, round=20, verify=60, epsilon=0.2, confidence=0.9, grid=8)


def test_same_design_as_the_cli(cli, tmp_path):
    out = tmp_path / "design"
    cli("design", "--preset", "deadlock", "--target", "compliant", "--steps", 100, "--budget", 40,
        "--round", 20, "--verify", 60, "--epsilon", 0.2, "--confidence", 0.9, "--grid", 8,
        "--out", out, "--quiet")
    theirs = json.loads((out / "design.json").read_text())["design"]
    ours = toposafe.design("deadlock", "compliant", progress=False, threads=1, **SMALL)
    assert ours == theirs
    assert len(ours["search_runs"]) == 40 and len(ours["verification_runs"]) == 60
    assert ours["found"] == ours["verification"]["passed"]
    assert [d["name"] for d in ours["dimensions"]] == ["safety_margin", "eta", "tau"]
    # The uniform baseline is another placement of the same budget.
    uniform = toposafe.design("deadlock", "compliant", strategy="uniform", progress=False, **SMALL)
    assert [r["point"] for r in uniform["search_runs"][:20]] == [r["point"] for r in ours["search_runs"][:20]]
    assert uniform["rounds"][0]["runs"] == 40


def test_bad_input_raises_value_error():
    with pytest.raises(ValueError, match="smaller than one round"):
        toposafe.design("deadlock", "compliant", budget=10, round=20, progress=False)
    with pytest.raises(ValueError, match="cannot show a deadlock"):
        toposafe.design("deadlock", "efficient", steps=40, progress=False)
    with pytest.raises(ValueError, match="target 'fast'|target \"fast\""):
        toposafe.design("deadlock", "fast", progress=False)
