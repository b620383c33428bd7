#!/usr/bin/env bash
# The wetted footprint, the resistance models, the start attitude and the equilibrium search
# (docs/validation.md, "Wetted footprint, friction, the start and captive runs"): the Fridsma hull
# at dp 0.04 m, DBC and mDBC, from the static float and from Savitsky's attitude; mDBC without the
# wall viscosity and with density diffusion at the walls; the equilibrium search at 4.49 m/s; the plot.
#   tools/run_footprint_validation.sh [RUNS_DIR]   (default runs/footprint; about 3 hours on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/footprint}
froude=./build/apps/froude
# (These dp 0.04 m runs were measured with mDBC's hydrostatic clone, before the tow's default under
# mDBC became the gradient clone.) Everything here was measured before the tow's defaults became
# mDBC with the hull's particles along its surface and no tension: DBC is named where it ran, and
# the mDBC runs keep the lattice and the case's tension floor (-101325 Pa, or -B/2 if nearer).
asmeasured=(--set hull.particles=lattice --set physics.mdbc_pressure_floor=-101325)
tow() { $froude tow tows/fridsma.yaml --no-plots --set "resolutions=[0.04]" --set time.end=3 "$@"; }
for b in dbc "mdbc --set physics.mdbc_clone=hydrostatic --set hull.particles=lattice --set physics.mdbc_pressure_floor=-101325"; do
  # shellcheck disable=SC2086
  tow --set physics.boundary=$b -o "$runs/fridsma-${b%% *}-savitsky-start"
  # shellcheck disable=SC2086
  tow --set physics.boundary=$b --set time.start_attitude=static -o "$runs/fridsma-${b%% *}-static-start"
done
h=(--set physics.boundary=mdbc --set physics.mdbc_clone=hydrostatic "${asmeasured[@]}")
tow "${h[@]}" --set physics.wall_viscosity_factor=0 --only-speed 4.493 -o "$runs/fridsma-mdbc-no-wall-viscosity"
tow "${h[@]}" --set physics.diffusion_with_walls=true --only-speed 4.493 -o "$runs/fridsma-mdbc-wall-diffusion"
$froude tow tows/fridsma.yaml --no-plots --set "resolutions=[0.04]" --set time.end=2 --set hull.mode=equilibrium \
  --set physics.boundary=dbc --set hull.max_iterations=6 --only-speed 4.493 -o "$runs/fridsma-dbc-equilibrium"
# The target resolution (about 15 minutes a run at 4.49 m/s, 30 at 5.99) and the dp study at 4.49
# m/s (dp 0.028 m: about 5 minutes a run): DBC, mDBC with the hydrostatic clone and with the
# gradient clone (the tow's default under mDBC).
one() { $froude tow tows/fridsma.yaml --no-plots --set time.end=3 "$@"; }
hydro=(--set physics.boundary=mdbc --set physics.mdbc_clone=hydrostatic "${asmeasured[@]}")
grad=(--set physics.boundary=mdbc --set physics.mdbc_clone=gradient "${asmeasured[@]}")
for dp in 0.028 0.019; do
  one --set "resolutions=[$dp]" --set physics.boundary=dbc --only-speed 4.493 -o "$runs/fridsma-dbc-dp$dp"
  one --set "resolutions=[$dp]" "${hydro[@]}" --only-speed 4.493 -o "$runs/fridsma-mdbc-hydrostatic-dp$dp"
  one --set "resolutions=[$dp]" "${grad[@]}" --only-speed 4.493 -o "$runs/fridsma-mdbc-gradient-dp$dp"
done
one --set "resolutions=[0.04]" "${grad[@]}" --only-speed 4.493 -o "$runs/fridsma-mdbc-gradient-dp0.04"
one --set "resolutions=[0.019]" "${grad[@]}" --only-speed 2.995 -o "$runs/fridsma-mdbc-gradient-dp0.019-V3"
one --set "resolutions=[0.019]" "${hydro[@]}" --only-speed 5.99 -o "$runs/fridsma-mdbc-hydrostatic-dp0.019-V6"
MPLBACKEND=Agg /usr/bin/python3 tools/plot_dp_study.py docs/img/fridsma-dp-study.png 4.493 \
  "DBC=$runs/fridsma-dbc-savitsky-start,$runs/fridsma-dbc-dp0.028,$runs/fridsma-dbc-dp0.019" \
  "mDBC hydrostatic clone=$runs/fridsma-mdbc-savitsky-start,$runs/fridsma-mdbc-hydrostatic-dp0.028,$runs/fridsma-mdbc-hydrostatic-dp0.019" \
  "mDBC gradient clone=$runs/fridsma-mdbc-gradient-dp0.04,$runs/fridsma-mdbc-gradient-dp0.028,$runs/fridsma-mdbc-gradient-dp0.019"
MPLBACKEND=Agg /usr/bin/python3 tools/plot_footprint.py docs/img/footprint-resistance.png \
  "DBC=$runs/fridsma-dbc-savitsky-start" "mDBC=$runs/fridsma-mdbc-savitsky-start"
