#!/usr/bin/env python3
"""Times persistent entropy per 20-point cloud: toposafe's `topo` crate (criterion bench
`crates/topo/benches/entropy.rs`) against the paper's way (gudhi RipsComplex + persistence() +
capped infinite bar + entropy in Python, scipy distance_matrix for the diameter), on the same
clouds in the same run; prints both and the ratio.

Usage (from the workspace root; needs the `peers` venv, made by scripts/pyenv.sh peers):
    target/pyenv/peers/bin/python scripts/bench_entropy.py [--clouds 1000] [--repeats 3]
"""
import argparse
import json
import os
import pathlib
import resource
import subprocess
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
import gudhi_ref  # noqa: E402
from bench_clouds import write_clouds  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--clouds", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=3)
    args = ap.parse_args()

    path = ROOT / "target" / "bench-entropy" / "clouds.csv"
    pts = write_clouds(args.clouds, path)

    env = dict(os.environ, TOPO_BENCH_CLOUDS=str(path))
    subprocess.run(
        ["cargo", "bench", "-p", "topo", "--bench", "entropy", "--", "--noplot",
         "entropy_20pt/workspace_paper|entropy_20pt/persistent_entropy_paper"],
        cwd=ROOT, env=env, check=True,
    )
    crit = ROOT / "target" / "criterion" / "entropy_20pt"
    ours = {}
    for name in ["workspace_paper", "persistent_entropy_paper"]:
        est = json.loads((crit / name / "new" / "estimates.json").read_text())
        ours[name] = est["mean"]["point_estimate"] * 1e-9

    # CPU time (user + sys) per cloud: less sensitive than wall time to other jobs on the machine.
    build = subprocess.run(
        ["cargo", "bench", "-p", "topo", "--bench", "entropy", "--no-run", "--message-format=json"],
        cwd=ROOT, check=True, capture_output=True, text=True,
    )
    exe = [json.loads(l)["executable"] for l in build.stdout.splitlines()
           if '"executable":"' in l and json.loads(l).get("target", {}).get("name") == "entropy"][-1]
    loop_n = 2_000_000
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    subprocess.run([exe], env=dict(env, TOPO_BENCH_LOOP=str(loop_n)), check=True, capture_output=True)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    ours_cpu = (after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime) / loop_n

    gudhi_wall = gudhi_cpu = float("inf")
    clouds = list(pts)
    for _ in range(args.repeats):
        start, start_cpu = time.perf_counter(), time.process_time()
        for points in clouds:
            maxd, diag = gudhi_ref.paper_diagram(points)
            diag[np.isinf(diag)] = maxd
            round(gudhi_ref.entropy_of(diag, sum), 4)
        gudhi_wall = min(gudhi_wall, (time.perf_counter() - start) / len(clouds))
        gudhi_cpu = min(gudhi_cpu, (time.process_time() - start_cpu) / len(clouds))

    print(f"clouds: {args.clouds} x 20 points (float32, uniform in [-2,2]^2), same file for both")
    print(f"load average at the end: {os.getloadavg()[0]:.1f} on {os.cpu_count()} CPUs")
    print(f"gudhi, paper's way (best of {args.repeats}): wall {gudhi_wall * 1e6:8.2f} us/cloud, "
          f"CPU {gudhi_cpu * 1e6:8.2f} us/cloud")
    for name, s in ours.items():
        print(f"topo {name} (criterion mean, wall): {s * 1e6:7.3f} us/cloud, "
              f"ratio gudhi/topo = {gudhi_wall / s:5.0f}x")
    print(f"topo persistent_entropy (CPU, {loop_n} calls): {ours_cpu * 1e6:7.3f} us/cloud, "
          f"ratio gudhi/topo = {gudhi_cpu / ours_cpu:5.0f}x")


if __name__ == "__main__":
    main()
