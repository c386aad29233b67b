#!/usr/bin/env bash
# Benchmark: navground 0.2.2 and 0.7.0 (pip packages, their C++ experiment runner) vs
# `toposafe simulate --semantics navground-0.2 / navground-0.7` on the same config and seeds
# (0..N-1), 1 and 2 threads. Note: toposafe simulate also computes each run's entropy series
# (navground here only simulates and records poses/collisions), so the ratio favours navground.
#
# Usage: bash scripts/bench_sim.sh [--runs N] [--config PATH] [--threads "1 2"] [--no-build]
#                                  [--navground-only] [--toposafe-only]
#   --runs N        runs (seeds 0..N-1) per measurement (default 20)
#   --config PATH   navground experiment YAML (default: the paper's sigma_max 0.1 config)
#   --threads LIST  thread counts to measure (default "1 2")
#   --repeat R      repeat every measurement R times (interleaved) and keep the fastest (default 1;
#                   use 3+ on a shared machine: the minimum is the least load-disturbed figure)
#   --no-build      do not run `cargo build --release -p toposafe` (use the existing binary)
#   --navground-only / --toposafe-only   measure one side only
# Environment: TOPOSAFE_BIN = toposafe binary to time (default target/release/toposafe).
# Prints (min and median of R) wall seconds, seconds per run (wall / N) and world steps/s for each, the ratio
# navground / toposafe (> 1 = toposafe faster) and the 1 -> 2 thread scaling.
# Timing covers navground's Experiment.run only (no Python start-up) and toposafe's whole process
# (start-up, YAML parsing, writing its output), so the ratio is conservative for toposafe.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
runs=20
config="${TOPOSAFE_REFERENCE:-$root/reference}/paper-data/repo_csv/ExpTopologicalCollision/configTopological.yaml"
threads="1 2"
repeat=1
build=1
do_ng=1
do_ts=1
while [ $# -gt 0 ]; do
  case "$1" in
    --runs) runs=${2:?--runs needs a value}; shift 2 ;;
    --config) config=${2:?--config needs a value}; shift 2 ;;
    --threads) threads=${2:?--threads needs a value}; shift 2 ;;
    --repeat) repeat=${2:?--repeat needs a value}; shift 2 ;;
    --no-build) build=0; shift ;;
    --navground-only) do_ts=0; shift ;;
    --toposafe-only) do_ng=0; shift ;;
    -h|--help) awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; exit 0 ;;
    *) echo "bench_sim.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$repeat" =~ ^[1-9][0-9]*$ ]] || { echo "bench_sim.sh: --repeat: expected a positive integer, got '$repeat'" >&2; exit 2; }
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "bench_sim.sh: --runs: expected a positive integer, got '$runs'" >&2; exit 2; }
[ -f "$config" ] || { echo "bench_sim.sh: --config: no such file '$config'" >&2; exit 2; }
config=$(cd "$(dirname "$config")" && pwd)/$(basename "$config")

