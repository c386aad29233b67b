#!/usr/bin/env bash
# Shared entrypoint of the cluster deployments: runs one shard of a sweep, or the final merge.
#
#   entrypoint.sh shard OUT_ROOT [simulate options...]   # shard index from the scheduler's variables
#   entrypoint.sh merge OUT_ROOT                          # merge OUT_ROOT/shard-*/ into OUT_ROOT/merged
#
# The shard index (1-based I of K) comes from, in this order:
#   Slurm job arrays:        SLURM_ARRAY_TASK_ID (0- or 1-based, see SHARD_BASE) and SLURM_ARRAY_TASK_COUNT
#   Kubernetes Indexed Jobs: JOB_COMPLETION_INDEX (0-based) and SHARD_COUNT (set in the manifest)
#   plain:                   SHARD_INDEX (1-based) and SHARD_COUNT
# Rerunning a shard into the same directory resumes it (toposafe simulate's manifest check).
set -euo pipefail
TOPOSAFE=${TOPOSAFE:-toposafe}
mode=${1:?usage: entrypoint.sh shard|merge OUT_ROOT [options]}
root=${2:?usage: entrypoint.sh shard|merge OUT_ROOT [options]}
shift 2

shard_index() {
  if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
    # Slurm arrays submitted as --array=1-K are 1-based; SHARD_BASE=0 for --array=0-(K-1).
    echo $(( SLURM_ARRAY_TASK_ID + 1 - ${SHARD_BASE:-1} ))
  elif [ -n "${JOB_COMPLETION_INDEX:-}" ]; then
    echo $(( JOB_COMPLETION_INDEX + 1 ))
  elif [ -n "${SHARD_INDEX:-}" ]; then
    echo "$SHARD_INDEX"
  else
    echo "entrypoint.sh: no shard index (SLURM_ARRAY_TASK_ID, JOB_COMPLETION_INDEX or SHARD_INDEX)" >&2
    return 2
  fi
}

shard_count() {
  local k=${SLURM_ARRAY_TASK_COUNT:-${SHARD_COUNT:-}}
  if [ -z "$k" ]; then
    echo "entrypoint.sh: no shard count (SLURM_ARRAY_TASK_COUNT or SHARD_COUNT)" >&2
    return 2
  fi
  echo "$k"
}

case "$mode" in
  shard)
    i=$(shard_index); k=$(shard_count)
    if [ "$i" -lt 1 ] || [ "$i" -gt "$k" ]; then
      echo "entrypoint.sh: shard index $i outside 1..$k" >&2; exit 2
    fi
    exec "$TOPOSAFE" simulate --shard "$i/$k" --out "$root/shard-$(printf %05d "$i")" "$@"
    ;;
  merge)
    exec "$TOPOSAFE" merge "$root"/shard-* --out "$root/merged" "$@"
    ;;
  *)
    echo "entrypoint.sh: unknown mode '$mode' (expected shard or merge)" >&2; exit 2
    ;;
esac
