"""A priori design of behaviour parameters, as `toposafe design`."""

import json
import os

from . import _native, _progress
from ._simulate import _config_source


def design(
    config="deadlock",
    target="compliant",
    region_from=None,
    region_method="cp",
    rule_from=None,
    epsilon=0.1,
    confidence=0.99,
    budget=600,
    round=100,
    verify=400,
    seed=0,
    strategy="adaptive",
    grid=16,
    steps=None,
    semantics=None,
    threads=0,
    progress=True,
):
    """Searches the config's sampled behaviour parameters (safety_margin, eta, tau with
    `once: true`) for a box where the target holds, and verifies it once on `verify` fresh runs
    drawn uniformly inside it. Returns design.json's "design" object as a dict: "chosen" (the
    box: "lo", "hi" per parameter in "dimensions" order, "volume"), "verification" ("lower_bound",
    a one-sided Clopper-Pearson bound at `confidence`, "passed" against 1 - epsilon), "found",
    "status" ("found" or "none found within budget"), "rounds", "search_runs",
    "verification_runs", "notes".

    config: as `toposafe.simulate` (a path, YAML string, dict or preset name).
    target: "safe" (no collision), "efficient" (no deadlock) or "compliant" (neither); with
        `region_from` (a `toposafe regions --features topological` folder fitted for the same
        label) or `rule_from` (a file whose first line is a rule over the runs-table columns) the
        target is "the run lands inside it".
    budget: search simulations, in rounds of `round`; `strategy` "uniform" places them all
        uniformly (the sweep baseline). The bound is an average over the box under uniform
        sampling, not a per-point guarantee. Deterministic for a seed whatever `threads`.
    Bad input raises ValueError with the reason.
    """
    kind, value, name = _config_source(config)
    text = _progress.run(
        progress,
        lambda cb: _native.design(
            kind,
            value,
            name,
            target,
            None if region_from is None else os.fspath(region_from),
            region_method,
            None if rule_from is None else os.fspath(rule_from),
            float(epsilon),
            float(confidence),
            int(budget),
            int(round),
            int(verify),
            int(seed),
            strategy,
            int(grid),
            steps,
            semantics,
            threads or 0,
            cb,
        ),
    )
    return json.loads(text)["design"]
