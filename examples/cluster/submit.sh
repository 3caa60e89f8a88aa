#!/usr/bin/env bash
# Submits an offcrane sweep to Slurm as a job array of SHARDS tasks and a
# merge job that runs when every task has succeeded; prints both job ids.
#
#   examples/cluster/submit.sh SHARDS OUT SCENARIO [offcrane sweep flags…]
#
# e.g.
#   examples/cluster/submit.sh 8 /scratch/lc5-sweep examples/lc5-sea.toml \
#       --grid sea.hs_m=1,1.5,2,2.5,3 --grid shock_absorber=true,false --realisations 50
#
# Extra sbatch options (a partition, an account, a time limit) go in
# $SBATCH_OPTIONS, e.g. SBATCH_OPTIONS="--partition=short --time=01:00:00".
# OUT and SCENARIO must be on a file system every node sees.
set -euo pipefail
if [[ $# -lt 3 ]]; then
    echo "usage: $0 SHARDS OUT SCENARIO [offcrane sweep flags…]" >&2
    exit 2
fi
shards=$1
out=$2
scenario=$3
shift 3
if ! [[ $shards =~ ^[1-9][0-9]*$ ]]; then
    echo "SHARDS must be a whole number ≥ 1, got '$shards'" >&2
    exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out/logs"
# shellcheck disable=SC2086 # SBATCH_OPTIONS holds several options
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array="0-$((shards - 1))" \
    --output="$out/logs/sweep-%A_%a.out" "$here/sweep.sbatch" "$out" "$scenario" "$@")
array=${array%%;*}
# shellcheck disable=SC2086
merge=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency="afterok:$array" \
    --output="$out/logs/merge-%j.out" "$here/merge.sbatch" "$out")
merge=${merge%%;*}
echo "sweep array $array ($shards tasks), merge $merge: the table will be $out/merged/sweep.csv"
