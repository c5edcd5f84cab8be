#!/usr/bin/env bash
# Installs FACT Studio into a temporary prefix as a user would, then checks the
# installation: its files; a program built against the FACT core alone, through the CMake
# package, through pkg-config, and with FACT Studio as a subproject, and one on the model
# library alone; and the installed factstudio run through every documented example from a
# copy of its shipped examples.
#
# The three parts run as three CTest tests: `prefix` installs and checks the files (the
# other two need it, a CTest fixture), then `consumers` and `examples` run side by side,
# each in its own folder, reading the prefix only.
#
# usage: install_test.sh SOURCE_DIR BUILD_DIR WORK_DIR prefix|consumers|examples
set -euo pipefail
src=$(realpath "$1") build=$(realpath "$2") part=$4
mkdir -p "$3" && top=$(realpath "$3")
prefix=$top/prefix work=$top/work-$part
rm -rf "$work" && mkdir -p "$work"
fail() { echo "install test ($part): $*" >&2; exit 1; }

if [ "$part" = prefix ]; then
rm -rf "$prefix"
cmake --install "$build" --prefix "$prefix" >/dev/null
for f in bin/factstudio lib/factstudio/libfactstudio_embree.so lib/factstudio/libfactstudio_assimp.so \
         share/factstudio/viewer.js share/man/man1/factstudio.1.gz share/bash-completion/completions/factstudio \
         share/zsh/vendor-completions/_factstudio share/factstudio/examples/scenes/fig10-tca-robot.yaml \
         share/factstudio/examples/scenes/measured/table3-5psi.csv share/factstudio/examples/assets/tca/leg.stl \
         lib/libfact.a lib/libfact.so include/factstudio/fact/analysis.h lib/cmake/FactStudio/FactStudioConfig.cmake \
         lib/pkgconfig/factstudio.pc share/doc/factstudio/LICENSE share/doc/factstudio/CHANGELOG.md; do
  [ -e "$prefix/$f" ] || fail "the installation has no $f"
done
echo "installed files: ok"

# The man page and the completions name every command the program has.
commands=$("$prefix/bin/factstudio" help | sed -n '/^Commands:/,/^$/p' | awk 'NF > 1 {print $1}')
[ -n "$commands" ] || fail "factstudio help lists no commands"
# Read whole first: `zcat | grep -q` under pipefail fails when grep stops reading early (SIGPIPE).
man_text=$(zcat "$prefix/share/man/man1/factstudio.1.gz")
for c in $commands; do
  grep -qxF ".SS ${c//-/\\-}" <<<"$man_text" || fail "the man page has no section for $c"
  grep -q "^    $c) " "$prefix/share/bash-completion/completions/factstudio" || fail "the bash completion lacks $c"
  grep -q "^    '$c:" "$prefix/share/zsh/vendor-completions/_factstudio" || fail "the zsh completion lacks $c"
done
bash -c "source '$prefix/share/bash-completion/completions/factstudio'; COMP_WORDS=(factstudio ana); COMP_CWORD=1; _factstudio; [ \"\${COMPREPLY[*]}\" = analyze ]" ||
  fail "bash completion does not complete 'ana' to analyze"
man -l "$prefix/share/man/man1/factstudio.1.gz" >/dev/null 2>"$work/man.err" || fail "man cannot format the man page"
[ ! -s "$work/man.err" ] || fail "man warns about the man page: $(cat "$work/man.err")"
echo "man page and completions: ok"

# The Python package, where the build made one: as setup.sh puts it on python3's path (a .pth
# file in a site folder), it imports in a fresh interpreter, finds its modules under the
# prefix, and renders.
if [ -d "$build/python/factstudio" ]; then
  [ -f "$prefix/lib/python3/dist-packages/factstudio/__init__.py" ] || fail "the installation has no Python package"
  mkdir -p "$work/site" && echo "$prefix/lib/python3/dist-packages" > "$work/site/factstudio.pth"
  (cd "$prefix/share/factstudio/examples" && /usr/bin/python3 -c "import site; site.addsitedir('$work/site'); import factstudio; \
    s = factstudio.load('scenes/fig10-tca-robot.yaml'); assert s.render(size=(32, 24), spp=1).shape == (24, 32, 3)") ||
    fail "the installed Python package does not import and render"
  echo "Python package: ok"
fi
fi

