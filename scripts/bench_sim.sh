#!/usr/bin/env bash
# Benchmark: navground 0.2.2 and 0.7.0 (pip packages, their C++ experiment runner) vs
# `toposafe simulate` on the same config and seeds (0..N-1), 1 and 2 threads.
#
# Usage: bash scripts/bench_sim.sh [--runs N] [--config PATH] [--threads "1 2"] [--no-build]
#                                  [--navground-only] [--toposafe-only]
#   --runs N        runs (seeds 0..N-1) per measurement (default 20)
#   --config PATH   navground experiment YAML (default: the paper's sigma_max 0.1 config)
#   --threads LIST  thread counts to measure (default "1 2")
#   --no-build      do not run `cargo build --release -p toposafe` (use the existing binary)
#   --navground-only / --toposafe-only   measure one side only
# Environment: TOPOSAFE_BIN = toposafe binary to time (default target/release/toposafe).
# Prints wall seconds, seconds per run (wall / N) and world steps/s for each, the ratio
# navground / toposafe (> 1 = toposafe faster) and the 1 -> 2 thread scaling.
# Timing covers navground's Experiment.run only (no Python start-up) and toposafe's whole process
# (start-up, YAML parsing, writing its output), so the ratio is conservative for toposafe.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=20
config="$root/../shared/reference/paper-data/repo_csv/ExpTopologicalCollision/configTopological.yaml"
[ -f "$config" ] || config=/work/shared/reference/paper-data/repo_csv/ExpTopologicalCollision/configTopological.yaml
threads="1 2"
build=1
do_ng=1
do_ts=1
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=${2:?--runs needs a value}; shift 2 ;;
    --config) config=${2:?--config needs a value}; shift 2 ;;
    --threads) threads=${2:?--threads needs a value}; shift 2 ;;
    --no-build) build=0; shift ;;
    --navground-only) do_ts=0; shift ;;
    --toposafe-only) do_ng=0; shift ;;
    -h|--help) sed -n '2,17p' "$0"; exit 0 ;;
    *) echo "bench_sim.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "bench_sim.sh: --runs: expected a positive integer, got '$runs'" >&2; exit 2; }
[ -f "$config" ] || { echo "bench_sim.sh: --config: no such file '$config'" >&2; exit 2; }
config=$(cd "$(dirname "$config")" && pwd)/$(basename "$config")

declare -A per_run   # key "impl/threads" -> seconds per run
results=()
record() {  # impl threads wall steps_per_s
  local spr
  spr=$(awk -v w="$3" -v n="$runs" 'BEGIN { printf "%.4f", w / n }')
  per_run["$1/$2"]=$spr
  results+=("$(printf '%-16s %7s %5s %9.3f %9s %12s' "$1" "$2" "$runs" "$3" "$spr" "$4")")
}

if [ "$do_ng" = 1 ]; then
  for v in navground022 navground070; do
    bash "$root/scripts/pyenv.sh" "$v"
    py="$root/target/pyenv/$v/bin/python"
    for t in $threads; do
      out=$("$py" "$root/scripts/bench_sim_navground.py" --config "$config" --runs "$runs" \
              --threads "$t" 2> >(grep -v 'is deprecated' >&2))
      wall=$(echo "$out" | "$py" -c 'import json,sys; print(json.load(sys.stdin)["wall_s"])')
      sps=$(echo "$out" | "$py" -c 'import json,sys; print("%.0f" % json.load(sys.stdin)["steps_per_s"])')
      record "$v" "$t" "$wall" "$sps"
    done
  done
fi

ts_status=""
if [ "$do_ts" = 1 ]; then
  bin=${TOPOSAFE_BIN:-$root/target/release/toposafe}
  if [ "$build" = 1 ]; then
    if ! (cd "$root" && cargo build --release -p toposafe >&2); then
      ts_status="toposafe: cargo build --release -p toposafe failed (see above); not measured"
    fi
  fi
  if [ -z "$ts_status" ] && [ ! -x "$bin" ]; then
    ts_status="toposafe: $bin does not exist (build it or drop --no-build); not measured"
  fi
  if [ -z "$ts_status" ]; then
    for t in $threads; do
      tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench_sim.XXXXXX")
      err="$tmp.err"
      start=$(date +%s.%N)
      if "$bin" simulate --config "$config" --runs "$runs" --threads "$t" --out "$tmp/out" \
           >/dev/null 2>"$err"; then
        end=$(date +%s.%N)
        wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }')
        steps="-"
        if [ -f "$tmp/out/runs.csv" ]; then
          steps=$(awk -F, -v w="$wall" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "steps") c = i }
                   NR > 1 && c { s += $c } END { if (c) printf "%.0f", s / w; else print "-" }' \
                   "$tmp/out/runs.csv")
        fi
        record toposafe "$t" "$wall" "$steps"
      else
        rc=$?
        ts_status="toposafe: 'toposafe simulate --config … --runs $runs --threads $t --out …' failed (exit $rc): $(head -n 1 "$err")"
        rm -rf "$tmp" "$err"
        break
      fi
      rm -rf "$tmp" "$err"
    done
  fi
fi

echo "config: $config"
printf '%-16s %7s %5s %9s %9s %12s\n' impl threads runs wall_s s/run steps/s
[ ${#results[@]} -gt 0 ] && printf '%s\n' "${results[@]}"
[ -n "$ts_status" ] && echo "$ts_status"
for t in $threads; do
  for v in navground022 navground070; do
    a=${per_run["$v/$t"]:-}; b=${per_run["toposafe/$t"]:-}
    if [ -n "$a" ] && [ -n "$b" ]; then
      awk -v a="$a" -v b="$b" -v v="$v" -v t="$t" \
        'BEGIN { printf "ratio %s / toposafe, %s thread(s): %.2f (toposafe %s)\n", v, t, a / b, (a > b ? "faster" : "slower") }'
    fi
  done
done
for impl in navground022 navground070 toposafe; do
  a=${per_run["$impl/1"]:-}; b=${per_run["$impl/2"]:-}
  if [ -n "$a" ] && [ -n "$b" ]; then
    awk -v a="$a" -v b="$b" -v i="$impl" 'BEGIN { printf "scaling %s 1 -> 2 threads: %.2fx\n", i, a / b }'
  fi
done
