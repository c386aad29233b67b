#!/usr/bin/env python3
"""Record a navground experiment with the real navground 0.7 (venv `navground070`): its own
data.h5, the input of `toposafe import navground` (tests and the 1,000-run check).

  navground_record.py --config YAML --runs N --steps S --out DIR
                      [--behavior HL|ORCA] [--scenario Cross|Corridor] [--no-world] [--no-pose]
                      [--threads K]

Loads the toposafe/navground config YAML, sets runs, steps and the recording flags (pose,
collisions, deadlocks, world; --no-world / --no-pose leave those out), optionally swaps the first
group's behaviour for ORCA (sampling safety_margin in [0, 0.1] m and time_horizon in [1, 5] s,
once per run) and the scenario for a Corridor (length 8 m, width 2 m), runs it with
save_directory DIR and prints the path of the data.h5 navground wrote.
"""
import argparse
import glob
import os

import yaml


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--config", required=True)
    ap.add_argument("--runs", type=int, required=True)
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--behavior", choices=["HL", "ORCA"], default="HL")
    ap.add_argument("--scenario", choices=["Cross", "Corridor"], default="Cross")
    ap.add_argument("--no-world", action="store_true")
    ap.add_argument("--no-pose", action="store_true")
    ap.add_argument("--threads", type=int, default=1, help="navground's number_of_threads")
    a = ap.parse_args()
    with open(a.config) as f:
        cfg = yaml.safe_load(f)
    cfg.update(
        runs=a.runs,
        steps=a.steps,
        save_directory=os.path.abspath(a.out),
        record_pose=not a.no_pose,
        record_collisions=True,
        record_deadlocks=True,
        record_world=not a.no_world,
    )
    group = cfg["scenario"]["groups"][0]
    if a.behavior == "ORCA":
        group["behavior"] = {
            "type": "ORCA",
            "optimal_speed": 0.12,
            "horizon": 5.0,
            "safety_margin": {"sampler": "uniform", "from": 0.0, "to": 0.1, "once": True},
            "time_horizon": {"sampler": "uniform", "from": 1.0, "to": 5.0, "once": True},
        }
    if a.scenario == "Corridor":
        cfg["scenario"] = {
            "type": "Corridor",
            "length": 8.0,
            "width": 2.0,
            "agent_margin": 0.1,
            "groups": [group],
        }
    os.makedirs(a.out, exist_ok=True)
    import navground.sim as sim

    exp = sim.load_experiment(yaml.safe_dump(cfg))
    exp.run(keep=False, number_of_threads=a.threads)
    found = glob.glob(os.path.join(os.path.abspath(a.out), "experiment_*", "data.h5"))
    if len(found) != 1:
        raise SystemExit(f"expected one data.h5 under {a.out}, found {found}")
    print(found[0])


if __name__ == "__main__":
    main()
