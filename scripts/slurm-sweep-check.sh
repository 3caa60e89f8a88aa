#!/usr/bin/env bash
# The cluster recipe of examples/cluster/ on a real, one-node Slurm: starts
# the cluster (scripts/slurm-one-node.sh), submits a small sweep as a job
# array of 3 shards with its dependent merge job, waits for both, and
# checks that the merged table and statistics are byte for byte those of
# the same sweep run locally. Stops the daemons it started, whatever
# happens. .ci/run runs it after the tests.
#
#   scripts/slurm-sweep-check.sh [OFFCRANE_BINARY]
#
# Needs root (the Slurm daemons run as root); without it the check is
# skipped with a message, as are other checks that need the machine's
# packages.
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
bin=${1:-${CARGO_TARGET_DIR:-target}/debug/offcrane}
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
if [[ ! -x $bin ]]; then
    echo "!! $bin not built (cargo build -p offcrane-cli)" >&2
    exit 1
fi
if [[ $(id -u) != 0 ]]; then
    echo "!! not root: the one-node Slurm check is SKIPPED" >&2
    exit 0
fi
work=$(mktemp -d /tmp/offcrane-slurm.XXXXXX)
# munged wants every folder above its socket searchable by all.
chmod a+x "$work"
state=$work/slurm
mkdir -p "$state"
# shellcheck source=scripts/slurm-one-node.sh
source scripts/slurm-one-node.sh
cleanup() {
    slurm_one_node stop "$state" || true
    rm -rf "$work"
}
trap cleanup EXIT

sweep=(examples/lc5-sea.toml --grid sea.hs_m=1.5,2.5 --grid shock_absorber=true,false --realisations 3)
started=$(date +%s)
echo "== local sweep"
"$bin" sweep "${sweep[@]}" --out "$work/local" --quiet

echo "== one-node Slurm"
slurm_one_node start "$state"
echo "== submit: 3 shards and a dependent merge"
out=$work/cluster
OFFCRANE=$bin SBATCH_OPTIONS="--chdir=$repo" examples/cluster/submit.sh 3 "$out" "${sweep[@]}" | tee "$work/submit.txt"
array=$(sed -n 's/^sweep array \([0-9]*\) .*/\1/p' "$work/submit.txt")
merge=$(sed -n 's/.* merge \([0-9]*\):.*/\1/p' "$work/submit.txt")
slurm_one_node wait_job "$array" 300
slurm_one_node wait_job "$merge" 120
for f in sweep.csv statistics.csv; do
    if ! cmp "$work/local/$f" "$out/merged/$f"; then
        echo "!! the cluster's merged $f differs from the local run's" >&2
        diff <(head -c 2000 "$work/local/$f") <(head -c 2000 "$out/merged/$f") >&2 || true
        exit 1
    fi
done
rows=$(($(wc -l <"$out/merged/sweep.csv") - 1))
echo "== the Slurm job array's merged table equals the local run ($rows rows, $(($(date +%s) - started)) s)"
