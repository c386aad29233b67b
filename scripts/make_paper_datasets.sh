#!/usr/bin/env bash
# Regenerates the paper's three runs tables with toposafe's own simulator (navground-0.2 semantics,
# seeds 0..9999) and writes them in the paper's `dataset.csv` layout into reference/paper-data/repo_csv:
#   ExpTopologicalCollision/dataset.csv   configTopological.yaml (sigma_max 0.1, 2000 steps)
#   ExpTopologicalDeadlock/dataset.csv    configTopological.yaml (sigma_max 0.5, 2000 steps); also the
#                                         victosdur77 SafeNavigation folder (the same runs)
#   ExpBehaviorCollision/dataset.csv      config_used_for_dataset_steps3000.yaml (3000 steps)
# The values are written as Python reprs (as pandas wrote the published files), so each file is
# byte-identical to the published one; reference/README.md records the published files' SHA-256 and
# crates/toposafe/tests/vendored_data.rs checks them (and re-simulates a subset of seeds).
#
# Usage: scripts/make_paper_datasets.sh [--threads K] [--runs N] [--bin PATH]   (about 13 min on 2 cores)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
threads=2
runs=10000
bin="$root/target/release/toposafe"
while [ $# -gt 0 ]; do
  case "$1" in
    --threads) threads="$2"; shift 2 ;;
    --runs) runs="$2"; shift 2 ;;
    --bin) bin="$2"; shift 2 ;;
    *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
[ -x "$bin" ] || (cd "$root" && cargo build --release -p toposafe)
repo="$root/reference/paper-data/repo_csv"
work="$root/target/paper-datasets"
mkdir -p "$work"
sim() { # name config
  local name=$1 config=$2
  echo "simulating $name ($runs runs, $threads threads)" >&2
  "$bin" simulate --config "$config" --runs "$runs" --threads "$threads" --out "$work/$name" --force --quiet
}
sim collision "$repo/ExpTopologicalCollision/configTopological.yaml"
sim deadlock "$repo/ExpTopologicalDeadlock/configTopological.yaml"
sim behavior "$repo/ExpBehaviorCollision/config_used_for_dataset_steps3000.yaml"
python3 - "$work" "$repo" <<'PY'
import csv, sys
work, repo = sys.argv[1], sys.argv[2]
topo = [('mean_entropy', 'meanEntropy'), ('median_entropy', 'medianEntropy'),
        ('std_entropy', 'stdsEntropy'), ('iqr_entropy', 'iqrsEntropy')]
params = [('safety_margin', 'SafetyMargin'), ('eta', 'Eta'), ('tau', 'Tau')]
layouts = {
    'collision': (['ExpTopologicalCollision'], params + [('collisions', 'NumberOfCollisions')] + topo),
    'deadlock': (['ExpTopologicalDeadlock', 'ExpTopologicalSafeNavigation_victosdur77_only'],
                 params + [('collisions', 'NumberOfCollisions'), ('deadlocks', 'NumberOfDeadlocks')] + topo),
    'behavior': (['ExpBehaviorCollision'], params + [('collisions', 'NumberOfCollisions')]),
}
counts = {'collisions', 'deadlocks'}
for name, (folders, cols) in layouts.items():
    rows = list(csv.DictReader(open(f'{work}/{name}/runs.csv')))
    assert [int(r['seed']) for r in rows] == list(range(len(rows))), 'rows must be seeds 0..N-1'
    lines = [','.join(b for _, b in cols)]
    for r in rows:
        lines.append(','.join(str(int(r[a])) if a in counts else repr(float(r[a])) for a, _ in cols))
    text = '\n'.join(lines) + '\n'
    for folder in folders:
        with open(f'{repo}/{folder}/dataset.csv', 'w', newline='') as f:
            f.write(text)
        print(f'wrote {folder}/dataset.csv ({len(rows)} rows)', file=sys.stderr)
PY
(cd "$repo" && sha256sum */dataset.csv)
