#!/usr/bin/env bash
# SkopeRules benchmark: the paper's full experiment on its topological collision split (both models:
# target = collision and target = no collision, each a RandomizedSearchCV of 10 draws x 5 folds plus
# the refit), with our `toposafe rules skope --compat paper` and with skope-rules 1.0.1 (xai venv,
# scripts/skope_ref.py search, PyPI OOB behaviour) in the same run. Prints both wall times and the ratio.
# Usage: scripts/bench_skope.sh [N_ITER]   (default 10, the paper's; smaller for a quicker run)
set -euo pipefail
cd "$(dirname "$0")/.."
N_ITER="${1:-10}"
REF=${TOPOSAFE_REFERENCE:-reference}/paper-data/repo_csv/ExpTopologicalCollision
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT

cargo build --release -q -p toposafe
[ -x target/pyenv/xai/bin/python ] || bash scripts/pyenv.sh xai >/dev/null
PY=target/pyenv/xai/bin/python

# Train CSV for the Python peer: the 4 entropy statistics and y = collision (output > 0).
"$PY" - "$REF/train.csv" "$TMP/train.csv" <<'PYEOF'
import sys, pandas as pd
d = pd.read_csv(sys.argv[1])
out = d[["meanEntropy", "medianEntropy", "stdsEntropy", "iqrsEntropy"]].copy()
out["y"] = (d["output"] > 0).astype(int)
out.to_csv(sys.argv[2], index=False, float_format="%.17g")
PYEOF

t0=$(date +%s.%N)
target/release/toposafe rules skope --dataset "$REF/dataset.csv" --split-dir "$REF" --label safe \
  --features topological --compat paper --n-iter "$N_ITER" --out "$TMP/ours"
t1=$(date +%s.%N)
"$PY" scripts/skope_ref.py search --train "$TMP/train.csv" --oob pypi --n-iter "$N_ITER" > "$TMP/py_bad.json"
"$PY" scripts/skope_ref.py search --train "$TMP/train.csv" --oob pypi --n-iter "$N_ITER" --flip > "$TMP/py_good.json"
t2=$(date +%s.%N)

ours=$(echo "$t1 - $t0" | bc -l)
py=$(echo "$t2 - $t1" | bc -l)
printf 'threads (RAYON_NUM_THREADS): %s\n' "${RAYON_NUM_THREADS:-all cores}"
printf 'toposafe rules skope (both models, search n_iter=%s): %.2f s\n' "$N_ITER" "$ours"
printf 'skope-rules 1.0.1 RandomizedSearchCV (both models):   %.2f s\n' "$py"
printf 'speed-up: %.1fx\n' "$(echo "$py / $ours" | bc -l)"
"$PY" - "$TMP/ours/skope_rules.json" "$TMP/py_bad.json" "$TMP/py_good.json" <<'PYEOF'
import json, sys
ours = json.load(open(sys.argv[1]))["models"]
for m, path in zip(ours, sys.argv[2:]):
    py = json.load(open(path))
    same = [r["rule"] for r in m["rules"]] == [r[0] for r in py["rules"]]
    print(f'{m["model"]}: {len(m["rules"])} rules (ours) vs {len(py["rules"])} (skope-rules); '
          f'best params ours {m["best_params"]} vs {py["best_params"]}; identical rule strings: {same}')
PYEOF
