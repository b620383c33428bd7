#!/usr/bin/env bash
# The wetted footprint, the resistance models, the start attitude and the equilibrium search
# (docs/validation.md, "Wetted footprint, friction, the start and captive runs"): the Fridsma hull
# at dp 0.04 m, DBC and mDBC, from the static float and from Savitsky's attitude; mDBC without the
# wall viscosity and with density diffusion at the walls; the equilibrium search at 4.49 m/s; the plot.
#   tools/run_footprint_validation.sh [RUNS_DIR]   (default runs/footprint; about 65 minutes on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/footprint}
froude=./build/apps/froude
tow() { $froude tow tows/fridsma.yaml --no-plots --set "resolutions=[0.04]" --set time.end=3 "$@"; }
for b in dbc mdbc; do
  tow --set physics.boundary=$b -o "$runs/fridsma-$b-savitsky-start"
  tow --set physics.boundary=$b --set time.start_attitude=static -o "$runs/fridsma-$b-static-start"
done
tow --set physics.boundary=mdbc --set physics.wall_viscosity_factor=0 --only-speed 4.493 -o "$runs/fridsma-mdbc-no-wall-viscosity"
tow --set physics.boundary=mdbc --set physics.diffusion_with_walls=true --only-speed 4.493 -o "$runs/fridsma-mdbc-wall-diffusion"
$froude tow tows/fridsma.yaml --no-plots --set "resolutions=[0.04]" --set time.end=2 --set hull.mode=equilibrium \
  --set hull.max_iterations=6 --only-speed 4.493 -o "$runs/fridsma-dbc-equilibrium"
# The target resolution, one speed (about 15 minutes each).
for b in dbc mdbc; do
  $froude tow tows/fridsma.yaml --no-plots --set "resolutions=[0.019]" --set time.end=3 --set physics.boundary=$b \
    --only-speed 4.493 -o "$runs/fridsma-$b-dp0.019"
done
MPLBACKEND=Agg /usr/bin/python3 tools/plot_footprint.py docs/img/footprint-resistance.png \
  "DBC=$runs/fridsma-dbc-savitsky-start" "mDBC=$runs/fridsma-mdbc-savitsky-start"
