#!/usr/bin/env bash
# Where the lattice cuts the hull (docs/validation.md, "The equilibrium search under mDBC, and the
# lattice under the hull"): the Fridsma held at 2.55 deg and 34.6 mm at 4.49 m/s, dp 0.028 m, under
# mDBC and DBC, and mDBC with the hull's particles along its surface (hull.particles: conforming),
# then moved dp/3 and 2 dp/3 downstream (continued runs); the free hull started about dp/3 and
# 2 dp/3 further downstream at dp 0.028 and 0.019 m, on the lattice and along the surface; the
# table and the plot.
#   tools/run_lattice_cut.sh [RUNS_DIR]   (default runs/lattice-cut; about 2 hours on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/lattice-cut}
froude=./build/apps/froude
# (Measured before the tow's mDBC boundaries were floored at ambient: the case's floor, -1 atm.)
tow=(tows/fridsma.yaml --no-plots --only-speed 4.493)
tension() { [ "$1" = dbc ] || echo "--set physics.mdbc_pressure_floor=-101325"; }
for b in mdbc dbc mdbc-conforming; do
  set_layout=(--set hull.particles=lattice)
  [ "$b" = mdbc-conforming ] && set_layout=(--set hull.particles=conforming)
  # shellcheck disable=SC2046
  $froude tow "${tow[@]}" --set "resolutions=[0.028]" --set time.end=2 --set time.average_from=1 \
    --set physics.boundary=${b%-conforming} --set hull.mode=captive --set hull.trim_deg=2.55 --set hull.heave_m=0.0375 \
    "${set_layout[@]}" $(tension "$b") -o "$runs/captive-$b"
  /usr/bin/python3 tools/lattice_cut.py shift "$runs/captive-$b/runs/V4.4930-dp0.028" "$runs/shift-$b" 0.028
  for k in 0 1; do $froude run "$runs/shift-$b/s$k/case.yaml" -o "$runs/shift-$b/s$k"; done
done
# The bow 0.2286 m (0.2 L_OA, the default) behind the inlet, then about dp/3 and 2 dp/3 further.
free() { # layout dp bow...
  local layout=$1 dp=$2; shift 2
  local tag=free
  [ "$layout" = conforming ] && tag=free-conforming
  for bow in "$@"; do
    $froude tow "${tow[@]}" --set "resolutions=[$dp]" --set time.end=3 --set physics.boundary=mdbc \
      --set hull.particles=$layout --set tank.bow_to_inlet=$bow $(tension mdbc) -o "$runs/$tag-dp$dp-bow$bow"
  done
}
free lattice 0.028 0.2286 0.237333 0.246667
free lattice 0.019 0.2286 0.234933 0.241267
free conforming 0.028 0.2286 0.237333 0.246667
free conforming 0.019 0.2286
MPLBACKEND=Agg /usr/bin/python3 tools/lattice_cut.py plot "$runs" docs/img
