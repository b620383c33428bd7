#!/usr/bin/env bash
# The three parametric hull families: written as STL, checked, floated and filled with
# particles at dp = 0.01 m (ParaView files), and drawn for docs/hulls.md.
#   tools/hulls.sh [OUT_DIR]   (default runs/hulls; about 10 s)
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/hulls}
froude=./build/apps/froude
mkdir -p "$out"
$froude hull prismatic -o "$out/gpph.stl"
$froude hull fridsma --length-beam-ratio 5 --deadrise 20 -o "$out/fridsma-lb5-b20.stl"
$froude hull c1 -o "$out/c1.stl"
for h in gpph fridsma-lb5-b20 c1; do
  $froude mesh "$out/$h.stl" | grep -E "closed|oriented|self-intersections|^volume"
  $froude fill "$out/$h.stl" --dp 0.01 -o "$out/$h-surface.vtp"
  $froude fill "$out/$h.stl" --dp 0.01 --solid -o "$out/$h-solid.vtp"
done
# Static floating positions: the GPPH and C1 at their published masses and centres of gravity
# (C1: LCG at the towing point, x = 0.945 m; its VCG is not published, 0.15 m is assumed).
$froude hydrostatics "$out/gpph.stl" --mass 101.51 --cog 0.8439,0,0.1379
$froude hydrostatics "$out/c1.stl" --mass 106.07 --cog 0.945,0,0.15
$froude hydrostatics "$out/fridsma-lb5-b20.stl" --mass 10.9 --cog 0.5,0,0.08
MPLBACKEND=Agg /usr/bin/python3 tools/plot_hulls.py "$out" docs/img/hulls-filled.png
