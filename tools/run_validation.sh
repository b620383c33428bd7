#!/usr/bin/env bash
# Runs the validation cases and draws the plots of docs/validation.md.
#   tools/run_validation.sh [RUNS_DIR]   (default runs/)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs}
froude=./build/apps/froude
$froude run cases/still-water-2d.yaml -o "$runs/still-water-2d"
$froude run cases/dambreak-lobovsky-2d.yaml -o "$runs/lobovsky-h30"
$froude run cases/dambreak-lobovsky-2d.yaml --dp 0.005 -o "$runs/lobovsky-h60"
$froude run cases/poiseuille-2d.yaml -o "$runs/poiseuille-2d"
$froude run cases/channel-2d.yaml -o "$runs/channel-2d"          # about 3 minutes on 2 cores
# channel-3d, coarse (dp = 1/12 m: 12 particles across, 6 deep), 20 s: about 12 minutes on 2 cores
$froude run cases/channel-3d.yaml -o "$runs/channel-3d-coarse" --dp 0.0833333333333333 --end-time 20
# channel-3d at its own dp = 0.05 m takes about 4.5 minutes per simulated second on 2 cores:
#   $froude run cases/channel-3d.yaml -o "$runs/channel-3d" --end-time 2.5
MPLBACKEND=Agg /usr/bin/python3 tools/plot_validation.py "$runs" docs/img
