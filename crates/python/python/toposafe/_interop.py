"""navground's recording format (data.h5) both ways, as `toposafe import navground` and
`toposafe export navground`."""

import json
import os

from . import _native, _progress


def import_navground(source, out, force=False, threads=None, progress=True):
    """Imports navground 0.7's own recording `source` (a data.h5, its experiment folder, or a
    save_directory holding one experiment; any behaviour and scenario) into the folder `out`
    (runs.csv, runs.parquet, import.json) and returns import.json as a dict, with
    `already_complete` (True when `out` already held this import: nothing was written).

    The table has `seed`, the behaviour's own sampled parameters (from the recorded worlds:
    record_world: true), `steps`, `collisions`, `deadlocks` and the entropy statistics, as
    `toposafe.simulate` gives them; `notes` says what the recording lacked. Read the table with
    `pandas.read_parquet(out / "runs.parquet")`. Bad input raises ValueError naming the file and
    the run group.
    """
    text, done = _progress.run(
        progress,
        lambda cb: _native.import_navground(
            os.fspath(source), os.fspath(out), force, threads or 0, cb
        ),
    )
    manifest = json.loads(text)
    manifest["already_complete"] = done
    return manifest


def export_navground(run_dir, out, force=False, threads=None, progress=True):
    """Writes the `toposafe simulate` run directory `run_dir` as navground's data.h5 `out`
    (read by `navground.sim.RecordedExperiment`): the runs are simulated again and checked against
    runs.csv. Returns `(runs, bytes)`. `force` replaces only a file toposafe exported."""
    return _progress.run(
        progress,
        lambda cb: _native.export_navground(
            os.fspath(run_dir), os.fspath(out), force, threads or 0, cb
        ),
    )
