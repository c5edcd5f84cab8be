# The instrumented build shared by tools/fuzz.sh and tools/sanitize.sh (sourced): clang,
# ASan + UBSan, libFuzzer coverage, in build-fuzz/.
fact_sanitizer_configure() {
  local flags="-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=undefined"
  cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DFACT_FUZZ=ON -DFACT_BUILD_BENCH=OFF -DFACT_BUILD_LIVE=OFF -DFACT_BUILD_PYTHON=OFF \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" >/dev/null
}
