#!/usr/bin/env bash
# The shipped Slurm job array on a real (one-node) Slurm cluster: tools/slurm/local-cluster.sh
# starts munged, slurmctld and slurmd in this test's own folder; tools/slurm/submit.sh
# submits a 4-shard sweep and its merge and waits; the merged table must be the unsharded
# run's, byte for byte. A cluster that cannot start fails the test with the reason.
#
#   slurm_test.sh SOURCE_DIR FACTSTUDIO WORK_DIR
set -euo pipefail
src=$1 program=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
cluster="$work/cluster"
stop() { "$src/tools/slurm/local-cluster.sh" stop "$cluster" || true; }
trap stop EXIT

if ! "$src/tools/slurm/local-cluster.sh" start "$cluster"; then
  echo "FAIL: the one-node Slurm cluster did not start (the reason is above); tools/deps.sh installs munge and slurm-wlm" >&2
  exit 1
fi
export SLURM_CONF="$cluster/slurm.conf"
sinfo

cd "$work"
scene="$src/scenes/fig3-three-wires.yaml"
args=(sweep "$scene" --set 'constraints[*].diameter=0.8:1.2:9' --set 'constraints[0].from[0]=20:30:3')
"$program" "${args[@]}" --quiet -o whole.csv

FACTSTUDIO=$program timeout 240 "$src/tools/slurm/submit.sh" --wait 4 run merged.csv "${args[@]}"
ls run
for k in 1 2 3 4; do
  [ -s "run/part-$k-of-4" ] || { echo "FAIL: shard $k wrote no part"; cat run/shard-$k.log || true; exit 1; }
done
# Each shard ran as its own array task.
grep -q '"shard":\[3,4\]' run/part-3-of-4 || { echo "FAIL: part 3 is not shard 3/4"; exit 1; }
if ! cmp whole.csv run/merged.csv; then
  echo "FAIL: the merged output differs from the unsharded run" >&2
  cat run/merge.log >&2 || true
  exit 1
fi
rows=$(($(wc -l < whole.csv) - 1))
[ "$rows" = 27 ] || { echo "FAIL: expected 27 designs, got $rows"; exit 1; }
echo "slurm: 4 shards of a 27-design sweep merged into the unsharded output"
