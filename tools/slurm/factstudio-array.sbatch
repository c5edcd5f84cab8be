#!/usr/bin/env bash
# One task of a sharded FACT Studio study, as a Slurm job array: task K of N runs
#
#   factstudio COMMAND ARGS... --shard K/N -o OUTDIR/part-K-of-N
#
# and `factstudio merge OUTDIR/part-*` then joins the parts into the output the unsharded
# run would write. COMMAND is sweep, tolerance or figures (whose part is a folder).
#
#   sbatch --array=1-8 tools/slurm/factstudio-array.sbatch OUTDIR sweep scene.yaml --set 'constraints[*].diameter=0.4:0.6:50'
#
# or let tools/slurm/submit.sh submit the array and the merge after it. The array must
# run from 1 to N; FACTSTUDIO names the program if it is not `factstudio` on PATH.
#SBATCH --job-name=factstudio-shard
#SBATCH --output=factstudio-shard-%A_%a.log
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=1
set -euo pipefail

if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=1-N $0 OUTDIR COMMAND ARGS..." >&2
  exit 2
fi
: "${SLURM_ARRAY_TASK_ID:?this script runs as a job array: sbatch --array=1-N}"
out=$1
shift
k=$SLURM_ARRAY_TASK_ID
n=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
if [ "${SLURM_ARRAY_TASK_MIN:-1}" != 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-$n}" != "$n" ]; then
  echo "factstudio-array: the array must run from 1 to N (got ${SLURM_ARRAY_TASK_MIN}-${SLURM_ARRAY_TASK_MAX})" >&2
  exit 2
fi
mkdir -p "$out"
# Threads: the cores Slurm gave this task.
threads=()
case "$1" in sweep | tolerance) threads=(--threads "${SLURM_CPUS_PER_TASK:-1}") ;; esac
exec "${FACTSTUDIO:-factstudio}" "$@" "${threads[@]}" --quiet --shard "$k/$n" -o "$out/part-$k-of-$n"
