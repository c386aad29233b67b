"""Simulation of navground experiments (Cross scenario, HL behaviour, Thymio robots)."""

import json
import os
import warnings

import pandas as pd

from . import _native, _progress

PRESETS = ("collision", "deadlock")


def _config_source(config):
    if config is None:
        return "preset", "collision", "<preset collision>"
    if isinstance(config, dict):
        try:
            text = json.dumps(config)
        except (TypeError, ValueError) as e:
            raise ValueError(f"config: the dict is not JSON-serialisable: {e}") from None
        return "yaml", text, "<config dict>"
    if isinstance(config, os.PathLike):
        return "path", os.fspath(config), os.fspath(config)
    if not isinstance(config, str):
        raise TypeError(
            f"config: {type(config).__name__}; expected a path, a YAML string, a dict or a preset name"
        )
    if config in PRESETS:
        return "preset", config, f"<preset {config}>"
    if os.path.exists(config):
        return "path", config, config
    if "\n" in config or ": " in config or config.lstrip().startswith("{"):
        return "yaml", config, "<yaml string>"
    return "path", config, config


def simulate(
    config=None,
    runs=None,
    run_index=None,
    threads=0,
    semantics=None,
    steps=None,
    record_positions=False,
    progress=True,
    as_arrow=False,
    allow_unsupported=False,
):
    """Runs a navground experiment and returns its runs table, one row per run in seed order,
    with the same columns and values as `toposafe simulate`'s runs.csv.

    config: a YAML file path, a YAML (or JSON) string, a dict in navground's schema, or a preset
        name ("collision": sigma_max 0.1, "deadlock": sigma_max 0.5); None = "collision".
    runs, run_index, steps: override the config's (run i uses seed run_index + i; steps also
        sets T_max of the deadlock count).
    threads: worker threads (0 = one per CPU); results do not depend on it.
    semantics: "navground-0.2" (the paper's data; default) or "navground-0.7".
    record_positions: also return each run's positions, a list of float32 arrays of shape
        (steps, agents, 2) in metres, in the same order as the rows.
    progress: a tqdm bar when tqdm is installed. Ctrl-C stops the call (KeyboardInterrupt).
    as_arrow: return a pyarrow.Table instead of a pandas DataFrame.

    Keys navground knows that do not change the runs are reported as UserWarning; a key that
    changes the experiment but that toposafe does not implement (obstacles, initial poses,
    accelerations, ...) raises ValueError naming it, unless allow_unsupported=True, which runs
    without it and reports it as UserWarning.

    >>> import toposafe
    >>> df = toposafe.simulate("collision", runs=2, steps=20, progress=False)
    >>> list(df["seed"])
    [0, 1]
    """
    kind, value, name = _config_source(config)
    columns, positions, notes = _progress.run(
        progress,
        lambda cb: _native.simulate(
            kind, value, name, runs, run_index, threads, semantics, steps, record_positions,
            allow_unsupported, cb,
        ),
    )
    for note in notes:
        warnings.warn(note, UserWarning, stacklevel=2)
    df = pd.DataFrame(dict(columns), columns=[c for c, _ in columns])
    if as_arrow:
        import pyarrow as pa

        df = pa.Table.from_pandas(df, preserve_index=False)
    return (df, positions) if record_positions else df
