#!/usr/bin/env bash
# Submits a sharded FACT Studio study to Slurm: a job array of N shards, and after it (only
# if every shard succeeded) the merge into OUTDIR/OUTPUT.
#
#   tools/slurm/submit.sh [--wait] N OUTDIR OUTPUT COMMAND ARGS...
#
#   tools/slurm/submit.sh 16 runs/diameters merged.csv sweep scene.yaml --set 'constraints[*].diameter=0.4:0.6:400'
#   tools/slurm/submit.sh --wait 8 runs/tol report.json tolerance scene.yaml --tolerance 'materials.*.E=±5%' --samples 100000 --json
#
# Extra sbatch options (a partition, an account, a time limit) go in SBATCH_OPTIONS.
# With --wait it returns once the merge has finished, with its exit code.
set -euo pipefail

wait=()
if [ "${1:-}" = --wait ]; then wait=(--wait); shift; fi
if [ $# -lt 4 ]; then
  echo "usage: $0 [--wait] N OUTDIR OUTPUT COMMAND ARGS..." >&2
  exit 2
fi
n=$1 out=$2 output=$3
shift 3
case "$n" in '' | *[!0-9]* | 0) echo "submit: N must be a whole number from 1 up, not '$n'" >&2; exit 2 ;; esac
here=$(cd "$(dirname "$0")" && pwd)
program=${FACTSTUDIO:-factstudio}
mkdir -p "$out"
# shellcheck disable=SC2086
array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array="1-$n" --output="$out/shard-%a.log" --export=ALL "$here/factstudio-array.sbatch" "$out" "$@")
array=${array%%;*}
parts=()
for k in $(seq 1 "$n"); do parts+=("$out/part-$k-of-$n"); done
merge=$(printf '%q ' "$program" merge "${parts[@]}" -o "$out/$output")
# shellcheck disable=SC2086
job=$(sbatch --parsable ${SBATCH_OPTIONS:-} "${wait[@]}" --dependency="afterok:$array" --kill-on-invalid-dep=yes --job-name=factstudio-merge \
  --output="$out/merge.log" --export=ALL --wrap "$merge")
echo "submitted: shards $array (array 1-$n), merge ${job%%;*} into $out/$output"
