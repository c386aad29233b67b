"""toposafe.simulate against `toposafe simulate` on the same inputs (identical runs table),
with its config forms, positions, options and bad inputs."""

import numpy as np
import pandas as pd
import pytest
import yaml

import toposafe

SMALL = dict(runs=6, steps=120, progress=False)


def cli_table(cli, tmp_path, *args):
    out = tmp_path / "runs"
    cli("simulate", *args, "--out", out, "--quiet")
    return pd.read_csv(out / "runs.csv", float_precision="round_trip")


@pytest.mark.parametrize("semantics", [None, "navground-0.7"])
def test_same_runs_table_as_the_cli(cli, tmp_path, semantics):
    extra = [] if semantics is None else ["--semantics", semantics]
    theirs = cli_table(cli, tmp_path, "--preset", "deadlock", "--runs", 30, "--run-index", 5, "--steps", 300, *extra)
    ours = toposafe.simulate("deadlock", runs=30, run_index=5, steps=300, semantics=semantics, progress=False)
    assert list(ours.columns) == list(toposafe.RUNS_COLUMNS) == list(theirs.columns)
    pd.testing.assert_frame_equal(ours, theirs, check_exact=True)


def test_config_forms_give_the_same_table(tmp_path, root):
    path = root / "crates/navsim/configs/collision.yaml"
    text = path.read_text()
    reference = toposafe.simulate("collision", **SMALL)
    pd.testing.assert_frame_equal(toposafe.simulate(None, **SMALL), reference, check_exact=True)
    pd.testing.assert_frame_equal(toposafe.simulate(str(path), **SMALL), reference, check_exact=True)
    pd.testing.assert_frame_equal(toposafe.simulate(path, **SMALL), reference, check_exact=True)
    pd.testing.assert_frame_equal(toposafe.simulate(text, **SMALL), reference, check_exact=True)
    pd.testing.assert_frame_equal(toposafe.simulate(yaml.safe_load(text), **SMALL), reference, check_exact=True)


def test_threads_do_not_change_the_table():
    one = toposafe.simulate("collision", runs=8, steps=100, threads=1, progress=False)
    two = toposafe.simulate("collision", runs=8, steps=100, threads=2, progress=False)
    pd.testing.assert_frame_equal(one, two, check_exact=True)


def test_positions_reproduce_the_rows_features():
    df, positions = toposafe.simulate("collision", runs=3, steps=80, record_positions=True, progress=False)
    assert len(positions) == 3
    for (_, row), pos in zip(df.iterrows(), positions):
        assert pos.shape == (80, 20, 2) and pos.dtype == np.float32
        # The runs table's statistics are the features of the run's own positions (f32 -> f64
        # exactly, 4 decimals per step, as the paper).
        stats = toposafe.features(pos.astype(np.float64)).stats
        for name in ("mean_entropy", "std_entropy", "iqr_entropy", "p90_entropy"):
            assert stats[name] == row[name], name


def test_arrow_table():
    import pyarrow as pa

    t = toposafe.simulate("collision", as_arrow=True, **SMALL)
    assert isinstance(t, pa.Table) and t.column_names == list(toposafe.RUNS_COLUMNS)
    assert t.schema.field("seed").type == pa.int64() and t.schema.field("eta").type == pa.float64()


def test_ignored_keys_warn(root):
    text = (root / "crates/navsim/configs/collision.yaml").read_text()
    with pytest.warns(UserWarning, match="key `record_twist`: known to navground, does not change the runs"):
        toposafe.simulate("record_twist: true\n" + text, **SMALL)
    # A key that changes the experiment is refused, naming it.
    obstacles = text.replace("  type: Cross", "  type: Cross\n  obstacles: []")
    with pytest.raises(ValueError, match="key `scenario.obstacles`: changes the experiment"):
        toposafe.simulate(obstacles, **SMALL)
    # ... unless asked: it runs without them (the same runs as without the key) and says so.
    with pytest.warns(UserWarning, match="key `scenario.obstacles`: changes the experiment"):
        df = toposafe.simulate(obstacles, allow_unsupported=True, **SMALL)
    pd.testing.assert_frame_equal(df, toposafe.simulate(text, **SMALL))


def test_bad_configs(tmp_path, root):
    text = (root / "crates/navsim/configs/collision.yaml").read_text()
    with pytest.raises(ValueError) as e:
        toposafe.simulate(text.replace("horizon:", "horizom:"), **SMALL)
    assert str(e.value).startswith("<yaml string>: key `"), str(e.value)
    assert "horizom" in str(e.value)
    with pytest.raises(ValueError, match=r"^<config dict>: key `"):
        d = yaml.safe_load(text)
        d["scenario"]["groups"][0]["behavior"]["horizom"] = 5.0
        toposafe.simulate(d, **SMALL)
    missing = tmp_path / "nope.yaml"
    with pytest.raises(FileNotFoundError, match="nope.yaml: cannot read: No such file or directory"):
        toposafe.simulate(str(missing), **SMALL)
    with pytest.raises(ValueError, match='unknown semantics `navground-9`'):
        toposafe.simulate("collision", semantics="navground-9", **SMALL)
    with pytest.raises(TypeError, match="config: int"):
        toposafe.simulate(3, **SMALL)
    with pytest.raises(ValueError, match="exceeds the 32-bit seed range"):
        toposafe.simulate("collision", runs=2, run_index=2**32 - 1, steps=10, progress=False)


def test_npy_positions_load_in_numpy(cli, tmp_path):
    """`simulate --record-positions npy` writes what np.load reads: the same float32 positions,
    bit for bit, as the package's record_positions=True (and as the compact binary)."""
    import numpy as np

    cli("simulate", "--preset", "collision", "--runs", 2, "--run-index", 5, "--steps", 50,
        "--record-positions", "npy", "--quiet", "--out", tmp_path / "npy")
    _, pos = toposafe.simulate("collision", runs=2, run_index=5, steps=50, record_positions=True,
                               progress=False)
    for seed, p in zip([5, 6], pos):
        a = np.load(tmp_path / "npy" / "positions" / f"run_{seed}.npy")
        assert a.dtype == np.float32 and a.shape == (50, 20, 2)
        assert np.array_equal(a, p) and a.tobytes() == p.tobytes()
