"""toposafe.entropy and toposafe.features against gudhi (the paper's computation, as
scripts/gudhi_ref.py makes it), hand calculations and the CLI on the same inputs."""

import json

import numpy as np
import pytest

import toposafe


def gudhi_entropy(points):
    """The paper's persistent entropy (utilsTopological.py): RipsComplex up to the diameter, the
    infinite H0 bar replaced by the diameter, PE = -sum p log p."""
    import gudhi
    from scipy.spatial import distance_matrix

    maxd = float(np.max(distance_matrix(points, points)))
    tree = gudhi.RipsComplex(points=points, max_edge_length=maxd).create_simplex_tree()
    tree.persistence()
    bars = tree.persistence_intervals_in_dimension(0)
    lengths = np.array([(maxd if np.isinf(d) else d) - b for b, d in bars])
    p = lengths / sum(lengths)
    return float(-np.sum(p * np.log(p)))


def clouds(seed, m, n):
    return np.random.default_rng(seed).uniform(-2, 2, size=(m, n, 2))


def test_hand_calculation_two_points():
    # Two points: one finite bar of length d and the infinite one capped at d: ln 2.
    assert toposafe.entropy([[0.0, 0.0], [3.0, 4.0]]) == pytest.approx(np.log(2), abs=1e-15)
    # Dropping the infinite bar leaves one bar: entropy 0.
    assert toposafe.entropy([[0.0, 0.0], [3.0, 4.0]], infinite_bar="drop") == 0.0


def test_single_clouds_match_gudhi():
    for pts in clouds(1, 30, 20):
        assert toposafe.entropy(pts) == pytest.approx(gudhi_entropy(pts), abs=1e-12)


def test_batch_equals_single_calls_and_threads_do_not_matter():
    batch = clouds(2, 500, 20)
    out = toposafe.entropy(batch)
    assert out.shape == (500,) and out.dtype == np.float64
    single = np.array([toposafe.entropy(c) for c in batch[:50]])
    assert np.array_equal(out[:50], single)
    assert np.array_equal(out, toposafe.entropy(batch, threads=1))
    assert np.array_equal(out, toposafe.entropy(list(batch)))


def test_batch_matches_the_cli(tmp_path, cli):
    batch = clouds(3, 40, 20)
    rows = ["cloud,x,y"] + [f"c{i},{float(x)!r},{float(y)!r}" for i, c in enumerate(batch) for x, y in c]
    path = tmp_path / "clouds.csv"
    path.write_text("\n".join(rows) + "\n")
    for bar in ("cap", "drop"):
        out = cli("entropy", "--points", path, "--infinite-bar", bar).stdout.splitlines()[1:]
        theirs = np.array([float(line.split(",")[2]) for line in out])
        assert np.array_equal(toposafe.entropy(batch, infinite_bar=bar), theirs)


def test_rounding_is_numpys():
    pts = clouds(4, 1, 20)[0]
    assert toposafe.entropy(pts, round=4) == np.round(toposafe.entropy(pts), 4)


def test_features_match_the_cli(tmp_path, cli):
    pos = np.random.default_rng(5).uniform(-1, 1, size=(60, 20, 2))
    lines = ["step,agent,x,y"] + [
        f"{k},{a},{float(x)!r},{float(y)!r}" for k, step in enumerate(pos) for a, (x, y) in enumerate(step)
    ]
    path = tmp_path / "pos.csv"
    path.write_text("\n".join(lines) + "\n")
    out = tmp_path / "feat"
    cli("features", "--positions", path, "--out", out)
    summary = json.loads((out / "summary.json").read_text())
    series = [float(l.split(",")[1]) for l in (out / "entropy.csv").read_text().splitlines()[1:]]
    f = toposafe.features(pos)
    assert f.series.tolist() == series
    for key, value in summary.items():
        if value is None:
            assert np.isnan(f.stats[key]), key
        else:
            assert f.stats[key] == value, key


@pytest.mark.parametrize(
    "points, exc, message",
    [
        (np.zeros((5, 3)), ValueError, "points: shape (5, 3); expected (n, 2)"),
        (np.zeros(4), ValueError, "points: shape (4,); expected 2 or 3 dimensions"),
        (np.zeros((0, 2)), ValueError, "points: an empty cloud; expected at least one point"),
        (np.zeros((0, 20, 2)), ValueError, "0 clouds of 20 points"),
        ([["a", "b"], ["c", "d"]], TypeError, "points: dtype <U1; expected a real-valued numeric array"),
        (np.array([[0, 0], [1j, 0]]), TypeError, "dtype complex128"),
        (np.array([[0.0, 0.0], [np.nan, 1.0]]), ValueError, "cloud 0, point 1: x is NaN; expected a finite number"),
        (np.array([[[0.0, 0.0], [1.0, np.inf]]] * 2), ValueError, "cloud 0, point 1: y is inf"),
    ],
)
def test_bad_points(points, exc, message):
    with pytest.raises(exc) as e:
        toposafe.entropy(points)
    assert message in str(e.value)


def test_bad_options():
    with pytest.raises(ValueError, match='infinite_bar "keep"; expected "cap"'):
        toposafe.entropy([[0, 0], [1, 1]], infinite_bar="keep")
    with pytest.raises(ValueError, match="positions: shape"):
        toposafe.features(np.zeros((4, 2)))
    with pytest.raises(ValueError, match="step 1, agent 0: x is NaN"):
        toposafe.features(np.array([[[0, 0], [1, 0]], [[np.nan, 0], [1, 0]]]))
