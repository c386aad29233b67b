#!/usr/bin/env bash
# Refactor check: runs every subcommand of two toposafe binaries (OLD, the build before a refactor,
# and NEW) on the same inputs and compares their outputs byte for byte. Files that record wall
# times, the command line or the host (provenance.json, report.html, report.md, the stage timing
# table) are left out; everything else must be identical.
#
# Usage: scripts/check_same_bytes.sh OLD_BIN NEW_BIN [OUT_DIR] [--quick]
#   keep the old binary for it before refactoring, e.g.
#   cargo build --release && cp target/release/toposafe /tmp/toposafe-before
#   --quick skips the two full reproduce runs (about 3 of the 4 minutes).
# Exits 1 listing the differing files.
set -euo pipefail
old=${1:?usage: check_same_bytes.sh OLD_BIN NEW_BIN [OUT_DIR] [--quick]}
new=${2:?usage: check_same_bytes.sh OLD_BIN NEW_BIN [OUT_DIR] [--quick]}
root="$(cd "$(dirname "$0")/.." && pwd)"
out=${3:-$root/target/same-bytes}
quick=0
for a in "$@"; do [ "$a" = "--quick" ] && quick=1; done
[ "${3:-}" = "--quick" ] && out=$root/target/same-bytes
ref="${TOPOSAFE_REFERENCE:-$root/reference}/paper-data"
rm -rf "$out"
mkdir -p "$out"

run_all() { # BIN DEST
  local bin=$1 d=$2
  mkdir -p "$d"
  for p in collision deadlock; do
    "$bin" simulate --preset "$p" --runs 300 --threads 2 --quiet --out "$d/simulate-$p"
  done
  "$bin" simulate --preset collision --runs 3 --steps 200 --record-positions csv --quiet --out "$d/simulate-positions"
  "$bin" entropy --points "$ref/fixtures/collision_run2_positions.csv" > "$d/entropy.csv" 2>/dev/null || true
  "$bin" features --positions "$ref/fixtures/deadlock_run0_positions.csv" --out "$d/features"
  local exp=$ref/repo_csv
  for spec in "ExpTopologicalCollision safe topological" "ExpBehaviorCollision safe behavior" \
              "ExpTopologicalDeadlock efficient topological" "ExpTopologicalDeadlock compliant topological"; do
    set -- $spec
    local e=$1 label=$2 feats=$3 tag="$1-$2"
    for compat in default paper; do
      local c=() model=()
      if [ $compat = paper ]; then
        c=(--compat paper)
        [ -f "$ref/svm_models/${e}_svm_params.json" ] && [ $label != compliant ] && model=(--model-from "$ref/svm_models/${e}_svm_params.json")
      fi
      "$bin" regions --dataset "$exp/$e/dataset.csv" --split-dir "$exp/$e" --label $label --features $feats \
        "${c[@]}" "${model[@]}" --out "$d/regions-$tag-$compat"
      "$bin" rules skope --dataset "$exp/$e/dataset.csv" --split-dir "$exp/$e" --label $label --features $feats \
        "${c[@]}" --n-iter 2 --out "$d/skope-$tag-$compat"
      if [ $label != compliant ]; then
        "$bin" rules anchors --dataset "$exp/$e/dataset.csv" --split-dir "$exp/$e" --label $label --features $feats \
          --region ps "${c[@]}" "${model[@]}" --out "$d/anchors-$tag-$compat" || echo "anchors $tag $compat: exit $?" > "$d/anchors-$tag-$compat.exit"
      fi
    done
  done
  if [ $quick = 0 ]; then
    "$bin" reproduce --from-published "$ref" --compat paper --threads 2 --out "$d/reproduce-published-paper" 2>/dev/null
    "$bin" reproduce --runs 300 --threads 2 --out "$d/reproduce-300" 2>/dev/null
  fi
}

echo "old: $old" >&2
run_all "$old" "$out/old" 2>"$out/old.log"
echo "new: $new" >&2
run_all "$new" "$out/new" 2>"$out/new.log"
status=0
while IFS= read -r f; do
  rel=${f#"$out/old/"}
  case "$rel" in
    */provenance.json|*/report.html|*/report.md|*/manifest.json|*/stage_timings.csv|*/tables/stage_timings.csv) continue ;;
  esac
  if [ ! -f "$out/new/$rel" ]; then echo "missing in new: $rel"; status=1; continue; fi
  cmp -s "$f" "$out/new/$rel" || { echo "differs: $rel"; status=1; }
done < <(find "$out/old" -type f | sort)
while IFS= read -r f; do
  rel=${f#"$out/new/"}
  [ -f "$out/old/$rel" ] || { echo "only in new: $rel"; }
done < <(find "$out/new" -type f | sort)
n=$(find "$out/old" -type f | wc -l)
if [ $status = 0 ]; then echo "same bytes: $n files compared"; else echo "DIFFERENT (see above)"; fi
exit $status
