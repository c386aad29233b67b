#!/usr/bin/env python3
"""Time navground's own experiment runner on a config (helper of scripts/bench_sim.sh).

Usage (navground022 or navground070 venv):
  python scripts/bench_sim_navground.py --config PATH --runs N [--threads T] [--first-seed S] [--steps K]

Runs seeds S..S+N-1 of the config with `Experiment.run(number_of_threads=T)` (navground's C++
runner, whole runs per thread, the config's record settings), timing only the run call (not the
Python start-up, YAML loading or import). Prints one line of JSON:
{"navground": version, "runs": N, "threads": T, "wall_s": ..., "s_per_run": ..., "world_steps": ...,
 "steps_per_s": ..., "collision_records": ...}.
"""
import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import navground_common as common  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('--config', required=True)
    ap.add_argument('--runs', type=int, required=True)
    ap.add_argument('--threads', type=int, default=1)
    ap.add_argument('--first-seed', type=int, default=0)
    ap.add_argument('--steps', type=int, default=None)
    a = ap.parse_args(argv)
    try:
        exp, _ = common.load_experiment(a.config, a.steps)
    except OSError as e:
        ap.error(f'--config: cannot read {a.config}: {e.strerror}')
    exp.number_of_runs = a.runs
    exp.run_index = a.first_seed
    t0 = time.perf_counter()
    exp.run(keep=True, number_of_threads=a.threads)
    wall = time.perf_counter() - t0
    runs = [exp.runs[s] for s in range(a.first_seed, a.first_seed + a.runs)]
    steps = sum(int(r.recorded_steps) for r in runs)
    coll = sum(len(r.collisions) for r in runs)
    print(json.dumps({
        'navground': common.navground_version(), 'runs': a.runs, 'threads': a.threads,
        'wall_s': wall, 's_per_run': wall / a.runs, 'world_steps': steps,
        'steps_per_s': steps / wall, 'collision_records': coll,
    }))


if __name__ == '__main__':
    main()
