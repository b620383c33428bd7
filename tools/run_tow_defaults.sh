#!/usr/bin/env bash
# The tow's defaults (docs/validation.md, "No tension at the hull, and the tow's defaults"): the
# Fridsma hull under mDBC with its particles along its surface, boundaries floored at ambient (the
# default) against tension allowed to -1 atm, at 2.995, 4.49 and 5.99 m/s, dp 0.028 and 0.019 m;
# the defaults at dp 0.04, 0.023 and 0.016 m besides for the dp study (and 2.995 m/s at 0.019 m);
# the equilibrium search at dp 0.04, 0.028 and 0.023 m; the table and the plot.
#   tools/run_tow_defaults.sh [RUNS_DIR]   (default runs/tow-defaults; about 3.5 hours on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/tow-defaults}
froude=./build/apps/froude
one() { $froude tow tows/fridsma.yaml --no-plots --set time.end=3 "$@"; }
tension=(--set physics.mdbc_pressure_floor=-101325)
for v in 2.995 4.493 5.99; do
  one --set "resolutions=[0.028]" --only-speed $v -o "$runs/floor-dp0.028-V$v"
  one --set "resolutions=[0.028]" --only-speed $v "${tension[@]}" -o "$runs/tension-dp0.028-V$v" || true # dives at 5.99
done
for v in 2.995 4.493 5.99; do one --set "resolutions=[0.019]" --only-speed $v -o "$runs/floor-dp0.019-V$v"; done
one --set "resolutions=[0.019]" --only-speed 4.493 "${tension[@]}" -o "$runs/tension-dp0.019-V4.493"
for dp in 0.04 0.023 0.016; do one --set "resolutions=[$dp]" --only-speed 4.493 -o "$runs/floor-dp$dp-V4.493"; done
for dp in 0.04 0.028 0.023; do
  one --set "resolutions=[$dp]" --only-speed 4.493 --set hull.mode=equilibrium -o "$runs/equilibrium-dp$dp"
done
MPLBACKEND=Agg /usr/bin/python3 tools/plot_dp_study.py docs/img/fridsma-defaults-dp.png 4.493 \
  "tension to -1 atm, free=$runs/tension-dp0.028-V4.493,$runs/tension-dp0.019-V4.493" \
  "no tension (the defaults), free=$runs/floor-dp0.04-V4.493,$runs/floor-dp0.028-V4.493,$runs/floor-dp0.023-V4.493,$runs/floor-dp0.019-V4.493,$runs/floor-dp0.016-V4.493" \
  "no tension (the defaults), equilibrium search=$runs/equilibrium-dp0.04,$runs/equilibrium-dp0.028,$runs/equilibrium-dp0.023"
