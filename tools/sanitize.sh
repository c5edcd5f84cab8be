#!/usr/bin/env bash
# Builds FACT Studio and its tests with clang under AddressSanitizer and
# UndefinedBehaviorSanitizer (the same build as tools/fuzz.sh, in build-fuzz/) and runs the
# whole test suite there. Any finding fails the run.
set -euo pipefail
cd "$(dirname "$0")/.."
source tools/deps.sh
fact_install_missing FACT_FUZZ_PACKAGES
source tools/sanitizer-build.sh
fact_sanitizer_configure
cmake --build build-fuzz -j"$(nproc)"
# Leaks in the uninstrumented libraries (Mesa, Embree, fontconfig) are theirs to keep.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:detect_stack_use_after_return=0" UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
ctest --test-dir build-fuzz --output-on-failure -j"$(nproc)"
