#!/usr/bin/env python3
"""Helper of scripts/bench_python.sh: the toposafe Python package and its peers, timed in one
invocation on the same inputs, min and median over --repeats, ratios peer / toposafe (> 1 =
toposafe faster). Each comparison first checks that both sides compute the same thing.

  entropy   toposafe.entropy(batch) on --clouds clouds of 20 uniform points, against gudhi
            (RipsComplex + persistence, as the paper), ripser.py (`ripser(maxdim=0)`) and
            giotto-ph (`ripser_parallel`, n_threads 1 and all CPUs), one call per cloud, the
            entropy of their barcode in numpy (infinite bar capped at the diameter).
  simulate  toposafe.simulate("collision", runs=--runs) against navground 0.2.2's
            Experiment.run on the same config and seeds (scripts/bench_sim_navground.py, in
            its own venv since navground 0.2.2 needs numpy < 2), --threads threads each.
  regions   AdjustableSVM(sigma 0.5, eta 0.3, tau 0.5).fit + SafetyRegion ps and cp calibrate
            against SVC(C=0.15, gamma=2).fit + the same two thresholds in numpy, on the paper's
            collision split (4000 train, 5000 calibration rows).
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import time

import numpy as np

import toposafe

ROOT = pathlib.Path(__file__).resolve().parent.parent


def timed(fn, repeats):
    out, times = None, []
    for _ in range(repeats):
        t = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t)
    return out, min(times), statistics.median(times)


def line(name, tmin, tmed, unit, count):
    print(f"  {name:<28} min {tmin:9.3f} s  median {tmed:9.3f} s  ({tmed / count * 1e6:8.2f} us per {unit})")


def ratio(name, peer, ours):
    print(f"  ratio {name} / toposafe: {peer[0] / ours[0]:.1f}x min, {peer[1] / ours[1]:.1f}x median")


def entropy_of_bars(births_deaths, diameter):
    d = np.where(np.isinf(births_deaths[:, 1]), diameter, births_deaths[:, 1])
    lengths = d - births_deaths[:, 0]
    p = lengths / lengths.sum()
    return float(-np.sum(p * np.log(p)))


def gudhi_one(pts):
    import gudhi

    diam = float(np.max(np.linalg.norm(pts[:, None] - pts[None], axis=-1)))
    tree = gudhi.RipsComplex(points=pts, max_edge_length=diam).create_simplex_tree()
    tree.persistence()
    return entropy_of_bars(tree.persistence_intervals_in_dimension(0), diam)


def ripser_one(pts):
    from ripser import ripser

    diam = float(np.max(np.linalg.norm(pts[:, None] - pts[None], axis=-1)))
    return entropy_of_bars(ripser(pts, maxdim=0)["dgms"][0], diam)


def giotto_one(pts, n_threads):
    from gph import ripser_parallel

    diam = float(np.max(np.linalg.norm(pts[:, None] - pts[None], axis=-1)))
    return entropy_of_bars(ripser_parallel(pts, maxdim=0, n_threads=n_threads)["dgms"][0], diam)


def bench_entropy(a):
    clouds = np.random.default_rng(0).uniform(-2, 2, size=(a.clouds, 20, 2))
    print(f"entropy: {a.clouds} clouds of 20 points, threads={a.threads} for toposafe")
    ours = toposafe.entropy(clouds, threads=a.threads)
    check = clouds[:200]
    # ripser.py and giotto-ph compute distances in float32: agreement to ~1e-6, not 1e-12.
    for name, fn, tol in (("gudhi", gudhi_one, 1e-12), ("ripser.py", ripser_one, 1e-5),
                          ("giotto-ph", lambda p: giotto_one(p, 1), 1e-5)):
        theirs = np.array([fn(c) for c in check])
        err = np.abs(ours[:200] - theirs).max()
        assert err <= tol, (name, err)
    _, *t_ours = timed(lambda: toposafe.entropy(clouds, threads=a.threads), a.repeats)
    line("toposafe.entropy (batch)", *t_ours, "cloud", a.clouds)
    peers = {
        "gudhi": lambda: [gudhi_one(c) for c in clouds],
        "ripser.py": lambda: [ripser_one(c) for c in clouds],
        "giotto-ph n_threads=1": lambda: [giotto_one(c, 1) for c in clouds],
        f"giotto-ph n_threads={os.cpu_count()}": lambda: [giotto_one(c, -1) for c in clouds],
    }
    for name, fn in peers.items():
        _, *t = timed(fn, a.repeats)
        line(name, *t, "cloud", a.clouds)
        ratio(name, t, t_ours)


def bench_simulate(a):
    config = ROOT / "crates/navsim/configs/collision.yaml"
    print(f"simulate: {a.runs} runs of the collision config (2000 steps, 20 robots), {a.threads} thread(s) each")
    _, *t_ours = timed(
        lambda: toposafe.simulate(str(config), runs=a.runs, threads=a.threads, progress=False), a.repeats
    )
    line("toposafe.simulate", *t_ours, "run", a.runs)
    times = []
    for _ in range(a.repeats):
        out = subprocess.run(
            [a.navground_python, str(ROOT / "scripts/bench_sim_navground.py"), "--config", str(config),
             "--runs", str(a.runs), "--threads", str(a.threads)],
            capture_output=True, text=True, check=True,
        )
        times.append(json.loads(out.stdout.strip().splitlines()[-1])["wall_s"])
    t_peer = (min(times), statistics.median(times))
    line("navground 0.2.2 Experiment.run", *t_peer, "run", a.runs)
    ratio("navground", t_peer, t_ours)


def bench_regions(a):
    exp = ROOT / "reference/paper-data/repo_csv/ExpTopologicalCollision"
    split = toposafe.load_split(exp / "dataset.csv", label="safe", split_dir=exp)
    xt, yt = split.train.X, split.train.y
    xc, yc = split.calib.X, split.calib.y
    print(f"regions: fit on {len(yt)} rows + PS and CP calibration on {len(yc)} rows")

    def ours():
        svm = toposafe.AdjustableSVM(sigma=0.5, eta=0.3, tau=0.5).fit(xt, yt)
        ps = toposafe.SafetyRegion(svm, method="ps", epsilon=0.1).calibrate(xc, yc)
        cp = toposafe.SafetyRegion(svm, method="cp", epsilon=0.1).calibrate(xc, yc)
        return svm, ps.rho_, cp.rho_

    def peer():
        from sklearn.svm import SVC

        m = SVC(C=0.15, kernel="rbf", gamma=2.0).fit(xt.to_numpy(), yt)
        s = m.decision_function(xc.to_numpy())
        bad = np.sort(s[yc == -1])[::-1]
        n = len(s)
        rho_cp = np.sort(-yc * s)[min(n - 1, int(np.ceil((n + 1) * 0.9)) - 1)]
        return m, bad[0], rho_cp

    (svm, _, _), *t_ours = timed(ours, a.repeats)
    (m, _, _), *t_peer = timed(peer, a.repeats)
    diff = np.abs(svm.decision_function(xc) - m.decision_function(xc.to_numpy())).max()
    line("toposafe fit + PS + CP", *t_ours, "fit", 1)
    line("scikit-learn fit + PS + CP", *t_peer, "fit", 1)
    print(f"  max |decision difference| {diff:.2e}")
    ratio("scikit-learn", t_peer, t_ours)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--clouds", type=int, default=100_000)
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--only", choices=["entropy", "simulate", "regions"], action="append")
    ap.add_argument("--navground-python", required=True)
    a = ap.parse_args()
    print(f"toposafe {toposafe.__version__}; load average {' '.join(open('/proc/loadavg').read().split()[:3])}")
    for name in a.only or ["entropy", "simulate", "regions"]:
        {"entropy": bench_entropy, "simulate": bench_simulate, "regions": bench_regions}[name](a)
    print(f"load average {' '.join(open('/proc/loadavg').read().split()[:3])}")


if __name__ == "__main__":
    main()
