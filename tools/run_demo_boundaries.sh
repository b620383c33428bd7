#!/usr/bin/env bash
# The demo hull (tows/demo.yaml, Fr 1.0) under mDBC (the tow's defaults) and under DBC, free and by
# the equilibrium search, at dp 0.03, 0.022 and 0.016 m (1.5, 2.0 and 2.75 particles in its 44 mm
# draft; 6.7, 9.1 and 12.5 across its 0.2 m beam), beside Savitsky (docs/validation.md, "The demo
# hull: DBC against mDBC"); prints the table and draws docs/img/demo-boundaries-dp.png.
#   tools/run_demo_boundaries.sh [RUNS_DIR]   (default runs/demo-boundaries; about 2 hours on 2 cores)
# A search reuses its free run's SPH hydrostatic test (the same case.yaml), so it runs after it; a
# finished folder is skipped, so the script can be stopped and run again.
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/demo-boundaries}
froude=${FROUDE:-./build/apps/froude}
dps=(0.03 0.022 0.016)
one() { local d=$1; shift; [ -f "$d/results.csv" ] || $froude tow tows/demo.yaml --no-plots -o "$d" "$@"; }
mkdir -p "$runs"
for dp in "${dps[@]}"; do
  for b in mdbc dbc; do one "$runs/$b-free-dp$dp" --set "resolutions=[$dp]" --set physics.boundary=$b; done
done
for b in mdbc dbc; do
  for dp in "${dps[@]}"; do
    eq="$runs/$b-equilibrium-dp$dp"
    mkdir -p "$eq/runs"
    [ -f "$eq/hull.stl" ] || cp "$runs/$b-free-dp$dp/hull.stl" "$eq/"
    [ -d "$eq/runs/hydrostatic-dp$dp" ] || cp -r "$runs/$b-free-dp$dp/runs/hydrostatic-dp$dp" "$eq/runs/"
    one "$eq" --set "resolutions=[$dp]" --set physics.boundary=$b --set hull.mode=equilibrium
  done
done
series() { local name=$1 s="" dp; shift; for dp in "$@"; do s+="${s:+,}$runs/$name-dp$dp"; done; echo "$s"; }
speed=$(/usr/bin/python3 -c "import csv,sys; print(next(csv.DictReader(open(sys.argv[1])))['speed_mps'])" "$runs/mdbc-free-dp${dps[0]}/results.csv")
MPLBACKEND=Agg /usr/bin/python3 tools/plot_dp_study.py docs/img/demo-boundaries-dp.png "$speed" \
  "mDBC, free=$(series mdbc-free "${dps[@]}")" "DBC, free=$(series dbc-free "${dps[@]}")" \
  "mDBC, equilibrium search=$(series mdbc-equilibrium "${dps[@]}")" \
  "DBC, equilibrium search=$(series dbc-equilibrium "${dps[@]}")"
