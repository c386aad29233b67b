#!/usr/bin/env bash
# Bounded fuzzing of the input readers (cargo-fuzz, libFuzzer) on the stable toolchain.
#   bash fuzz/run.sh [SECONDS_PER_TARGET]     (default 30)
# Seeds each corpus from the reference inputs, then replays fuzz/regressions/<target>/* (inputs that
# once crashed) and fuzzes each target for the given time. Exits non-zero on any crash.
set -euo pipefail
cd "$(dirname "$0")"
secs=${1:-30}
export RUSTC_BOOTSTRAP=1
command -v cargo-fuzz >/dev/null || cargo install cargo-fuzz --locked --version 0.13.2
ref_root=${TOPOSAFE_REFERENCE:-../reference}
mkdir -p corpus/config_yaml corpus/dataset_csv corpus/positions
cp ../crates/navsim/configs/*.yaml corpus/config_yaml/ 2>/dev/null || true
cp "$ref_root"/paper-data/repo_csv/*/configTopological.yaml corpus/config_yaml/ 2>/dev/null || true
head -c 4000 "$ref_root/paper-data/repo_csv/ExpTopologicalCollision/dataset.csv" > corpus/dataset_csv/paper.csv 2>/dev/null || true
head -c 4000 "$ref_root/paper-data/fixtures/collision_run2_positions.csv" > corpus/positions/fixture.csv 2>/dev/null || true
mkdir -p logs
# libFuzzer's progress goes to fuzz/logs/<target>.log; its tail is printed on a failure.
run() {
  local target=$1 log=logs/$1.log; shift
  if ! cargo fuzz run --release "$target" "$@" > "$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz: $target FAILED (crash input under fuzz/artifacts/$target; keep it in fuzz/regressions/$target)"
    return 1
  fi
  echo "fuzz: $target: $(grep -E 'DONE|Done' "$log" | tail -n 1)"
}
cargo fuzz build --release >/dev/null 2>logs/build.log || { tail -n 40 logs/build.log; exit 1; }
for target in config_yaml dataset_csv positions; do
  if [ -d "regressions/$target" ] && [ -n "$(ls -A "regressions/$target")" ]; then
    run "$target" "regressions/$target"/* -- -runs=0
  fi
  run "$target" "corpus/$target" -- -max_total_time="$secs" -max_len=8192
done
echo "fuzz: all targets ran ${secs}s without a crash"
