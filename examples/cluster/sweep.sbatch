#!/usr/bin/env bash
# One shard of an offcrane sweep, as one task of a Slurm job array.
#
#   sbatch --array=0-$((N-1)) sweep.sbatch OUT SCENARIO [offcrane sweep flags…]
#
# Task I of N runs `offcrane sweep SCENARIO … --shard I/N` into OUT/shard-I
# with as many threads as the task has CPUs. --resume makes a requeued or
# resubmitted task continue where it stopped (rows already complete are
# skipped), so `sbatch` of the same array again finishes an interrupted
# sweep. merge.sbatch puts the shards together. submit.sh does both.
#
# The offcrane binary is $OFFCRANE, or `offcrane` on the PATH.
#SBATCH --job-name=offcrane-sweep
#SBATCH --cpus-per-task=2
#SBATCH --requeue
set -euo pipefail
if [[ $# -lt 2 || -z ${SLURM_ARRAY_TASK_ID:-} ]]; then
    echo "usage: sbatch --array=0-(N-1) $0 OUT SCENARIO [offcrane sweep flags…]" >&2
    exit 2
fi
out=$1
scenario=$2
shift 2
task=$SLURM_ARRAY_TASK_ID
count=${SLURM_ARRAY_TASK_COUNT:?this Slurm sets no SLURM_ARRAY_TASK_COUNT}
exec "${OFFCRANE:-offcrane}" sweep "$scenario" "$@" \
    --out "$out/shard-$task" --shard "$task/$count" \
    --threads "${SLURM_CPUS_PER_TASK:-1}" --resume --quiet
