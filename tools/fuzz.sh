#!/usr/bin/env bash
# Fuzzes FACT Studio's readers of user files: builds the libFuzzer harnesses in
# tests/fuzz with clang (AddressSanitizer + UndefinedBehaviorSanitizer) in build-fuzz/, and
# runs each for SECONDS (default 60): scene files, stage-point CSVs, quantities and
# calibrations, mesh files, and mesh files drawn by the ray tracer. Seed corpora come from scenes/, scenes/measured/ and
# tests/fuzz/{seeds,regressions}. A finding is left in build-fuzz/findings/NAME/; add it to
# tests/fuzz/regressions/NAME/ once fixed, and every build replays it (ctest). Exit 1 on
# any finding. FACT_FUZZ_SEED fixes libFuzzer's random seed.
#   tools/fuzz.sh [SECONDS]   each harness for SECONDS
#   tools/fuzz.sh --runs      each harness for a fixed number of inputs (about 20 s each on
#                             one core), which with a fixed seed makes a run repeatable
#                             whatever the machine's speed: what CI runs
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-60}"
# Inputs per harness for --runs: 10 to 25 s each from the kept inputs alone, at the rates a
# clean CI clone measured (scene 1,600/s, points 30,000/s, units 7,000/s, mesh 450/s,
# render 150/s: a fresh corpus is of short inputs).
declare -A runs=([scene]=30000 [points]=600000 [units]=100000 [mesh]=9000 [render]=3500)
source tools/deps.sh
fact_install_missing FACT_FUZZ_PACKAGES
source tools/sanitizer-build.sh
fact_sanitizer_configure
cmake --build build-fuzz -j"$(nproc)" --target fuzz_scene fuzz_points fuzz_units fuzz_mesh fuzz_render
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
found=0
for h in scene points units mesh render; do
  corpus="build-fuzz/corpus/$h" findings="build-fuzz/findings/$h"
  mkdir -p "$corpus" "$findings"
  case $h in
    # The paper's scenes, their meshes named by absolute path (the harness reads from memory).
    scene) for f in scenes/*.yaml; do sed "s|\.\./assets/|$PWD/assets/|g" "$f" >"$corpus/$(basename "$f")"; done ;;
    points) cp scenes/measured/*.csv "$corpus"/ ;;
  esac
  seeds=(tests/fuzz/regressions/$h)
  [ -d tests/fuzz/seeds/$h ] && seeds+=(tests/fuzz/seeds/$h)
  extra=()
  [ $h = scene ] && extra+=(-dict=tests/fuzz/scene.dict)
  [ -n "${FACT_FUZZ_SEED:-}" ] && extra+=(-seed="$FACT_FUZZ_SEED")
  if [ "$seconds" = --runs ]; then
    bound=(-runs="${runs[$h]}")
    echo "fuzz $h: ${runs[$h]} inputs" >&2
  else
    bound=(-max_total_time="$seconds")
    echo "fuzz $h: ${seconds} s" >&2
  fi
  if ! ./build-fuzz/tests/fuzz/fuzz_$h "$corpus" "${seeds[@]}" "${extra[@]}" "${bound[@]}" -timeout=10 -rss_limit_mb=2048 \
      -artifact_prefix="$findings/" -print_final_stats=1 2> "build-fuzz/fuzz-$h.log"; then
    found=1
    echo "fuzz $h: FINDING (see build-fuzz/fuzz-$h.log and $findings/)" >&2
  fi
  grep -E "stat::number_of_executed_units|cov:" "build-fuzz/fuzz-$h.log" | tail -2 >&2 || true
done
exit $found
