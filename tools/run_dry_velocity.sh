#!/usr/bin/env bash
# Dry boundary particles by an edge (docs/validation.md, "Dry particles by an edge"): the Fridsma
# hull under the tow's defaults with the dry particles moving with the water around them (the
# default, physics.mdbc_dry_velocity: fluid) against their wall's velocity (wall, the form before
# 2026-12-24), at 4.49 m/s and dp 0.04, 0.028, 0.023, 0.019 and 0.016 m, and at 5.99 m/s and dp 0.019 m;
# then where the lift acts along the hull at dp 0.019 m (docs/img/fridsma-lift-distribution.png).
#   tools/run_dry_velocity.sh [RUNS_DIR]   (default runs/dry-velocity; about 3.5 hours on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/dry-velocity}
froude=./build/apps/froude
one() { $froude tow tows/fridsma.yaml --no-plots --set time.end=3 "$@"; }
for dry in fluid wall; do
  for dp in 0.04 0.028 0.023 0.019 0.016; do
    one --set "resolutions=[$dp]" --only-speed 4.493 --set physics.mdbc_dry_velocity=$dry -o "$runs/$dry-dp$dp-V4.493"
  done
  one --set "resolutions=[0.019]" --only-speed 5.99 --set physics.mdbc_dry_velocity=$dry -o "$runs/$dry-dp0.019-V5.99"
done
MPLBACKEND=Agg /usr/bin/python3 tools/hull_lift_distribution.py \
  "$runs/wall-dp0.019-V4.493/runs/V4.4930-dp0.019" "$runs/fluid-dp0.019-V4.493/runs/V4.4930-dp0.019" \
  --out docs/img/fridsma-lift-distribution.png \
  --labels "dry particles at the wall's velocity (before);dry particles moving with the water (now)"
MPLBACKEND=Agg /usr/bin/python3 tools/plot_dp_study.py docs/img/fridsma-dry-velocity-dp.png 4.493 \
  "dry particles at the wall's velocity (before)=$runs/wall-dp0.04-V4.493,$runs/wall-dp0.028-V4.493,$runs/wall-dp0.023-V4.493,$runs/wall-dp0.019-V4.493,$runs/wall-dp0.016-V4.493" \
  "dry particles moving with the water (now)=$runs/fluid-dp0.04-V4.493,$runs/fluid-dp0.028-V4.493,$runs/fluid-dp0.023-V4.493,$runs/fluid-dp0.019-V4.493,$runs/fluid-dp0.016-V4.493"
