#!/usr/bin/env bash
# The Actuation panel's slider steps (a step: 1 % of a slider's range, as an arrow key makes)
# solved natively, in the WebAssembly module on node, and in the page in headless Chromium,
# in one run: ms per step, the WASM/native ratio, and in the page the time from the input to
# the frame after the one it was drawn into. For benchmarks only: no test times anything.
#   [OPEN_OTHERS=N] bench/live.sh   (N: other 3D views of the page opened first, each with its panel)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/app/factstudio live=build/share/factstudio/factstudio-live.js native=build/bench/live_bench
for f in "$bin" "$live" "$native"; do [ -e "$f" ] || { echo "build FACT Studio with Emscripten first (./test.sh): no $f" >&2; exit 2; }; done
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

# steps NAME SLIDERS START FIRST COUNT: COUNT values of slider FIRST (and the two after it when
# SLIDERS is 3: a TCA's chambers alike) going up from START by 1 % of 9.3 psi, then back.
steps() {
  python3 - "$@" <<'PY'
import json, sys
name, n, sliders, start, first, count = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), int(sys.argv[5]), int(sys.argv[6])
base = [start] * n
rows = []
for k in list(range(count)) + list(range(count, -1, -1)):
    v = list(base)
    for c in range(sliders): v[first + c] = start + 0.093 * k
    rows.append(v)
json.dump({"model": "large", "values": rows}, open(name, "w"))
plan = [{"model": "large", "set": {}}] + [{"set": {str(i): x for i, x in enumerate(r)}} for r in rows[1:31]]
json.dump(plan, open(name + ".plan", "w"))
PY
}
tca_scene() {  # the shipped scene without animations, its meshes found from scenes/
  sed "s#\.\./assets/#$PWD/assets/#g" "scenes/$1" | python3 -c "
import re, sys
t = sys.stdin.read()
for k in ('animations', 'turntables'): t = re.sub(r'\n' + k + r':\n(  .*\n)*', '\n', t)
sys.stdout.write(t)"
}
mkdir -p "$out/scenes"
tca_scene fig10-tca-robot.yaml > "$out/scenes/fig10.yaml"
tca_scene fig9-tca-hexapod.yaml > "$out/scenes/hexapod.yaml"
$bin export "$out/scenes/fig10.yaml" -o "$out/fig10.json" -q
$bin export "$out/scenes/hexapod.yaml" -o "$out/hexapod.json" -q
steps "$out/fig10.steps" 9 3 2.0 0 50        # leg 1's chambers alike, from 2 psi
steps "$out/hexapod.steps" 18 1 7.0 0 20     # leg 1's first chamber, from the 7 psi operating point
$bin figures --scenes "$out/scenes" -o "$out/page" --size 160x120 --spp 1 -q

echo "# FACT Studio $($bin --version | head -1), $(nproc) CPUs; ms per slider step (1 % of the range)"
printf '%-10s %10s %10s %8s %12s %16s\n' robot native wasm ratio "page solve" "input to paint"
for robot in fig10 hexapod; do
  n=$($native "$out/$robot.json" "$out/$robot.steps" | python3 -c 'import json,sys; print(json.load(sys.stdin)["ms_per_step"])')
  w=$(node bench/live_bench.mjs "$live" "$out/$robot.json" "$out/$robot.steps" | python3 -c 'import json,sys; print(json.load(sys.stdin)["ms_per_step"])')
  # The page's sliders are named by actuator; the plan above uses indices: map them.
  python3 - "$out/$robot.steps.plan" "$out/$robot.json" <<'PY'
import json, sys
plan = json.load(open(sys.argv[1]))
names = []
for c in json.load(open(sys.argv[2]))["constraints"]:
    if c.get("kind") == "tca": names += [f'{c["name"]}.chamber{k}' for k in (1, 2, 3)]
for step in plan: step["set"] = {names[int(i)]: x for i, x in step["set"].items()}
json.dump(plan, open(sys.argv[1], "w"))
PY
  view=$(grep -o "data-id=\"$robot-[^\"]*\.glb\"" "$out/page/index.html" | head -1 | sed 's/data-id="\(.*\)"/\1/')
  page=$(OPEN_OTHERS=${OPEN_OTHERS:-0} node tests/web/actuation-check.mjs "$out/page/index.html" "$view" "$out/$robot.steps.plan" | python3 -c '
import json, statistics, sys
j = json.load(sys.stdin)
s = j["steps"][1:]
print(statistics.median(x["solveMs"] for x in s), statistics.median(x["inputToPaintMs"] for x in s))')
  read -r ps pp <<< "$page"
  awk -v r="$robot" -v n="$n" -v w="$w" -v ps="$ps" -v pp="$pp" 'BEGIN {printf "%-10s %10.3f %10.3f %8.2f %12.2f %16.1f\n", r, n, w, w / n, ps, pp}'
done
