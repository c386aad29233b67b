#!/usr/bin/env bash
# Anchors speed: toposafe vs the real anchor-exp 0.0.2.0 in the same invocation, on the paper's
# border points (the paper's exported SVM, its region, margin < 0.05).
#
#   scripts/bench_anchors.sh [EXPERIMENT] [METHOD] [THREADS] [REPEATS]
#       (defaults: ExpTopologicalCollision ps 1 5)
#
# Both sides are timed around the explanations alone, inside their own process: toposafe by
# crates/pipeline/examples/bench_anchors.rs (explain_border over the border points, REPEATS times),
# anchor-exp by scripts/anchors_ref.py around each explain_instance call (every point REPEATS
# times). The comparison is like for like under anchor-exp's settings (--compat paper: threshold
# 0.5, greedy, quartiles, no validity check); toposafe's default mode (threshold 0.95, beam 4,
# 20 quantiles, 2000-sample validity check per accepted anchor) is timed too. Prints min and median
# over the repeats of the time per point, the ratios, and the load average.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
exp=${1:-ExpTopologicalCollision}
method=${2:-ps}
threads=${3:-1}
repeats=${4:-5}
ref="${TOPOSAFE_REFERENCE:-$root/reference}/paper-data"
label=safe; [ "$exp" = ExpTopologicalDeadlock ] && label=efficient
features=topological; [ "$exp" = ExpBehaviorCollision ] && features=behavior
cd "$root"
cargo build --release -q -p pipeline --example bench_anchors
bash scripts/pyenv.sh xai
py="$root/target/pyenv/xai/bin/python"
bench="$root/target/release/examples/bench_anchors"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "load average before: $(cut -d' ' -f1-3 /proc/loadavg)"
for mode in paper default; do
  RAYON_NUM_THREADS=$threads "$bench" "$ref/repo_csv/$exp" "$ref/svm_models/${exp}_svm_params.json" \
    "$label" "$features" "$method" "$mode" "$repeats" > "$tmp/$mode.out"
done
# The border points (those of the paper's region) for the peer, without the index column.
grep -v '^repeat ' "$tmp/paper.out" | cut -d, -f2- > "$tmp/points.csv"
"$py" scripts/anchors_ref.py --train "$ref/repo_csv/$exp/train.csv" --points "$tmp/points.csv" \
    --model paper-svm --svm-dir "$ref/svm_models" --experiment "$exp" --method "$method" \
    --threshold 0.5 --seed 0 --repeats "$repeats" > "$tmp/ref.jsonl"
echo "load average after:  $(cut -d' ' -f1-3 /proc/loadavg)"
"$py" - "$tmp/paper.out" "$tmp/default.out" "$tmp/ref.jsonl" "$threads" <<'PY'
import json, statistics, sys

def ours(path):
    per_point = []
    for line in open(path):
        if line.startswith("repeat "):
            f = line.split()
            n, s = int(f[3]), float(f[5])
            per_point.append(s / n)
    return n, per_point

n, paper = ours(sys.argv[1])
n_default, default = ours(sys.argv[2])
by_repeat = {}
for line in open(sys.argv[3]):
    r = json.loads(line)
    by_repeat.setdefault(r["repeat"], []).append(r["seconds"])
theirs = [sum(v) / len(v) for v in by_repeat.values()]
for t in paper + default + theirs:
    assert t > 0, "a non-positive time: the measurement is broken"
fmt = lambda v: "min %8.3f ms, median %8.3f ms" % (1e3 * min(v), 1e3 * statistics.median(v))
print("border points: %d, repeats: %d, toposafe threads: %s" % (n, len(paper), sys.argv[4]))
print("toposafe --compat paper : %s per point" % fmt(paper))
print("toposafe default mode   : %s per point (its own region's %d border points)" % (fmt(default), n_default))
print("anchor-exp 0.0.2.0      : %s per point" % fmt(theirs))
print("speed-up (paper settings): %.0fx on the minima, %.0fx on the medians"
      % (min(theirs) / min(paper), statistics.median(theirs) / statistics.median(paper)))
print("default mode vs anchor-exp's paper settings: %.0fx on the medians"
      % (statistics.median(theirs) / statistics.median(default)))
PY
