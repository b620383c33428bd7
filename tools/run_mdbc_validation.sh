#!/usr/bin/env bash
# DBC against mDBC (docs/validation.md "Modified dynamic boundaries"): still water, the floating
# boxes, the Fridsma hull at dp 0.04 m, and the plots.
#   tools/run_mdbc_validation.sh [RUNS_DIR]   (default runs/mdbc; about 20 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/mdbc}
froude=./build/apps/froude
for b in dbc mdbc; do
  $froude run cases/still-water-2d.yaml --set physics.boundary=$b -o "$runs/still-water-$b"
  $froude run cases/floating-box-2d.yaml --dp 0.025 --end-time 4 --set physics.boundary=$b -o "$runs/floating-box-2d-$b"
  $froude run cases/floating-box-3d.yaml --dp 0.05 --end-time 3 --set physics.boundary=$b -o "$runs/floating-box-3d-$b"
  $froude tow tows/fridsma.yaml --set "resolutions=[0.04]" --set time.end=3 --set physics.boundary=$b -o "$runs/fridsma-$b"
done
MPLBACKEND=Agg /usr/bin/python3 tools/plot_mdbc.py "$runs" docs/img
