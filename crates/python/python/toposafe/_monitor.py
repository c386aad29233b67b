"""The online safety monitor (beyond the paper): a warning while a run goes on, with a
calibrated run-level miss rate. Same code and model files (`model.json`) as `toposafe monitor`.

An alarm fires at the first checkpoint whose score (an RBF-SVM on the running and windowed
statistics of the entropy series, larger = safer) is at or below a threshold calibrated so that
P(the run has an event and no alarm fired before it) <= epsilon, with probability >= 1 - delta
over the calibration runs. Events: "safe" -> the first collision, "efficient" -> the deadlock
onset, "compliant" -> the first of both.
"""

import json
import os

import numpy as np
import pandas as pd

from . import _native, _progress
from ._simulate import _config_source


class MonitorModel:
    """A fitted monitor: `MonitorModel.load(dir)`, `fit_monitor(...)`, `.save(dir)`,
    `.evaluate(...)`, `.online()`.

    >>> import toposafe
    >>> m = toposafe.fit_monitor("collision", label="safe", train=30, calib=20, steps=200,
    ...                          every=5.0, window=20, epsilon=0.3, progress=False)
    >>> m.label, m.every_s, m.features[:2]
    ('safe', 5.0, ['time_fraction', 'mean_entropy'])
    """

    def __init__(self, native):
        self._native = native
        self._info = native.info()

    @classmethod
    def load(cls, path):
        """Reads `path/model.json` (ValueError for another format, version or feature list)."""
        return cls(_native.MonitorModel.load(os.fspath(path)))

    def save(self, path, force=False):
        """Writes `path/model.json`; an existing result is replaced only with force=True."""
        self._native.save(os.fspath(path), force)

    def __getattr__(self, name):
        info = self.__dict__.get("_info", {})
        if name in info:
            return info[name]
        raise AttributeError(name)

    def __repr__(self):
        return (
            f"MonitorModel(label={self.label!r}, every_s={self.every_s}, "
            f"epsilon={self.epsilon}, semantics={self.semantics!r})"
        )

    def threshold(self, epsilon=None):
        """The alarm threshold (alarm when score <= it) at epsilon (default: the model's);
        -inf = never needed, +inf = always (the calibration cannot certify epsilon)."""
        return self._native.threshold(self.epsilon if epsilon is None else float(epsilon))

    def score(self, features):
        """The score of one checkpoint's unscaled features (`features` order)."""
        return self._native.score([float(v) for v in features])

    def evaluate(self, runs=1000, run_index=None, epsilons=(0.02, 0.05, 0.1, 0.2, 0.3),
                 threads=0, progress=True, dataset=None):
        """Replays `runs` fresh simulated runs of the model's experiment (seeds from
        run_index, default right after the calibration seeds), or the recorded runs of
        `dataset` (a `toposafe simulate --record-positions` directory), through the monitor and
        its two baselines (min_distance, params); one row per monitor and epsilon, as
        `monitor eval`'s eval.csv, plus `lead_times_s` (every detected event's lead time)."""
        ds = None if dataset is None else os.fspath(dataset)
        text = _progress.run(
            progress,
            lambda cb: self._native.evaluate(
                int(runs), run_index, ds, [float(e) for e in epsilons], threads, cb
            ),
        )
        return pd.DataFrame(json.loads(text))

    def online(self, epsilon=None, regions=None):
        """An `OnlineMonitor` for one run at epsilon (default: the model's); regions: a
        `toposafe regions --features topological` output directory whose regions to follow."""
        return OnlineMonitor(self, epsilon, regions)


class OnlineMonitor:
    """One run, one step at a time: `push(positions)` with the agents' (x, y) in m returns a
    dict (step, time, score, alarm, first_alarm, features, regions) at each checkpoint, else
    None. The per-step entropy and the statistics are exactly those of the offline replay;
    `regions` maps each followed region (classic, ps, cp) to whether the running statistics are
    inside it (empty unless regions were given).

    >>> import numpy as np, toposafe
    >>> m = toposafe.fit_monitor("collision", label="safe", train=30, calib=20, steps=200,
    ...                          every=5.0, window=20, epsilon=0.3, progress=False)
    >>> df, pos = toposafe.simulate("collision", runs=1, run_index=900, steps=200,
    ...                             record_positions=True, progress=False)
    >>> mon = m.online()
    >>> records = [r for r in (mon.push(p) for p in pos[0]) if r is not None]
    >>> [r["step"] for r in records]
    [49, 99, 149, 199]
    """

    def __init__(self, model, epsilon=None, regions=None):
        self.model = model
        self._native = _native.Online(
            model._native, epsilon, None if regions is None else os.fspath(regions)
        )

    @property
    def steps(self):
        """Steps pushed so far."""
        return self._native.steps

    @property
    def threshold(self):
        """The threshold in use (-inf never, +inf always)."""
        return self._native.threshold

    def push(self, positions):
        """The next step's positions, shape (agents, 2) in m."""
        p = np.ascontiguousarray(positions, dtype=np.float64)
        if p.ndim != 2:
            raise ValueError(f"positions of shape {p.shape}; expected (agents, 2)")
        return self._native.push(p)


def fit_monitor(config=None, label="safe", train=None, calib=None, every=10.0, window=100,
                epsilon=0.1, delta=0.05, steps=None, semantics=None, threads=0, progress=True,
                dataset=None):
    """Simulates training runs (seeds 0..train-1, default 500) and calibration runs (the next
    calib seeds, default 500) of a config (as `simulate`: path, YAML string, dict or preset) and
    fits a monitor, as `toposafe monitor fit`. label: "safe", "efficient" or "compliant";
    every: seconds between checkpoints; window: steps of the sliding window; semantics:
    "navground-0.2" (default) or "navground-0.7" (to monitor navground 0.7 runs, see
    `toposafe.navground.Monitor`). dataset: fit on the recorded runs of a `toposafe simulate
    --record-positions` directory instead (the first `train`, default half, train; the rest
    calibrate; config, calib, steps and semantics must then be None)."""
    if dataset is not None:
        if config is not None or calib is not None or steps is not None or semantics is not None:
            raise ValueError("dataset: config, calib, steps and semantics come from the recorded runs")
        native = _progress.run(
            progress,
            lambda cb: _native.fit_monitor_dataset(
                os.fspath(dataset), label, None if train is None else int(train), float(every),
                int(window), float(epsilon), float(delta), threads, cb,
            ),
        )
        return MonitorModel(native)
    train = 500 if train is None else train
    calib = 500 if calib is None else calib
    kind, value, name = _config_source(config)
    native = _progress.run(
        progress,
        lambda cb: _native.fit_monitor(
            kind, value, name, label, int(train), int(calib), float(every), int(window),
            float(epsilon), float(delta), steps, semantics, threads, cb,
        ),
    )
    return MonitorModel(native)
