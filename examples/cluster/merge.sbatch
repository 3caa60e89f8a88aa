#!/usr/bin/env bash
# Merges the shards of an offcrane sweep (OUT/shard-*) into OUT/merged:
# the sweep.csv and statistics.csv one machine would have written.
#
#   sbatch --dependency=afterok:ARRAY_JOB_ID merge.sbatch OUT
#
# Exits non-zero (and says how many runs have no row) if a shard is
# missing or unfinished; the merged table is written all the same.
#SBATCH --job-name=offcrane-merge
#SBATCH --cpus-per-task=1
set -euo pipefail
if [[ $# -ne 1 ]]; then
    echo "usage: sbatch --dependency=afterok:JOB $0 OUT" >&2
    exit 2
fi
out=$1
shopt -s nullglob
shards=("$out"/shard-*)
if [[ ${#shards[@]} -eq 0 ]]; then
    echo "$out holds no shard-* folders" >&2
    exit 2
fi
exec "${OFFCRANE:-offcrane}" merge "${shards[@]}" --out "$out/merged"