declare -A per_run   # key "impl/threads" -> seconds per run (min over repetitions)
declare -A best_wall best_sps all_walls
order=()
median_of() {  # space-separated numbers -> their median
  echo "$1" | tr ' ' '\n' | sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else printf "%.3f\n", (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
record() {  # impl threads wall steps_per_s
  local key="$1/$2"
  all_walls[$key]="${all_walls[$key]:-}${all_walls[$key]:+ }$3"
  if [ -z "${best_wall[$key]:-}" ]; then
    order+=("$key")
    best_wall[$key]=$3; best_sps[$key]=$4
  elif awk -v a="$3" -v b="${best_wall[$key]}" 'BEGIN { exit !(a < b) }'; then
    best_wall[$key]=$3; best_sps[$key]=$4
  fi
  per_run[$key]=$(awk -v w="${best_wall[$key]}" -v n="$runs" 'BEGIN { printf "%.4f", w / n }')
}

# --- preparation (once): venvs, release build ---
ts_status=""
bin=${TOPOSAFE_BIN:-$root/target/release/toposafe}
if [ "$do_ng" = 1 ]; then
  for v in navground022 navground070; do bash "$root/scripts/pyenv.sh" "$v"; done
fi
if [ "$do_ts" = 1 ]; then
  if [ "$build" = 1 ] && ! (cd "$root" && cargo build --release -p toposafe >&2); then
    ts_status="toposafe: cargo build --release -p toposafe failed (see above); not measured"
  elif [ ! -x "$bin" ]; then
    ts_status="toposafe: $bin does not exist (build it or drop --no-build); not measured"
  fi
  [ -n "$ts_status" ] && do_ts=0
fi

time_navground() {  # venv threads
  local py="$root/target/pyenv/$1/bin/python" out wall sps
  out=$("$py" "$root/scripts/bench_sim_navground.py" --config "$config" --runs "$runs" \
          --threads "$2" 2> >(grep -v 'is deprecated' >&2))
  wall=$(echo "$out" | "$py" -c 'import json,sys; print(json.load(sys.stdin)["wall_s"])')
  sps=$(echo "$out" | "$py" -c 'import json,sys; print("%.0f" % json.load(sys.stdin)["steps_per_s"])')
  record "$1" "$2" "$wall" "$sps"
}

time_toposafe() {  # semantics(0.2|0.7) threads; returns 1 (and sets ts_status) on failure
  local impl=toposafe-v0${1#0.} tmp err start end wall steps rc
  tmp=$(mktemp -d "${TMPDIR:-/tmp}/bench_sim.XXXXXX")
  err="$tmp.err"
  start=$(date +%s.%N)
  if "$bin" simulate --config "$config" --runs "$runs" --run-index 0 --threads "$2" \
       --semantics "navground-$1" --quiet --out "$tmp/out" >/dev/null 2>"$err"; then
    end=$(date +%s.%N)
    wall=$(awk -v a="$start" -v b="$end" 'BEGIN { printf "%.3f", b - a }')
    steps="-"
    if [ -f "$tmp/out/runs.csv" ]; then
      steps=$(awk -F, -v w="$wall" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "steps") c = i }
               NR > 1 && c { s += $c } END { if (c) printf "%.0f", s / w; else print "-" }' \
               "$tmp/out/runs.csv")
    fi
    record "$impl" "$2" "$wall" "$steps"
    rm -rf "$tmp" "$err"
  else
    rc=$?
    ts_status="toposafe: 'toposafe simulate --config … --runs $runs --threads $2 --semantics navground-$1 --out …' failed (exit $rc): $(head -n 1 "$err")"
    rm -rf "$tmp" "$err"
    return 1
  fi
}

# --- measurements, interleaved so that load changes hit every implementation alike ---
for rep in $(seq "$repeat"); do
  for t in $threads; do
    for pair in navground022:0.2 navground070:0.7; do
      [ "$do_ng" = 1 ] && time_navground "${pair%%:*}" "$t"
      if [ "$do_ts" = 1 ]; then time_toposafe "${pair#*:}" "$t" || do_ts=0; fi
    done
  done
done

echo "config: $config (min and median of $repeat; load average $(cut -d' ' -f1-3 /proc/loadavg))"
printf '%-16s %7s %5s %9s %9s %9s %12s\n' impl threads runs wall_s median_s s/run steps/s
declare -A med_run
for key in "${order[@]}"; do
  med=$(median_of "${all_walls[$key]}")
  med_run[$key]=$(awk -v w="$med" -v n="$runs" 'BEGIN { printf "%.4f", w / n }')
  printf '%-16s %7s %5s %9.3f %9.3f %9s %12s\n' "${key%/*}" "${key#*/}" "$runs" "${best_wall[$key]}" \
    "$med" "${per_run[$key]}" "${best_sps[$key]}"
done
[ -n "$ts_status" ] && echo "$ts_status"
for t in $threads; do
  for pair in navground022:toposafe-v02 navground070:toposafe-v07; do
    v=${pair%%:*}; ts=${pair#*:}
    a=${per_run["$v/$t"]:-}; b=${per_run["$ts/$t"]:-}
    if [ -n "$a" ] && [ -n "$b" ]; then
      c=${med_run["$v/$t"]}; d=${med_run["$ts/$t"]}
      awk -v a="$a" -v b="$b" -v c="$c" -v d="$d" -v v="$v" -v ts="$ts" -v t="$t" \
        'BEGIN { printf "ratio %s / %s, %s thread(s): %.2f on the minima, %.2f on the medians (toposafe %s)\n", v, ts, t, a / b, c / d, (a > b ? "faster" : "slower") }'
    fi
  done
done
for impl in navground022 navground070 toposafe-v02 toposafe-v07; do
  a=${per_run["$impl/1"]:-}; b=${per_run["$impl/2"]:-}
  if [ -n "$a" ] && [ -n "$b" ]; then
    awk -v a="$a" -v b="$b" -v i="$impl" 'BEGIN { printf "scaling %s 1 -> 2 threads: %.2fx\n", i, a / b }'
  fi
done
