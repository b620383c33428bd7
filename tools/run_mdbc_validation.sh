#!/usr/bin/env bash
# DBC against mDBC (docs/validation.md "Modified dynamic boundaries"): still water, the floating
# boxes, the Fridsma hull at dp 0.04 m, the plots; then the other validations (dam break, channel,
# wedge entry) under mDBC, their numbers printed by the plot scripts (plots to RUNS_DIR/img).
#   tools/run_mdbc_validation.sh [RUNS_DIR]   (default runs/mdbc; about 35 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/mdbc}
froude=./build/apps/froude
for b in dbc mdbc; do
  $froude run cases/still-water-2d.yaml --set physics.boundary=$b -o "$runs/still-water-$b"
  $froude run cases/floating-box-2d.yaml --dp 0.025 --end-time 4 --set physics.boundary=$b -o "$runs/floating-box-2d-$b"
  $froude run cases/floating-box-3d.yaml --dp 0.05 --end-time 3 --set physics.boundary=$b -o "$runs/floating-box-3d-$b"
  # as measured: the hydrostatic clone, the lattice, tension to -1 atm (the tow's mDBC defaults are now others)
  clone=(); [ $b = mdbc ] && clone=(--set physics.mdbc_clone=hydrostatic --set hull.particles=lattice --set physics.mdbc_pressure_floor=-101325)
  $froude tow tows/fridsma.yaml --set "resolutions=[0.04]" --set time.end=3 --set physics.boundary=$b "${clone[@]}" -o "$runs/fridsma-$b"
done
MPLBACKEND=Agg /usr/bin/python3 tools/plot_mdbc.py "$runs" docs/img
e=$runs/existing-mdbc
mkdir -p "$e/img"
$froude run cases/dambreak-lobovsky-2d.yaml --set physics.boundary=mdbc -o "$e/lobovsky-h30"
$froude run cases/dambreak-lobovsky-2d.yaml --dp 0.005 --set physics.boundary=mdbc -o "$e/lobovsky-h60"
$froude run cases/channel-2d.yaml --set physics.boundary=mdbc -o "$e/channel-2d"
for dp in 0.02 0.01; do
  $froude run cases/wedge-entry-forced-2d.yaml --dp $dp --set physics.boundary=mdbc -o "$e/wedge-forced-dp$dp"
  $froude run cases/wedge-drop-2d.yaml --dp $dp --set physics.boundary=mdbc -o "$e/wedge-drop-dp$dp"
done
MPLBACKEND=Agg /usr/bin/python3 tools/plot_validation.py "$e" "$e/img"
MPLBACKEND=Agg /usr/bin/python3 tools/plot_bodies.py "$e" "$e/img"
# The gradient clone (physics.mdbc_clone: gradient) on the wedges and the coarse dam break.
g=$runs/existing-mdbc-gradient
mkdir -p "$g/img"
clone=(--set physics.boundary=mdbc --set physics.mdbc_clone=gradient)
$froude run cases/dambreak-lobovsky-2d.yaml "${clone[@]}" -o "$g/lobovsky-h30"
for dp in 0.02 0.01; do
  $froude run cases/wedge-entry-forced-2d.yaml --dp $dp "${clone[@]}" -o "$g/wedge-forced-dp$dp"
  $froude run cases/wedge-drop-2d.yaml --dp $dp "${clone[@]}" -o "$g/wedge-drop-dp$dp"
done
MPLBACKEND=Agg /usr/bin/python3 tools/plot_validation.py "$g" "$g/img"
MPLBACKEND=Agg /usr/bin/python3 tools/plot_bodies.py "$g" "$g/img"
