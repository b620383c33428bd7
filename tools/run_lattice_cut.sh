#!/usr/bin/env bash
# Where the lattice cuts the hull (docs/validation.md, "The equilibrium search under mDBC, and the
# lattice under the hull"): the Fridsma held at 2.55 deg and 34.6 mm at 4.49 m/s, dp 0.028 m, under
# mDBC and DBC, then moved dp/3 and 2 dp/3 downstream (continued runs); the free hull started
# about dp/3 and 2 dp/3 further downstream at dp 0.028 and 0.019 m; the table and the plot.
#   tools/run_lattice_cut.sh [RUNS_DIR]   (default runs/lattice-cut; about 80 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/lattice-cut}
froude=./build/apps/froude
tow=(tows/fridsma.yaml --no-plots --only-speed 4.493)
for b in mdbc dbc; do
  $froude tow "${tow[@]}" --set "resolutions=[0.028]" --set time.end=2 --set time.average_from=1 \
    --set physics.boundary=$b --set hull.mode=captive --set hull.trim_deg=2.55 --set hull.heave_m=0.0375 \
    -o "$runs/captive-$b"
  /usr/bin/python3 tools/lattice_cut.py shift "$runs/captive-$b/runs/V4.4930-dp0.028" "$runs/shift-$b" 0.028
  for k in 0 1; do $froude run "$runs/shift-$b/s$k/case.yaml" -o "$runs/shift-$b/s$k"; done
done
# The bow 0.2286 m (0.2 L_OA, the default) behind the inlet, then about dp/3 and 2 dp/3 further.
free() { # dp bow...
  local dp=$1; shift
  for bow in "$@"; do
    $froude tow "${tow[@]}" --set "resolutions=[$dp]" --set time.end=3 --set physics.boundary=mdbc \
      --set tank.bow_to_inlet=$bow -o "$runs/free-dp$dp-bow$bow"
  done
}
free 0.028 0.2286 0.237333 0.246667
free 0.019 0.2286 0.234933 0.241267
MPLBACKEND=Agg /usr/bin/python3 tools/lattice_cut.py plot "$runs" docs/img
