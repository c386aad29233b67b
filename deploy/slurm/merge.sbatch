#!/usr/bin/env bash
# Merge the shards of a sweep into OUT_ROOT/merged (runs.csv, runs.parquet, manifest.json).
#SBATCH --job-name=toposafe-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=00:30:00
#SBATCH --output=toposafe-merge-%j.out
set -euo pipefail
out=${1:?usage: sbatch merge.sbatch OUT_ROOT}
exec "${TOPOSAFE_HOME:-$SLURM_SUBMIT_DIR}/deploy/entrypoint.sh" merge "$out"
