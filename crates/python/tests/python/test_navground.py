"""toposafe.navground.Monitor inside the real navground 0.7.0 (pip): a short experiment of the
paper's collision config run by navground itself, the probe attached to every run. Its records
equal, float for float, what the online monitor gives on the same runs simulated by toposafe with
navground-0.7 semantics (the simulator is navground-exact, so navground's positions are ours),
and the alarm record is the first checkpoint at or below the threshold."""

import numpy as np
import pytest

import toposafe

sim = pytest.importorskip("navground.sim")
from toposafe.navground import ALARM_RECORD, RECORD, Monitor  # noqa: E402


def test_probe_records_the_monitor_in_navground_runs(root):
    model = toposafe.fit_monitor("collision", label="safe", train=60, calib=40, steps=300,
                                 every=5.0, window=30, epsilon=0.3, semantics="navground-0.7",
                                 progress=False)
    exp = sim.load_experiment((root / "crates/navsim/configs/collision.yaml").read_text())
    exp.steps = 300
    exp.run_index = 500
    exp.number_of_runs = 3
    exp.save_directory = ""
    exp.add_probe(lambda: Monitor(model))
    exp.run()
    runs = exp.runs
    assert sorted(runs) == [500, 501, 502]
    _, positions = toposafe.simulate("collision", runs=3, run_index=500, steps=300,
                                     semantics="navground-0.7", record_positions=True,
                                     progress=False)
    th = model.threshold()
    for seed, pos in zip([500, 501, 502], positions):
        rec = np.asarray(runs[seed].get_record(RECORD))
        assert rec.shape == (6, 4)
        mon = model.online()
        ref = [r for r in (mon.push(p) for p in pos) if r is not None]
        assert [r["step"] for r in ref] == list(rec[:, 0])
        assert [r["time"] for r in ref] == list(rec[:, 1])
        assert [r["score"] for r in ref] == list(rec[:, 2])
        assert list(rec[:, 3]) == [1.0 if s <= th else 0.0 for s in rec[:, 2]]
        alarm = np.asarray(runs[seed].get_record(ALARM_RECORD)).reshape(-1, 2)
        hits = [r for r in rec if r[3] == 1.0]
        if hits:
            assert list(alarm[0]) == [hits[0][0], hits[0][1]]
        else:
            assert alarm.shape[0] == 0


def test_import_and_export_navground_recordings(root, tmp_path):
    """navground 0.7.0 records 3 runs of the paper's collision config itself (data.h5);
    toposafe.import_navground gives the runs table toposafe.simulate gives for those seeds, and
    toposafe.export_navground refuses what is not a run directory."""
    exp = sim.load_experiment((root / "crates/navsim/configs/collision.yaml").read_text())
    exp.steps = 120
    exp.number_of_runs = 3
    exp.record_config.pose = True
    exp.record_config.collisions = True
    exp.record_config.deadlocks = True
    exp.record_config.world = True
    exp.save_directory = str(tmp_path)
    exp.run()
    m = toposafe.import_navground(exp.path, tmp_path / "imported", progress=False)
    assert (m["behavior"], m["scenario"], m["runs"], m["already_complete"]) == ("HL", "Cross", 3, False)
    assert m["parameters"] == ["safety_margin", "eta", "tau"]
    assert toposafe.import_navground(exp.path, tmp_path / "imported", progress=False)["already_complete"]
    import pandas as pd

    table = pd.read_parquet(tmp_path / "imported" / "runs.parquet")
    df = toposafe.simulate("collision", runs=3, steps=120, semantics="navground-0.7",
                           progress=False)
    for name in toposafe.RUNS_COLUMNS:
        assert np.array_equal(table[name].to_numpy(), df[name].to_numpy()), name
    with pytest.raises(ValueError, match="not a readable HDF5 file"):
        (tmp_path / "bad.h5").write_text("x\n")
        toposafe.import_navground(tmp_path / "bad.h5", tmp_path / "o", progress=False)
    # The other way needs a `toposafe simulate` run directory (tests/export_navground.rs
    # checks the file against navground's reader); here, its bad input.
    with pytest.raises(FileNotFoundError, match="config.yaml"):
        toposafe.export_navground(tmp_path / "nowhere", tmp_path / "x.h5", progress=False)
