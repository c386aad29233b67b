#!/usr/bin/env bash
# The 1,000-run import check (issue 15; not a test: about 500 MB of poses). Records RUNS (default
# 1000) runs of the paper's collision config (HL / Cross, 2000 steps) with the real navground
# 0.7.0 (pip, venv navground070), imports navground's data.h5 with `toposafe import navground`,
# simulates the same seeds with `toposafe simulate --semantics navground-0.7`, and compares the two
# runs tables byte for byte. Prints each step's time; exit 1 if the tables differ.
#   bash scripts/check_navground_import.sh [RUNS] [OUT_DIR] [THREADS]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=${1:-1000}
out=${2:-$root/target/navground-import-check}
threads=${3:-$(nproc)}
bash "$root/scripts/pyenv.sh" navground070
cargo build --release --quiet --manifest-path "$root/Cargo.toml" -p toposafe
bin=$root/target/release/toposafe
cfg=$root/crates/navsim/configs/collision.yaml
rm -rf "$out"
mkdir -p "$out"
t0=$(date +%s.%N)
"$root/target/pyenv/navground070/bin/python" "$root/scripts/navground_record.py" --config "$cfg" \
  --runs "$runs" --steps 2000 --out "$out/recording" --threads "$threads" 2>&1 | grep -v deprecated
t1=$(date +%s.%N)
"$bin" -q import navground "$out/recording" --out "$out/imported" --threads "$threads"
t2=$(date +%s.%N)
"$bin" -q simulate --config "$cfg" --runs "$runs" --semantics navground-0.7 --threads "$threads" --out "$out/simulated"
t3=$(date +%s.%N)
size=$(du -sh "$out/recording" | cut -f1)
printf 'navground 0.7.0 recording: %d runs, %s, %.1f s (%s threads)\n' "$runs" "$size" "$(echo "$t1 - $t0" | bc)" "$threads"
printf 'toposafe import navground: %.1f s\n' "$(echo "$t2 - $t1" | bc)"
printf 'toposafe simulate --semantics navground-0.7: %.1f s\n' "$(echo "$t3 - $t2" | bc)"
if cmp -s "$out/imported/runs.csv" "$out/simulated/runs.csv"; then
  echo "runs tables identical: $runs runs, $(sha256sum < "$out/imported/runs.csv" | cut -c1-16)"
else
  echo "runs tables DIFFER:"; diff "$out/imported/runs.csv" "$out/simulated/runs.csv" | head -n 10
  exit 1
fi
