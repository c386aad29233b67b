"""The monitor from Python is the CLI's: the same model.json for the same fit, the same
evaluation rows (ours and both baselines), and the online monitor's records equal to
`toposafe monitor run` on the same positions, float for float; bad input raises ValueError."""

import json

import numpy as np
import pandas as pd
import pytest

import toposafe

FIT = dict(label="safe", train=60, calib=40, steps=300, every=5.0, window=30, epsilon=0.3)


@pytest.fixture(scope="module")
def model():
    return toposafe.fit_monitor("collision", progress=False, **FIT)


def test_fit_writes_the_clis_model(model, cli, tmp_path):
    cli("monitor", "fit", "--preset", "collision", "--label", "safe", "--train", 60, "--calib", 40,
        "--steps", 300, "--every", 5, "--window", 30, "--epsilon", 0.3, "--out", tmp_path / "cli")
    model.save(tmp_path / "py")
    assert (tmp_path / "py" / "model.json").read_bytes() == (tmp_path / "cli" / "model.json").read_bytes()
    again = toposafe.MonitorModel.load(tmp_path / "py")
    assert (again.label, again.every_s, again.window_steps, again.max_steps) == ("safe", 5.0, 30, 300)
    assert again.baselines == ["min_distance", "params"]
    assert again.calib_seeds == (60, 100)
    # A second save without force is refused, as the CLI's --out.
    with pytest.raises(ValueError):
        model.save(tmp_path / "py")
    model.save(tmp_path / "py", force=True)


def test_evaluate_equals_the_cli(model, cli, tmp_path):
    model.save(tmp_path / "m")
    cli("monitor", "eval", "--model", tmp_path / "m", "--runs", 50, "--epsilon", "0.1,0.3",
        "--out", tmp_path / "e")
    ours = model.evaluate(runs=50, epsilons=(0.1, 0.3), progress=False)
    theirs = pd.read_csv(tmp_path / "e" / "eval.csv", keep_default_na=False, float_precision="round_trip")
    assert list(ours["monitor"]) == ["entropy", "entropy", "min_distance", "min_distance", "params", "params"]
    assert list(ours["monitor"]) == list(theirs["monitor"])
    for col in ["epsilon", "runs", "events", "missed", "miss_rate", "false_alarm_runs", "false_alarm_rate"]:
        assert list(ours[col]) == list(theirs[col]), col
    assert list(ours["guaranteed"]) == list(theirs["guaranteed"])
    ev = json.loads((tmp_path / "e" / "eval.json").read_text())["evaluations"]
    assert [e["lead_times_s"] for e in ev] == list(ours["lead_times_s"])


def test_online_equals_monitor_run(model, cli, tmp_path):
    model.save(tmp_path / "m")
    df, pos = toposafe.simulate("collision", runs=1, run_index=700, steps=300,
                                record_positions=True, progress=False)
    p = pos[0]
    lines = ["step,agent,x,y"]
    for k in range(p.shape[0]):
        for a in range(p.shape[1]):
            lines.append(f"{k},{a},{float(p[k, a, 0])!r},{float(p[k, a, 1])!r}")
    (tmp_path / "pos.csv").write_text("\n".join(lines) + "\n")
    out = cli("monitor", "run", "--model", tmp_path / "m", "--input", tmp_path / "pos.csv").stdout
    theirs = [json.loads(line) for line in out.splitlines()]
    theirs = [r for r in theirs if "score" in r]
    mon = model.online()
    ours = [r for r in (mon.push(step) for step in p) if r is not None]
    assert len(ours) == len(theirs) == 6
    for a, b in zip(ours, theirs):
        assert (a["step"], a["time"], a["score"], a["alarm"]) == (b["step"], b["time"], b["score"], b["alarm"])
        assert a["features"] == [b[f] for f in model.features]
    assert mon.steps == 300
    assert all(r["regions"] == {} for r in ours)


def test_online_follows_regions_as_the_cli(model, cli, tmp_path):
    model.save(tmp_path / "m")
    cli("simulate", "--preset", "collision", "--runs", 120, "--steps", 300, "--record-positions",
        "csv", "--quiet", "--out", tmp_path / "sim")
    cli("regions", "--dataset", tmp_path / "sim" / "runs.csv", "--label", "safe", "--epsilon", 0.3,
        "--out", tmp_path / "reg")
    path = tmp_path / "sim" / "positions" / "run_7.csv"
    out = cli("monitor", "run", "--model", tmp_path / "m", "--regions", tmp_path / "reg",
              "--input", path).stdout
    theirs = [r["regions"] for r in map(json.loads, out.splitlines()) if "score" in r]
    pos = pd.read_csv(path, float_precision="round_trip").sort_values(["step", "agent"])
    steps = pos[["x", "y"]].to_numpy().reshape(300, 20, 2)
    mon = model.online(regions=tmp_path / "reg")
    ours = [r["regions"] for r in (mon.push(s) for s in steps) if r is not None]
    assert ours == theirs and len(ours) == 6
    assert set(ours[0]) == {"classic", "ps", "cp"}


def test_recorded_runs_as_the_cli(model, cli, tmp_path):
    cli("simulate", "--preset", "collision", "--runs", 100, "--steps", 300, "--record-positions",
        "bin", "--quiet", "--out", tmp_path / "rec")
    cli("simulate", "--preset", "collision", "--runs", 40, "--run-index", 100, "--steps", 300,
        "--record-positions", "csv", "--quiet", "--out", tmp_path / "fresh")
    ours = toposafe.fit_monitor(dataset=tmp_path / "rec", label="safe", train=60, every=5.0,
                                window=30, epsilon=0.3, progress=False)
    ours.save(tmp_path / "py")
    # The fixture's model simulated the same experiment and seeds (0..59 train, 60..99
    # calibrate): the same model, byte for byte.
    assert (tmp_path / "py" / "model.json").read_text() == model._native.to_json()
    ev = ours.evaluate(dataset=tmp_path / "fresh", epsilons=(0.3,), progress=False)
    cli("monitor", "eval", "--model", tmp_path / "py", "--dataset", tmp_path / "fresh",
        "--epsilon", 0.3, "--out", tmp_path / "e")
    theirs = pd.read_csv(tmp_path / "e" / "eval.csv", float_precision="round_trip")
    assert list(ev["missed"]) == list(theirs["missed"]) and list(ev["runs"]) == [40, 40, 40]
    with pytest.raises(ValueError, match="dataset"):
        toposafe.fit_monitor("collision", dataset=tmp_path / "rec", progress=False)


def test_bad_input(model, tmp_path):
    mon = model.online()
    with pytest.raises(ValueError, match="expected \\(agents, 2\\)"):
        mon.push(np.zeros((20, 3)))
    mon.push(np.zeros((20, 2)) + np.arange(20)[:, None])
    with pytest.raises(ValueError, match="step 1: 19 agents; expected 20"):
        mon.push(np.zeros((19, 2)))
    with pytest.raises(ValueError, match="epsilon"):
        model.online(epsilon=1.5)
    model.save(tmp_path / "m")
    text = (tmp_path / "m" / "model.json").read_text().replace('"version": 2', '"version": 1', 1)
    (tmp_path / "old").mkdir()
    (tmp_path / "old" / "model.json").write_text(text)
    with pytest.raises(ValueError, match="version 1; expected a toposafe-monitor model of version 2"):
        toposafe.MonitorModel.load(tmp_path / "old")
    with pytest.raises(FileNotFoundError):
        toposafe.MonitorModel.load(tmp_path / "nowhere")
    with pytest.raises(ValueError, match="label"):
        toposafe.fit_monitor("collision", label="fast", progress=False)
