#!/usr/bin/env bash
# Rebuilds the meshes in assets/ from their OpenSCAD sources. The built meshes are committed,
# so a user needs neither tool; run this after changing a .scad file. Needs Debian's
# openscad and assimp-utils (installed here when missing). The formats are spread on
# purpose, so the paper's scenes exercise the importers a lab's CAD arrives through:
# STL (binary, as OpenSCAD writes it), Wavefront OBJ and binary glTF (GLB).
set -euo pipefail
cd "$(dirname "$0")"
for tool in openscad assimp; do
  if ! command -v "$tool" >/dev/null; then
    package=$tool; [ "$tool" = assimp ] && package=assimp-utils
    sudo=""; [ "$(id -u)" -ne 0 ] && sudo=sudo
    $sudo apt-get install -y -qq --no-install-recommends "$package" >&2
  fi
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# stl SOURCE OUT [openscad -D definitions...]
stl() {
  local source=$1 out=$2
  shift 2
  local defs=()
  for d in "$@"; do defs+=(-D "$d"); done
  openscad --quiet "${defs[@]}" -o "$work/raw.stl" "$source"
  # OpenSCAD writes the facets in an order that changes from run to run: sorted, the same
  # source builds the same bytes.
  {
    echo "solid part"
    awk '/^ *facet/{f=$0; next} /endfacet/{print f; next} {f=f "|" $0}' "$work/raw.stl" | LC_ALL=C sort |
      awk '{n=split($0, l, "|"); for (i=1; i<=n; i++) print l[i]; print "  endfacet"}'
    echo "endsolid part"
  } >"$work/part.stl"
  case "$out" in
    *.stl) assimp export "$work/part.stl" "$out" -fstlb >/dev/null ;;  # binary STL: a quarter of the size
    *.obj) assimp export "$work/part.stl" "$out" -fobjnomtl >/dev/null ;;
    *.glb) assimp export "$work/part.stl" "$out" -fglb2 >/dev/null ;;
  esac
  echo "built $out" >&2
}

stl tca/leg.scad tca/leg.stl
stl fig10/stage.scad fig10/stage.glb
stl fig10/base.scad fig10/base.obj
stl hexapod/parts.scad hexapod/stage.glb 'part="stage"'
stl hexapod/parts.scad hexapod/base.obj 'part="base"'
stl wire-flexure/wire.scad wire-flexure/wire.obj

# The wire-flexure plates, one per figure: wire ends from the scenes (mm), the stage's in
# its own frame (the scene's reference point is at the wires' tops).
fig3='[[25,0,0],[-12.5,21.650635,0],[-12.5,-21.650635,0]]'
fig6='[[15,0,0],[-15,0,0]]'
fig7_stage='[[17.6777,-17.6777,0],[17.6777,17.6777,0],[6.4705,24.1481,0],[-24.1481,6.4705,0],[-24.1481,-6.4705,0],[6.4705,-24.1481,0]]'
fig7_base='[[38.6370,-10.3528,0],[38.6370,10.3528,0],[-10.3528,38.6370,0],[-28.2843,28.2843,0],[-28.2843,-28.2843,0],[-10.3528,-38.6370,0]]'
stl wire-flexure/plate.scad wire-flexure/fig3-stage.stl "points=$fig3" side=1
stl wire-flexure/plate.scad wire-flexure/fig3-base.stl "points=$fig3" side=-1
stl wire-flexure/plate.scad wire-flexure/fig6-stage.stl "points=$fig6" side=1
stl wire-flexure/plate.scad wire-flexure/fig6-base.stl "points=$fig6" side=-1
stl wire-flexure/plate.scad wire-flexure/fig7-stage.stl "points=$fig7_stage" side=1
stl wire-flexure/plate.scad wire-flexure/fig7-base.stl "points=$fig7_base" side=-1
