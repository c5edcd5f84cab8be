#!/usr/bin/env bash
# FACT Studio beside Blender Cycles and POV-Ray, in one run on this machine: each renders
# the Fig. 10 robot at 1280x720 as a whole process (start-up included), best of RUNS.
#   bench/peers.sh PEER_DIR [RUNS]
# PEER_DIR holds the peers' versions of the scene and their timing script (run.sh, which
# prints medians); blender and povray must be installed (apt-get install blender povray).
# For benchmarks only: no test needs them.
set -euo pipefail
peers=${1:?usage: bench/peers.sh PEER_DIR [RUNS]}
runs=${2:-3}
cd "$(dirname "$0")/.."
bin=build/app/factstudio
[ -x "$bin" ] || { echo "build FACT Studio first (./test.sh or cmake --build build)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

best() {  # best CMD...: the best wall time of RUNS runs, in seconds
  local b=""
  for _ in $(seq "$runs"); do
    local t0 t1
    t0=$(date +%s.%N)
    "$@" > /dev/null 2>&1
    t1=$(date +%s.%N)
    b=$(awk -v a="$t1" -v z="$t0" -v b="$b" 'BEGIN {t = a - z; print (b == "" || t < b) ? t : b}')
  done
  echo "$b"
}
scene=scenes/fig10-tca-robot.yaml
echo "# FACT Studio $($bin --version | head -1), $(nproc) CPUs, best of $runs"
printf '%-40s %8s s\n' "factstudio default (16 spp max, adaptive)" "$(best $bin render $scene --view fig10-robot --size 1280x720 -q -o "$out/a.png")"
printf '%-40s %8s s\n' "factstudio 16 spp every pixel" "$(best $bin render $scene --view fig10-robot --size 1280x720 --noise 0 -q -o "$out/b.png")"
printf '%-40s %8s s\n' "factstudio 4 spp (turntable frames)" "$(best $bin render $scene --view fig10-robot --size 1280x720 --spp 4 -q -o "$out/c.png")"
echo "# peers (median of $runs; wall_s first):"
bash "$peers/run.sh" "$runs" 16 2>/dev/null | grep -E "median|^#"
