"""The paper end to end: `toposafe reproduce` from Python."""

import json
import os
from pathlib import Path

import pandas as pd

from . import _native, _progress


class Results:
    """A reproduction's results: `report` (path of report.html), `tables` (name -> DataFrame,
    from tables/*.csv), `results` (results.json as a dict), `summary` (the lines the CLI
    prints), `seconds` (wall time), `resumed` (an interrupted run was continued)."""

    def __init__(self, d):
        self.dir = Path(d["report_dir"])
        self.report = self.dir / "report.html"
        self.summary = list(d["summary"])
        self.seconds = d["seconds"]
        self.resumed = d["resumed"]
        self.tables = {
            p.stem: pd.read_csv(p, float_precision="round_trip")
            for p in sorted((self.dir / "tables").glob("*.csv"))
        }
        with open(self.dir / "results.json", encoding="utf-8") as f:
            self.results = json.load(f)

    def __repr__(self):
        return f"Results(report={str(self.report)!r}, tables={sorted(self.tables)})"


def reproduce(out, runs=None, from_published=None, compat=None, force=False, threads=None,
              split_seed=0, progress=True):
    """Runs the paper's pipeline (simulation or the published data, features, SkopeRules,
    SVM / PS / CP regions, Anchors) into the folder `out`, exactly as `toposafe reproduce`, and
    returns its Results.

    runs: runs per experiment (default the paper's 10,000); with published data, only the rows
        of runs 0..runs-1.
    from_published: None = simulate; True = the published data embedded in toposafe; a path =
        a folder of the published data (the paper-data layout or the paper's repository).
    compat: None (the correct method) or "paper" (the paper's numbers exactly).
    force: replace an existing reproduction in `out` (only its own entries).

    An interrupted call (Ctrl-C) leaves its work in a staging folder beside `out`; the same
    call resumes it. A failed stage raises RuntimeError naming it (the partial report stays in
    the staging folder).
    """
    if from_published is None or from_published is False:
        use_published, published_dir = False, None
    elif from_published is True:
        use_published, published_dir = True, None
    else:
        use_published, published_dir = True, os.fspath(from_published)
    d = _progress.run(
        progress,
        lambda cb: _native.reproduce(
            os.fspath(out), runs, use_published, published_dir, compat, force, threads,
            split_seed, cb
        ),
    )
    if not d["published"]:
        failed = d["failed"]
        raise RuntimeError(
            f"{len(failed)} stage(s) failed: {', '.join(failed)}; the partial report (marked "
            f"incomplete) is in {Path(d['report_dir']) / 'report.html'}"
        )
    return Results(d)
