#!/usr/bin/env python3
"""Statistical parity of two sets of simulated runs (e.g. toposafe vs the paper's dataset).

Usage (peers venv: numpy, scipy, pandas):
  python scripts/stat_parity.py OURS.csv PAPER.csv [--alpha 0.001] [--first-n N]

Either file may be a toposafe `runs.csv` (seed, safety_margin, eta, tau, steps, collisions,
deadlocks, mean_entropy, median_entropy, std_entropy, iqr_entropy, ...), the paper's `dataset.csv`
(SafetyMargin, Eta, Tau, NumberOfCollisions, [NumberOfDeadlocks], meanEntropy, medianEntropy,
stdsEntropy, iqrsEntropy; row i = seed i) or a scripts/navground_ref.py `runs.csv`
(n_collision_records, n_deadlocked_paper, meanEntropy, ...). Columns are matched by name.

Tests (each only when both files have the column):
  * P(collisions > 0), P(deadlocks > 0): two-sided two-proportion z-test with pooled variance
    (p = 1 when both samples are all-0 or all-1);
  * mean/median/std/iqr entropy: two-sided two-sample Kolmogorov-Smirnov (scipy ks_2samp,
    method 'auto'); NaN values (runs with no recorded step) are dropped first.
Prints one table row per test. Exit status: 0 if every p >= alpha, 1 if any p < alpha
(default alpha 0.001, per test, no multiplicity correction: 6 tests at 0.001 give a
family-wise false-alarm rate <= 0.6 %), 2 on bad input (missing file or no comparable column).

Informational (never fails): if both files identify seeds (a `seed` column, or row order for the
paper's dataset) the number of common seeds whose sampled (safety_margin, eta, tau) are equal and
the number whose compared metric columns are all equal (exact per-seed reproduction).
"""
import argparse
import math
import sys

import numpy as np
import pandas as pd
from scipy import stats

METRICS = {
    'collisions': ['collisions', 'NumberOfCollisions', 'n_collision_records'],
    'deadlocks': ['deadlocks', 'NumberOfDeadlocks', 'n_deadlocked_paper'],
    'mean_entropy': ['mean_entropy', 'meanEntropy'],
    'median_entropy': ['median_entropy', 'medianEntropy'],
    'std_entropy': ['std_entropy', 'stdsEntropy'],
    'iqr_entropy': ['iqr_entropy', 'iqrsEntropy'],
}
PARAMS = {
    'safety_margin': ['safety_margin', 'SafetyMargin'],
    'eta': ['eta', 'Eta'],
    'tau': ['tau', 'Tau'],
}
PROPORTIONS = ['collisions', 'deadlocks']
DISTRIBUTIONS = ['mean_entropy', 'median_entropy', 'std_entropy', 'iqr_entropy']


class BadInput(Exception):
    pass


def load(path):
    try:
        df = pd.read_csv(path, float_precision='round_trip')
    except FileNotFoundError:
        raise BadInput(f'{path}: no such file')
    except (pd.errors.ParserError, pd.errors.EmptyDataError, UnicodeDecodeError) as e:
        raise BadInput(f'{path}: not a CSV file ({e})')
    return df


def column(df, path, aliases):
    """The first alias present in df, as float64; None if absent."""
    for name in aliases:
        if name in df.columns:
            try:
                return pd.to_numeric(df[name], errors='raise').to_numpy(dtype=np.float64)
            except (ValueError, TypeError):
                raise BadInput(f'{path}: column {name!r} is not numeric')
    return None


def seeds_of(df):
    if 'seed' in df.columns:
        return df['seed'].to_numpy(dtype=np.int64)
    return np.arange(len(df), dtype=np.int64)


def two_proportion_z(x1, n1, x2, n2):
    """Two-sided pooled two-proportion z-test: (z, p)."""
    p = (x1 + x2) / (n1 + n2)
    var = p * (1 - p) * (1 / n1 + 1 / n2)
    if var == 0:
        return 0.0, 1.0
    z = (x1 / n1 - x2 / n2) / math.sqrt(var)
    return z, float(2 * stats.norm.sf(abs(z)))


