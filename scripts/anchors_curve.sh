#!/usr/bin/env bash
# Coverage-error curve of the default-mode anchor unions on the paper's published splits (issue 12):
# for each Table 3 cell and the deadlock unions, `toposafe rules anchors` (default mode, SVM refitted
# with the paper's parameters, as `reproduce --from-published`) at several precision thresholds and
# grids; prints one CSV row per run with the union's coverage and error (FP/(FP+TP)) on the ground
# truth next to the paper's. Usage: scripts/anchors_curve.sh [toposafe binary] > curve.csv
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-target/release/toposafe}
data=reference/paper-data/repo_csv
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# cell: folder label features region paper-coverage paper-error (Table 3 / §5.3 of the paper, ground truth)
cells=(
  "ExpTopologicalCollision safe topological ps 69 9"
  "ExpTopologicalCollision safe topological cp 100 26"
  "ExpBehaviorCollision safe behavior ps 73 29"
  "ExpBehaviorCollision safe behavior cp 73 29"
  "ExpTopologicalDeadlock efficient topological ps 91 21"
  "ExpTopologicalDeadlock efficient topological cp 91 21"
)
echo "experiment,region,grid,threshold,anchors,coverage,error,paper coverage,paper error,meets paper"
for cell in "${cells[@]}"; do
  read -r folder label features region pcov perr <<<"$cell"
  for grid in deciles 20; do
    for t in 0.8 0.85 0.9 0.95 0.98; do
      out="$work/$folder-$region-$grid-$t"
      if ! "$bin" rules anchors --dataset "$data/$folder/dataset.csv" --split-dir "$data/$folder" \
        --label "$label" --features "$features" --region "$region" --grid "$grid" --threshold "$t" \
        --out "$out" >/dev/null 2>"$out.err"; then
        echo "$folder,$region,$grid,$t,0,,,$pcov,$perr,no ($(head -c 120 "$out.err" | tr ',\n' '; '))"
        continue
      fi
      python3 - "$out" "$folder" "$region" "$grid" "$t" "$pcov" "$perr" <<'PY'
import csv, json, sys
out, folder, region, grid, t, pcov, perr = sys.argv[1:]
rows = {r["labels"]: r for r in csv.DictReader(open(f"{out}/union_metrics.csv"))}
gt = rows["ground_truth"]
n = len(json.load(open(f"{out}/anchors.json"))["union"].split(") or ("))
cov, err = 100 * float(gt["coverage"]), 100 * float(gt["error_fdr"])
meets = "yes" if cov >= float(pcov) and err <= float(perr) else "no"
print(f"{folder},{region},{grid},{t},{n},{cov:.1f},{err:.1f},{pcov},{perr},{meets}")
PY
    done
  done
done
