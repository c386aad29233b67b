#!/usr/bin/env bash
# One shard of a toposafe sweep per array task. Submit the shards, then the merge after them:
#   jid=$(sbatch --parsable --array=1-64 deploy/slurm/sweep.sbatch /scratch/sweep --runs 1000000)
#   sbatch --dependency=afterok:$jid deploy/slurm/merge.sbatch /scratch/sweep
# Extra arguments go to `toposafe simulate` (e.g. --config exp.yaml --runs N --run-index S).
# A failed or pre-empted task can simply be resubmitted (same index): simulate resumes it.
#SBATCH --job-name=toposafe-sweep
#SBATCH --cpus-per-task=4
#SBATCH --mem=1G
#SBATCH --time=02:00:00
#SBATCH --requeue
#SBATCH --output=toposafe-sweep-%A_%a.out
set -euo pipefail
out=${1:?usage: sbatch --array=1-K sweep.sbatch OUT_ROOT [simulate options]}
shift
export SHARD_BASE=1
exec "${TOPOSAFE_HOME:-$SLURM_SUBMIT_DIR}/deploy/entrypoint.sh" shard "$out" --threads "${SLURM_CPUS_PER_TASK:-1}" "$@"
