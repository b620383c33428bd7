#!/bin/bash
# Half tank against whole tank (docs/validation.md "Symmetry planes"): the demo tow at
# dp = 0.04 and 0.03 m built as its half (tank.symmetry: true) and whole, then the comparison plot.
# About 6 minutes on 2 cores. Usage: tools/run_symmetry_validation.sh [FROUDE_BINARY]
set -euo pipefail
cd "$(dirname "$0")/.."
froude=${1:-build/apps/froude}
mkdir -p out/sym
for dp in 0.04 0.03; do
  for sym in true false; do
    "$froude" tow tows/demo.yaml -o "out/sym/demo-dp$dp-sym$sym" --no-plots --set "resolutions=[$dp]" \
      --set "tank.symmetry=$sym" --set physics.boundary=dbc > "out/sym/demo-dp$dp-sym$sym.log" 2>&1
  done
  paste -d, <(cut -d, -f5,9,12,21,25 "out/sym/demo-dp$dp-symtrue/results.csv") \
            <(cut -d, -f5,9,12,21,25 "out/sym/demo-dp$dp-symfalse/results.csv")
done
MPLBACKEND=Agg /usr/bin/python3 tools/plot_symmetry.py out/sym/demo-dp0.03-symtrue/runs/V2.6861-dp0.03 \
  out/sym/demo-dp0.03-symfalse/runs/V2.6861-dp0.03 docs/img/symmetry-demo.png
