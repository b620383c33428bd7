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
MPLBACKEND=Agg /usr/bin/python3 tools/plot_validation.py "$runs" docs/img
