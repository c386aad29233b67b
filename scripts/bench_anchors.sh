#!/usr/bin/env bash
# Anchors speed: toposafe vs the real anchor-exp 0.0.2.0 in the same run, on the paper's border
# points (collision PS region, the paper's exported SVM, --compat paper settings: threshold 0.5).
#
#   scripts/bench_anchors.sh [EXPERIMENT] [METHOD] [THREADS]     (defaults: ExpTopologicalCollision ps 1)
#
# toposafe's time per point = (full run - a run that stops right after border selection) / points,
# so loading the data and scoring the test/calibration rows are not counted. anchor-exp's time per
# point is measured around each explain_instance call (scripts/anchors_ref.py), same points,
# same classifier (sign(rho_bar - rho_eps) from the exported dual solution).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exp=${1:-ExpTopologicalCollision}
method=${2:-ps}
threads=${3:-1}
ref_root=${TOPOSAFE_REFERENCE:-$root/reference}
ref="$ref_root/paper-data"
label=safe; [ "$exp" = ExpTopologicalDeadlock ] && label=efficient
features=topological; [ "$exp" = ExpBehaviorCollision ] && features=behavior
cd "$root"
cargo build --release -q -p toposafe
bash scripts/pyenv.sh xai
py="$root/target/pyenv/xai/bin/python"
bin="$root/target/release/toposafe"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
common=(rules anchors --dataset "$ref/repo_csv/$exp/dataset.csv" --split-dir "$ref/repo_csv/$exp"
        --label "$label" --features "$features" --region "$method" --compat paper
        --model-from "$ref/svm_models/${exp}_svm_params.json")
now() { date +%s.%N; }
t0=$(now)
RAYON_NUM_THREADS=$threads "$bin" "${common[@]}" --border 1e-300 --out "$tmp/none" 2>/dev/null || true
t1=$(now)
RAYON_NUM_THREADS=$threads "$bin" "${common[@]}" --out "$tmp/out"
t2=$(now)
"$py" - "$tmp/out/anchors.json" "$ref/repo_csv/$exp/test.csv" "$tmp/points.csv" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
feats = doc["features"]
lines = open(sys.argv[2]).read().splitlines()
head = lines[0].split(",")
idx = [head.index(f) for f in feats]
with open(sys.argv[3], "w") as f:
    f.write(",".join(feats) + "\n")
    for p in doc["points"]:
        v = lines[1 + p["test_row"]].split(",")
        f.write(",".join(v[i] for i in idx) + "\n")
PY
"$py" scripts/anchors_ref.py --train "$ref/repo_csv/$exp/train.csv" --points "$tmp/points.csv" \
    --model paper-svm --svm-dir "$ref/svm_models" --experiment "$exp" --method "$method" \
    --threshold 0.5 --seed 0 > "$tmp/ref.jsonl"
"$py" - "$tmp/out/anchors.json" "$tmp/ref.jsonl" "$t0" "$t1" "$t2" "$threads" <<'PY'
import json, sys
doc = json.load(open(sys.argv[1]))
ref = [json.loads(l) for l in open(sys.argv[2])]
t0, t1, t2 = map(float, sys.argv[3:6])
n = doc["explained"]
ours = (t2 - t1 - (t1 - t0)) / n
theirs = sum(r["seconds"] for r in ref) / len(ref)
samples = sum(p["n_samples"] for p in doc["points"]) / n
print("points explained: %d (mean %.0f labelled samples per point)" % (n, samples))
print("toposafe  (%s thread(s)): %8.2f ms per point (full run %.2f s, load+score %.2f s)"
      % (sys.argv[6], ours * 1e3, t2 - t1, t1 - t0))
print("anchor-exp 0.0.2.0      : %8.2f ms per point" % (theirs * 1e3))
print("speed-up                : %8.1fx" % (theirs / ours))
PY
