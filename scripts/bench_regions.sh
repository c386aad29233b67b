#!/usr/bin/env bash
# Fit + calibrate on the paper's collision split (4000 train + 5000 calibration rows):
# toposafe's safety crate (release build) against scikit-learn 1.6.1 in the same run.
# usage: scripts/bench_regions.sh [REPEATS]   (default 7)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
repeats="${1:-7}"
ref_root="${TOPOSAFE_REFERENCE:-$root/reference}"
exp="$ref_root/paper-data/repo_csv/ExpTopologicalCollision"
py="$root/target/pyenv/peers/bin/python"
[ -x "$py" ] || bash "$root/scripts/pyenv.sh" peers >/dev/null
cargo build --release -q -p safety --example bench_regions --manifest-path "$root/Cargo.toml"
ours=$("$root/target/release/examples/bench_regions" "$exp" "$repeats")
peer=$("$py" "$root/scripts/sklearn_bench_regions.py" "$exp" "$repeats")
echo "$ours"
echo "$peer"
t_ours=$(echo "$ours" | sed -E 's/.*median ([0-9.]+) s.*/\1/')
t_peer=$(echo "$peer" | sed -E 's/.*median ([0-9.]+) s.*/\1/')
m_ours=$(echo "$ours" | sed -E 's/.* min ([0-9.]+) s.*/\1/')
m_peer=$(echo "$peer" | sed -E 's/.* min ([0-9.]+) s.*/\1/')
echo "load average: $(cut -d' ' -f1-3 /proc/loadavg)"
awk -v a="$t_ours" -v b="$t_peer" -v c="$m_ours" -v d="$m_peer" 'BEGIN { printf "ratio toposafe / sklearn = %.2f median, %.2f min (threads: RAYON_NUM_THREADS=%s)\n", a / b, c / d, ENVIRON["RAYON_NUM_THREADS"] }'
