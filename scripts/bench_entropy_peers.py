#!/usr/bin/env python3
"""Persistent entropy of 20-point clouds: toposafe against ripser.py and giotto-ph, the fast peers,
in the same invocation, on the same clouds (the gudhi comparison is scripts/bench_entropy.py).

The quantity is the same everywhere: H0 Vietoris-Rips barcode, the infinite bar capped at the
cloud's diameter, Shannon entropy (natural log) of the bar lengths; the script checks that the
three agree on every cloud before timing. Timed, min and median over --repeats:
  - toposafe `entropy --points FILE` as a whole process (CSV parsing and output included);
  - ripser.py, one `ripser(points, maxdim=0)` call per cloud;
  - giotto-ph, one `ripser_parallel` call per cloud, and batched over all clouds
    (`gph.python.ripser_parallel` per cloud in a thread pool is not offered, so "batched" is
    giotto-ph's `n_threads` inside each call: 1 and the CPU count);
  - the peers' time includes the entropy computed from their barcode in numpy.

Usage (from the workspace root): bash scripts/pyenv.sh entropy &&
    target/pyenv/entropy/bin/python scripts/bench_entropy_peers.py [--clouds 2000] [--repeats 5]
"""
import argparse
import os
import pathlib
import statistics
import subprocess
import sys
import time

import numpy as np
from gph import ripser_parallel
from ripser import ripser

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "scripts"))
from bench_clouds import write_clouds  # noqa: E402


def entropy_from_h0(dgm, diameter):
    lengths = dgm[:, 1] - dgm[:, 0]
    lengths = np.where(np.isinf(lengths), diameter - dgm[:, 0], lengths)
    lengths = lengths[lengths > 0]
    if len(lengths) == 0:
        return 0.0
    p = lengths / lengths.sum()
    return float(-(p * np.log(p)).sum())


def diameter(points):
    d = points[:, None, :] - points[None, :, :]
    return float(np.sqrt((d * d).sum(-1)).max())


def run_ripser(clouds):
    return [entropy_from_h0(ripser(c, maxdim=0)["dgms"][0], diameter(c)) for c in clouds]


def run_gph(clouds, threads):
    return [entropy_from_h0(ripser_parallel(c, maxdim=0, n_threads=threads)["dgms"][0], diameter(c))
            for c in clouds]


def timed(fn, repeats):
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return min(times), statistics.median(times)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--clouds", type=int, default=2000)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    # float32 positions, as the simulator's; the peers get them widened to float64 exactly.
    path = ROOT / "target" / "bench-entropy" / "clouds-peers.csv"
    pts32 = write_clouds(args.clouds, path)
    clouds = [c.astype(np.float64) for c in pts32]
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "toposafe"], cwd=ROOT, check=True)
    exe = str(ROOT / "target" / "release" / "toposafe")

    def ours():
        r = subprocess.run([exe, "entropy", "--points", str(path)], check=True,
                           capture_output=True, text=True, env=dict(os.environ, RAYON_NUM_THREADS="1"))
        return r.stdout

    rows = ours().splitlines()[1:]
    topo = [float(r.split(",")[2]) for r in rows]
    rip, gph1 = run_ripser(clouds), run_gph(clouds, 1)
    worst = max(max(abs(a - b), abs(a - c)) for a, b, c in zip(topo, rip, gph1))
    assert worst < 1e-6, f"the peers compute another quantity (largest difference {worst})"

    n = args.clouds
    cpus = os.cpu_count()
    t_ours = timed(ours, args.repeats)
    t_rip = timed(lambda: run_ripser(clouds), args.repeats)
    t_gph1 = timed(lambda: run_gph(clouds, 1), args.repeats)
    t_gphn = timed(lambda: run_gph(clouds, cpus), args.repeats)
    dgms = [ripser(c, maxdim=0)["dgms"][0] for c in clouds]
    t_post = timed(lambda: [entropy_from_h0(d, diameter(c)) for d, c in zip(dgms, clouds)], args.repeats)
    us = lambda t: f"min {t[0] / n * 1e6:8.2f} us, median {t[1] / n * 1e6:8.2f} us per cloud"
    print(f"{n} clouds x 20 points; largest entropy difference between the three: {worst:.1e}")
    print(f"load average: {' '.join(f'{x:.2f}' for x in os.getloadavg())} on {cpus} CPUs")
    print(f"toposafe entropy (whole process, 1 thread): {us(t_ours)}")
    print(f"ripser.py 0.6.15                          : {us(t_rip)}")
    print(f"giotto-ph 0.2.4, n_threads=1              : {us(t_gph1)}")
    print(f"giotto-ph 0.2.4, n_threads={cpus}              : {us(t_gphn)}")
    print(f"  (the peers' share spent in the numpy diameter + entropy: {us(t_post)})")
    for name, t in [("ripser.py", t_rip), ("giotto-ph 1 thread", t_gph1), (f"giotto-ph {cpus} threads", t_gphn)]:
        print(f"ratio {name}/toposafe: {t[0] / t_ours[0]:6.1f}x min, {t[1] / t_ours[1]:6.1f}x median")


if __name__ == "__main__":
    main()
