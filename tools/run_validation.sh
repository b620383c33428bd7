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
# channel-3d (dp = 0.05 m, 20 s) takes hours on 2 cores: run it when you have them, e.g.
#   $froude run cases/channel-3d.yaml -o "$runs/channel-3d"
MPLBACKEND=Agg /usr/bin/python3 tools/plot_validation.py "$runs" docs/img
