"""toposafe inside navground 0.7: `Monitor`, a navground probe that runs a toposafe monitor
online during each run of a navground experiment and records its checkpoints and alarm in the
run. Needs navground (`pip install navground==0.7.0`); the model should be fitted on runs of
the same experiment simulated with `semantics="navground-0.7"`.

    import navground.sim as sim, toposafe
    from toposafe.navground import Monitor
    model = toposafe.MonitorModel.load("model")
    exp = sim.load_experiment(open("collision.yaml").read())
    exp.add_probe(lambda: Monitor(model))
    exp.run()
    run = exp.runs[0]
    run.get_record("toposafe_monitor")   # (checkpoints, 4): step, time s, score, alarm 0/1
    run.get_record("toposafe_alarm")     # (1, 2): step, time s of the first alarm; (0, 2) if none
"""

import numpy as np

try:
    import navground.sim as _sim
except ImportError as e:  # pragma: no cover - depends on the environment
    raise ImportError(
        "toposafe.navground needs navground (pip install navground==0.7.0)"
    ) from e

from ._monitor import MonitorModel

#: Record keys the probe writes in each run.
RECORD = "toposafe_monitor"
ALARM_RECORD = "toposafe_alarm"
#: Columns of the `toposafe_monitor` record.
COLUMNS = ("step", "time", "score", "alarm")


class Monitor(_sim.Probe):
    """A navground probe: after every world update it pushes the agents' positions into a
    `toposafe.OnlineMonitor`; at the end of the run it adds the records `toposafe_monitor`
    (one row per checkpoint: step index, time s, score, alarm 0/1) and `toposafe_alarm` (the
    first alarm's step and time, no row if none). Register it with
    `experiment.add_probe(lambda: Monitor(model))` (navground makes one probe per run).

    model: a `toposafe.MonitorModel` or a model directory; epsilon: the target miss rate
    (default: the model's).
    """

    def __init__(self, model, epsilon=None):
        _sim.Probe.__init__(self)
        self.model = model if isinstance(model, MonitorModel) else MonitorModel.load(model)
        self.epsilon = epsilon
        self.records = []
        self.first_alarm = None
        self._online = None

    def prepare(self, run):
        self._online = self.model.online(self.epsilon)
        self.records = []
        self.first_alarm = None

    def update(self, run):
        pts = np.array([a.position for a in run.world.agents], dtype=np.float64)
        r = self._online.push(pts)
        if r is None:
            return
        self.records.append((r["step"], r["time"], r["score"], 1.0 if r["alarm"] else 0.0))
        if r["first_alarm"]:
            self.first_alarm = (r["step"], r["time"])

    def finalize(self, run):
        rows = np.array(self.records, dtype=np.float64).reshape(-1, 4)
        run.add_record(RECORD, data=rows)
        alarm = np.array([self.first_alarm] if self.first_alarm else [], dtype=np.float64)
        run.add_record(ALARM_RECORD, data=alarm.reshape(-1, 2))
