#!/usr/bin/env bash
# Regenerates all 10,000 runs of both paper datasets with `toposafe simulate` (navground-0.2
# semantics, the embedded paper configs) and compares them column by column with the published
# dataset.csv files (reference/paper-data/repo_csv/ExpTopological{Collision,Deadlock}).
#
# Usage: scripts/check_paper_regen.sh [--threads K] [--runs N] [--out DIR] [--bin PATH]
# Prints, per dataset, the number of rows compared and the number of differing values per column,
# and exits 1 if any value differs. Values are compared as float64 numbers (the paper wrote
# Python reprs; toposafe writes shortest round-trip reprs of the same numbers).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
threads=2
runs=10000
out="$root/target/paper-regen"
bin="$root/target/release/toposafe"
while [ $# -gt 0 ]; do
  case "$1" in
    --threads) threads="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
ref_root="${TOPOSAFE_REFERENCE:-$root/reference}"
if [ ! -x "$bin" ]; then
  (cd "$root" && cargo build --release -p toposafe)
fi
py="$root/target/pyenv/peers/bin/python"
[ -x "$py" ] || bash "$root/scripts/pyenv.sh" peers >/dev/null
mkdir -p "$out"
status=0
for exp in collision deadlock; do
  case $exp in
    collision) ref="$ref_root/paper-data/repo_csv/ExpTopologicalCollision/dataset.csv" ;;
    deadlock) ref="$ref_root/paper-data/repo_csv/ExpTopologicalDeadlock/dataset.csv" ;;
  esac
  start=$(date +%s.%N)
  "$bin" simulate --preset "$exp" --runs "$runs" --threads "$threads" --out "$out/$exp" --force --quiet
  end=$(date +%s.%N)
  echo "$exp: $runs runs with $threads thread(s) in $(echo "$end - $start" | bc) s"
  "$py" - "$out/$exp/runs.csv" "$ref" <<'PY' || status=1
import sys
import numpy as np
import pandas as pd
ours = pd.read_csv(sys.argv[1], float_precision='round_trip')
ref = pd.read_csv(sys.argv[2], float_precision='round_trip').iloc[ours.seed.values]
pairs = [('safety_margin', 'SafetyMargin'), ('eta', 'Eta'), ('tau', 'Tau'),
         ('collisions', 'NumberOfCollisions'), ('deadlocks', 'NumberOfDeadlocks'),
         ('mean_entropy', 'meanEntropy'), ('median_entropy', 'medianEntropy'),
         ('std_entropy', 'stdsEntropy'), ('iqr_entropy', 'iqrsEntropy')]
bad_rows = np.zeros(len(ours), bool)
for a, b in pairs:
    if b not in ref:
        continue
    d = ours[a].values != ref[b].values
    bad_rows |= d
    seeds = ours.seed.values[d]
    print(f'  {a:15s} vs {b:19s}: {d.sum():5d} differ' + (f' (first seeds {list(seeds[:10])})' if d.any() else ''))
print(f'  rows compared {len(ours)}, identical {int((~bad_rows).sum())}, differing {int(bad_rows.sum())}')
sys.exit(1 if bad_rows.any() else 0)
PY
done
exit $status
