"""toposafe.reproduce against `toposafe reproduce` on the same inputs: identical tables."""

import filecmp

import pytest

import toposafe


def test_same_tables_as_the_cli(cli, tmp_path):
    theirs = tmp_path / "cli"
    cli("reproduce", "--from-published", "--runs", 600, "--compat", "paper", "--out", theirs)
    res = toposafe.reproduce(tmp_path / "py", runs=600, from_published=True, compat="paper", progress=False)
    assert res.report.is_file() and res.report.name == "report.html"
    tables = sorted(p.name for p in (theirs / "tables").glob("*.csv"))
    assert tables and sorted(f"{k}.csv" for k in res.tables) == tables
    match, mismatch, errors = filecmp.cmpfiles(theirs / "tables", res.dir / "tables", tables, shallow=False)
    assert mismatch == [] and errors == []
    assert "table2" in " ".join(res.tables)
    assert res.results["results"]["compat_paper"] is True
    # Every table also as Parquet (read by pyarrow): the same values as its CSV read by pandas,
    # numeric columns typed as numbers (a missing value is null, its reason in `status`).
    import numpy as np
    import pandas as pd

    for name in tables:
        csv = pd.read_csv(theirs / "tables" / name, float_precision="round_trip", keep_default_na=False,
                          na_values=[""])
        pq = pd.read_parquet(theirs / "tables" / name.replace(".csv", ".parquet"))
        assert list(pq.columns) == list(csv.columns), name
        for col in csv.columns:
            if pq[col].dtype.kind in "if":
                a = pd.to_numeric(csv[col]).to_numpy(dtype=float)
                assert np.array_equal(a, pq[col].to_numpy(dtype=float), equal_nan=True), (name, col)
            else:
                assert list(csv[col].fillna("").astype(str)) == list(pq[col].fillna("").astype(str)), (name, col)


def test_refuses_an_existing_folder(tmp_path):
    (tmp_path / "keep.txt").write_text("mine")
    with pytest.raises(ValueError) as e:
        toposafe.reproduce(tmp_path, from_published=True, runs=100, progress=False)
    assert "--force" in str(e.value) or "not empty" in str(e.value)
    assert (tmp_path / "keep.txt").read_text() == "mine"
    with pytest.raises(ValueError, match='compat "paper2"'):
        toposafe.reproduce(tmp_path / "x", compat="paper2", progress=False)