def compare(ours, paper, ours_path, paper_path):
    """List of result dicts (test, stat, ours, paper, p)."""
    def paired(name):
        """(ours, paper) values of metric `name`, NaN dropped; None if either file lacks it."""
        a = column(ours, ours_path, METRICS[name])
        b = column(paper, paper_path, METRICS[name])
        if a is None or b is None:
            return None
        a, b = a[~np.isnan(a)], b[~np.isnan(b)]
        if len(a) == 0 or len(b) == 0:
            raise BadInput(f'column for {name}: no values')
        return a, b

    results = []
    for name in PROPORTIONS:
        ab = paired(name)
        if ab is None:
            continue
        a, b = ab
        xa, xb = int((a > 0).sum()), int((b > 0).sum())
        z, p = two_proportion_z(xa, len(a), xb, len(b))
        results.append({'test': f'P({name}>0)', 'method': 'z 2-prop', 'stat': z,
                        'ours': xa / len(a), 'paper': xb / len(b),
                        'n_ours': len(a), 'n_paper': len(b), 'p': p})
    for name in DISTRIBUTIONS:
        ab = paired(name)
        if ab is None:
            continue
        a, b = ab
        r = stats.ks_2samp(a, b)
        results.append({'test': name, 'method': 'KS 2-samp', 'stat': float(r.statistic),
                        'ours': float(np.median(a)), 'paper': float(np.median(b)),
                        'n_ours': len(a), 'n_paper': len(b), 'p': float(r.pvalue)})
    return results


def parameter_agreement(ours, paper, ours_path, paper_path):
    """(common seeds, seeds with identical sampled parameters) or None."""
    pa = [column(ours, ours_path, PARAMS[k]) for k in PARAMS]
    pb = [column(paper, paper_path, PARAMS[k]) for k in PARAMS]
    if any(x is None for x in pa + pb):
        return None
    ia = {s: i for i, s in enumerate(seeds_of(ours))}
    ib = {s: i for i, s in enumerate(seeds_of(paper))}
    common = sorted(set(ia) & set(ib))
    same = sum(all(x[ia[s]] == y[ib[s]] for x, y in zip(pa, pb)) for s in common)
    return len(common), same


def row_agreement(ours, paper, ours_path, paper_path):
    """(common seeds, seeds whose every shared metric column is equal, shared metric names)."""
    names = [k for k in METRICS
             if column(ours, ours_path, METRICS[k]) is not None
             and column(paper, paper_path, METRICS[k]) is not None]
    ia = {s: i for i, s in enumerate(seeds_of(ours))}
    ib = {s: i for i, s in enumerate(seeds_of(paper))}
    common = sorted(set(ia) & set(ib))
    if not names or not common:
        return None
    a = np.column_stack([column(ours, ours_path, METRICS[k]) for k in names])
    b = np.column_stack([column(paper, paper_path, METRICS[k]) for k in names])
    ra = a[[ia[s] for s in common]]
    rb = b[[ib[s] for s in common]]
    same = ((ra == rb) | (np.isnan(ra) & np.isnan(rb))).all(axis=1)
    return len(common), int(same.sum()), names


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument('ours')
    ap.add_argument('paper')
    ap.add_argument('--alpha', type=float, default=0.001,
                    help='fail (exit 1) if any p-value is below this (default 0.001)')
    ap.add_argument('--first-n', type=int, default=None,
                    help='use only the first N rows of PAPER (e.g. the seeds OURS covers)')
    a = ap.parse_args(argv)
    try:
        ours, paper = load(a.ours), load(a.paper)
        if a.first_n is not None:
            paper = paper.iloc[:a.first_n]
        results = compare(ours, paper, a.ours, a.paper)
        if not results:
            raise BadInput(f'{a.ours} and {a.paper} have no comparable metric column '
                           f'(expected one of {sorted(sum(METRICS.values(), []))})')
        agree = parameter_agreement(ours, paper, a.ours, a.paper)
        rows = row_agreement(ours, paper, a.ours, a.paper)
    except BadInput as e:
        print(f'error: {e}', file=sys.stderr)
        return 2
    print(f'ours:  {a.ours} ({len(ours)} runs)')
    print(f'paper: {a.paper} ({len(paper)} runs)')
    if agree is not None:
        print(f'sampled (safety_margin, eta, tau) identical for {agree[1]} of {agree[0]} common seeds')
    if rows is not None:
        print(f'all of {", ".join(rows[2])} identical for {rows[1]} of {rows[0]} common seeds')
    print(f'{"test":<18} {"method":<10} {"stat":>9} {"ours":>9} {"paper":>9} '
          f'{"n_ours":>7} {"n_paper":>7} {"p":>10}  verdict')
    failed = False
    for r in results:
        bad = r['p'] < a.alpha
        failed |= bad
        print(f'{r["test"]:<18} {r["method"]:<10} {r["stat"]:>9.4f} {r["ours"]:>9.4f} '
              f'{r["paper"]:>9.4f} {r["n_ours"]:>7} {r["n_paper"]:>7} {r["p"]:>10.3g}  '
              f'{"DIFFERENT" if bad else "ok"}')
    print('(proportion rows: ours/paper = P(count > 0); KS rows: ours/paper = medians)')
    print(f'result: {"FAIL" if failed else "PASS"} (alpha {a.alpha:g})')
    return 1 if failed else 0


if __name__ == '__main__':
    sys.exit(main())
