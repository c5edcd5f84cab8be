#!/usr/bin/env bash
# Builds the Debian package with CPack and checks it: its control fields, that it holds the
# program, modules, man page, completions and examples, that lintian finds no error, and
# that the program unpacked from it runs.
#
# usage: deb_test.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$(realpath "$1") work=$2
rm -rf "$work" && mkdir -p "$work" && work=$(realpath "$work")
fail() { echo "deb test: $*" >&2; exit 1; }

(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake" -B "$work" >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; fail "cpack failed"; }
deb=$(ls "$work"/factstudio_*_*.deb)
info=$(dpkg-deb --info "$deb")
echo "$info" | sed -n '/Package:/,$p'
for field in "Package: factstudio" "Section: science" "Depends:.*libembree3-3" "Depends:.*libassimp5" "Depends:.*libosmesa6" \
             "Depends:.*libyaml-cpp" "Depends:.*fonts-dejavu-core"; do
  grep -Eq "^ $field" <<<"$info" || fail "the control file has no '$field'"
done
contents=$(dpkg-deb --contents "$deb" | awk '{print $NF}')
for f in ./usr/bin/factstudio ./usr/lib/factstudio/libfactstudio_embree.so ./usr/lib/factstudio/libfactstudio_assimp.so \
         ./usr/share/man/man1/factstudio.1.gz ./usr/share/bash-completion/completions/factstudio ./usr/share/zsh/vendor-completions/_factstudio \
         ./usr/share/factstudio/viewer.js ./usr/share/factstudio/examples/scenes/fig10-tca-robot.yaml ./usr/share/doc/factstudio/copyright \
         ./usr/share/doc/factstudio/changelog.gz ./usr/include/factstudio/fact/analysis.h ./usr/lib/pkgconfig/factstudio.pc; do
  grep -qxF "$f" <<<"$contents" || fail "the package has no $f"
done
echo "contents: ok ($(wc -l <<<"$contents") entries)"

lintian --tag-display-limit 0 "$deb" >"$work/lintian.txt" 2>&1 || true
sed -n '/^[EWIN]:/p' "$work/lintian.txt"
if grep -q "^E:" "$work/lintian.txt"; then fail "lintian reports errors"; fi
echo "lintian: no errors, $(grep -c '^W:' "$work/lintian.txt" || true) warnings"

# Unpacked as dpkg would, the program finds its modules and examples from its own prefix.
dpkg-deb -x "$deb" "$work/root"
"$work/root/usr/bin/factstudio" --version | head -1
cp -r "$work/root/usr/share/factstudio/examples" "$work/examples"
(cd "$work/examples" && "$work/root/usr/bin/factstudio" render scenes/fig10-tca-robot.yaml --size 64x48 --spp 1 -q -o robot.png) ||
  fail "the unpacked program cannot render"
[ -s "$work/examples/robot.png" ] || fail "the unpacked program wrote no image"
echo "unpacked program: ok"

# The Python package, where the build made one: it imports from the unpacked tree, finds the
# modules under the same prefix, and renders.
if [ -d "$build/python/factstudio" ]; then
  grep -qxF ./usr/lib/python3/dist-packages/factstudio/__init__.py <<<"$contents" || fail "the package has no Python package"
  (cd "$work/examples" && PYTHONPATH="$work/root/usr/lib/python3/dist-packages" /usr/bin/python3 -c \
    "import factstudio; s = factstudio.load('scenes/fig10-tca-robot.yaml'); assert s.render(size=(32, 24), spp=1).shape == (24, 32, 3)") ||
    fail "the unpacked Python package cannot render"
  echo "unpacked Python package: ok"
fi
