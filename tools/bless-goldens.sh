#!/usr/bin/env bash
# Re-renders the golden images that tests/app/golden_test.cpp compares against. Run it
# after a deliberate change to how figures look, inspect the new images, and commit them.
# The settings here must match the test's (160x120 pixels, 4 samples, 2 threads, seed 1).
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
./build/app/factstudio figures --scenes scenes -o "$out" --size 160x120 --spp 4 --threads 2 --seed 1 -q
rm -f tests/golden/*.png
rm -f "$out"/*-plot.png
cp "$out"/*.png tests/golden/   # views only: animations and plots are checked by their own tests
echo "blessed: $(ls tests/golden/*.png | wc -l) images in tests/golden"
