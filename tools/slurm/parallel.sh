#!/usr/bin/env bash
# A sharded FACT Studio study without Slurm: N shards run by GNU parallel (on this machine,
# or with parallel's --sshlogin on several), then merged into OUTDIR/OUTPUT.
#
#   tools/slurm/parallel.sh N OUTDIR OUTPUT COMMAND ARGS...
#   tools/slurm/parallel.sh 4 runs/diameters merged.csv sweep scene.yaml --set 'constraints[*].diameter=0.4:0.6:40'
#
# JOBS sets how many shards run at once (default: every core); PARALLEL_OPTIONS adds
# parallel's own options (--sshlogin host1,host2 with the program and files on each).
set -euo pipefail

if [ $# -lt 4 ]; then
  echo "usage: $0 N OUTDIR OUTPUT COMMAND ARGS..." >&2
  exit 2
fi
n=$1 out=$2 output=$3
shift 3
case "$n" in '' | *[!0-9]* | 0) echo "parallel: N must be a whole number from 1 up, not '$n'" >&2; exit 2 ;; esac
command -v parallel >/dev/null || { echo "parallel: GNU parallel is not installed (Debian: apt-get install parallel)" >&2; exit 2; }
program=${FACTSTUDIO:-factstudio}
mkdir -p "$out"
# Each shard gets one thread, so N shards fill N cores; --halt stops the rest when one
# fails; -q passes every argument as it is (no shell sees the [*] of a path).
threads=()
case "$1" in sweep | tolerance) threads=(--threads 1) ;; esac
# shellcheck disable=SC2086
parallel --will-cite -q --halt now,fail=1 -j "${JOBS:-100%}" ${PARALLEL_OPTIONS:-} \
  "$program" "$@" "${threads[@]}" --quiet --shard "{}/$n" -o "$out/part-{}-of-$n" ::: $(seq 1 "$n")
parts=()
for k in $(seq 1 "$n"); do parts+=("$out/part-$k-of-$n"); done
"$program" merge "${parts[@]}" -o "$out/$output"
