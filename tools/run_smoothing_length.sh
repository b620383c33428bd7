#!/usr/bin/env bash
# The smoothing length h/dp = 1.5 against 2 (docs/validation.md "The smoothing length"): the 2-D
# Lobovsky dam break at dp = H/30 and H/60, the SPHERIC-2 3-D dam break at dp = 0.02 m (wall layers
# as deep as the kernel's support, ceil(2 h/dp)), and the Fridsma tow at dp = 0.019 m, 4.49 m/s; the
# numbers and docs/img/smoothing-length.png, then the cost per step in one sitting (froude bench).
#   tools/run_smoothing_length.sh [RUNS_DIR]   (default runs/smoothing-length; about 1 h on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/smoothing-length}
froude=${FROUDE:-./build/apps/froude}
mkdir -p "$runs"
layers() { /usr/bin/python3 -c "import math; print(math.ceil(2 * $1 - 1e-9))"; }
for r in 1.5 2.0; do
  n=$(layers $r)
  sed -e "s/coefh: 1.0/h_over_dp: $r/" -e "s/layers: 3/layers: $n/" cases/dambreak-lobovsky-2d.yaml > "$runs/lob-$r.yaml"
  sed -e "s/coefh: 1.0/h_over_dp: $r/" -e "s/layers: 2/layers: $n/g" cases/dambreak-3d.yaml > "$runs/db3-$r.yaml"
  [ -f "$runs/lob30-$r/summary.json" ] || $froude run "$runs/lob-$r.yaml" -o "$runs/lob30-$r" > "$runs/lob30-$r.log" 2>&1
  [ -f "$runs/lob60-$r/summary.json" ] || $froude run "$runs/lob-$r.yaml" --dp 0.005 -o "$runs/lob60-$r" > "$runs/lob60-$r.log" 2>&1
  [ -f "$runs/db3-$r/summary.json" ] || $froude run "$runs/db3-$r.yaml" -o "$runs/db3-$r" > "$runs/db3-$r.log" 2>&1
  [ -f "$runs/tow-$r/results.csv" ] || $froude tow tows/fridsma.yaml -o "$runs/tow-$r" --no-plots --set "resolutions=[0.019]" \
    --set time.end=3 --only-speed 4.493 --set physics.h_over_dp=$r > "$runs/tow-$r.log" 2>&1
done
MPLBACKEND=Agg /usr/bin/python3 tools/plot_smoothing_length.py "$runs" docs/img
cat "$runs"/tow-*/results.csv
# The cost of a step, alternating the two ratios (medians of three in docs/performance.md).
for k in 1 2 3; do
  for r in 1.5 2.0; do
    $froude bench "$runs/db3-$r.yaml" --steps 100 | grep -E "^steps/s|particle-steps/s" | sed "s/^/db3 h\/dp $r: /"
    $froude bench "$runs/tow-$r/runs/V4.4930-dp0.019/case.yaml" --steps 100 | grep -E "^steps/s|particle-steps/s" | sed "s/^/tow h\/dp $r: /"
  done
done