if [ "$part" = consumers ]; then
# Fig. 10 built in code against libfact: 3 DOF, Type 2, and K_zz = 3 EA / L by hand.
expected_kzz=$(python3 -c "import math; d=0.5298*0.0254; print(3*316e3*math.pi*d*d/4/(4.75*0.0254))")
check_consumer() {  # the program's output, and what it may link
  local out=$1 exe=$2
  grep -qx "dof 3" <<<"$out" && grep -qx "type 3DOF Type 2" <<<"$out" || fail "$exe: $out"
  python3 -c "import sys; k=float('$(sed -n 's/^kzz //p' <<<"$out")'); sys.exit(abs(k/$expected_kzz-1) > 1e-9)" ||
    fail "$exe: K_zz $(sed -n 's/^kzz //p' <<<"$out") N/m, by hand $expected_kzz"
  if readelf -d "$exe" | grep -Ei "NEEDED.*(embree|cgal|assimp|gmp|yaml|png|OSMesa|freetype)"; then fail "$exe links more than the FACT core"; fi
}
# The libraries a FACT-only consumer must not need are made impossible to find.
no_render=(-DCMAKE_DISABLE_FIND_PACKAGE_embree=ON -DCMAKE_DISABLE_FIND_PACKAGE_CGAL=ON -DCMAKE_DISABLE_FIND_PACKAGE_assimp=ON
           -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON)
cmake --no-warn-unused-cli -S "$src/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" "${no_render[@]}" >/dev/null
cmake --build "$work/consumer" >/dev/null
check_consumer "$("$work/consumer/fig10_pfs")" "$work/consumer/fig10_pfs"
readelf -d "$work/consumer/fig10_pfs" | grep -q "NEEDED.*libfact.so" || fail "the CMake consumer does not link libfact.so"
echo "find_package(FactStudio) consumer: ok"

export PKG_CONFIG_PATH=$prefix/lib/pkgconfig
# shellcheck disable=SC2046
c++ -std=c++17 -O1 "$src/tests/install/consumer/main.cpp" -o "$work/pc_consumer" $(pkg-config --cflags --libs factstudio) -Wl,-rpath,"$prefix/lib"
check_consumer "$("$work/pc_consumer")" "$work/pc_consumer"
echo "pkg-config consumer: ok"

cmake --no-warn-unused-cli -S "$src/tests/install/consumer" -B "$work/subproject" -DFACT_SUBPROJECT="$src" "${no_render[@]}" \
      -DCMAKE_CXX_COMPILER_LAUNCHER="$(command -v ccache || true)" >/dev/null
cmake --build "$work/subproject" -j"$(nproc)" >/dev/null
check_consumer "$("$work/subproject/fig10_pfs")" "$work/subproject/fig10_pfs"
[ "$(ctest --test-dir "$work/subproject" -N | sed -n 's/^Total Tests: //p')" = 0 ] || fail "the subproject registers tests"
others=$(cmake --build "$work/subproject" --target help | sed -n 's/^\.\.\. \([^ ]*\).*/\1/p' |
         grep -Ev '^(all|clean|depend|edit_cache|rebuild_cache|install.*|list_install_components|fig10_pfs|fig10_pose|factstudio_.*|.*\.(o|i|s))$' || true)
[ -z "$others" ] || fail "the subproject adds targets outside the factstudio_ namespace: $others"
echo "add_subdirectory consumer: ok"

# The Fig. 10 robot on the model library alone, built in code and read from the model
# description `export` writes: its 9.3 psi pose by the large model is the one `analyze
# --model large` reads from the scene file, to 1e-12 (rad, in).
scenes=$prefix/share/factstudio/examples/scenes
if readelf -d "$work/subproject/fig10_pose" | grep -Ei "NEEDED.*(embree|cgal|assimp|gmp|yaml|png|OSMesa|freetype|fmt)"; then fail "fig10_pose links more than Eigen and the model"; fi
"$prefix/bin/factstudio" analyze "$scenes/fig10-tca-robot.yaml" --model large --json >"$work/fig10-large.json"
"$prefix/bin/factstudio" export "$scenes/fig10-tca-robot.yaml" -o "$work/fig10.json" --quiet
for input in "" "$work/fig10.json"; do
  pose=$("$work/subproject/fig10_pose" $input)
  python3 - "$work/fig10-large.json" "$pose" <<'PY' || fail "fig10_pose $input differs from analyze --model large: $pose"
import json, sys
motion = next(m for m in json.load(open(sys.argv[1]))["motions"] if m["name"] == "leg1 at 9.3 psi")
pose = motion["large"]["pose"]
expected = pose["rotation_vector"] + pose["translation"]
got = [float(x) for x in sys.argv[2].split()]
worst = max(abs(a - b) for a, b in zip(got, expected))
print(f"fig10_pose: worst difference from analyze {worst:.3g}", file=sys.stderr)
sys.exit(len(got) != 6 or worst > 1e-12)
PY
done
echo "model-library consumer (built in code, and from its model description): ok"

fi

if [ "$part" = examples ]; then
# The installed program, on PATH, through every documented example.
"$prefix/bin/factstudio" --version | grep -q "^factstudio [0-9]" || fail "--version"
python3 "$src/tests/install/run_examples.py" "$src" "$prefix/bin" "$work/examples" "$prefix/share/factstudio/examples"
fi
