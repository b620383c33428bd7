#!/usr/bin/env bash
# The 2-D planing plate against the linear planing theory (docs/validation.md "The 2-D planing
# plate"): DBC and mDBC at 2, 3 and 5 particles in the trailing edge's draft (10 deg), the stand-off
# against the stream speed (2 particles, U / sqrt(g l) 0.8 to 1.25), still water at 2 and 3, 4 deg at 2 particles, and
# the tow's mDBC settings at 2 and 3 (10 deg) and 2 (4 deg), and DBC and the tow's mDBC at 8 (10 deg,
# about an hour each); the table
# (RUNS_DIR/results.csv, results.md) and the plots.
#   tools/run_planing_plate.sh [RUNS_DIR]   (default runs/planing-plate; about 4 hours on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/planing-plate}
froude=${FROUDE:-./build/apps/froude}
py=/usr/bin/python3
one() { # trim, particles in the draft, boundary, slip, Froude number ["--still" | "--tow-defaults [--dry-velocity wall]"]
  local flag=${6:-}
  local tag=${flag//--/}
  local d="$runs/t$1-n$2-$3-$4-F$5${flag:+-${tag// /-}}"
  [ -f "$d/summary.json" ] && return
  $py tools/planing_plate.py case "$d" --trim-deg "$1" --per-draft "$2" --boundary "$3" --slip "$4" --froude "$5" $flag
  $froude run "$d/case.yaml" -o "$d" > "$d/stdout" 2>&1
}
for n in 2 3; do for m in "dbc free_slip" "mdbc free_slip" "mdbc no_slip"; do one 10 $n $m 1; done; done
for F in 0.8 1.25; do for m in "dbc free_slip" "mdbc free_slip"; do one 10 2 $m $F; done; done
for n in 2 3; do for m in "dbc free_slip" "mdbc free_slip"; do one 10 $n $m 1 --still; done; done
for m in "dbc free_slip" "mdbc free_slip"; do one 10 5 $m 1; one 4 2 $m 1; done
# the tow's mDBC settings (free slip, gradient clone, no tension at the boundaries, dry particles
# moving with the water), and the same with the dry particles at the wall's velocity (the form
# before 2026-12-24) in free and no slip
for n in 2 3; do
  one 10 $n mdbc free_slip 1 --tow-defaults
  one 10 $n mdbc free_slip 1 "--tow-defaults --dry-velocity wall"
  one 10 $n mdbc no_slip 1 "--tow-defaults --dry-velocity wall"
done
one 4 2 mdbc free_slip 1 --tow-defaults
# eight particles in the draft (the seed's rule), 10 deg
one 10 8 mdbc free_slip 1 --tow-defaults
one 10 8 dbc free_slip 1
$py tools/planing_plate.py analyse "$runs"/t*/ > "$runs/results.csv"
$py tools/planing_plate.py table "$runs/results.csv" > "$runs/results.md"
MPLBACKEND=Agg $py tools/planing_plate.py plot "$runs/results.csv" docs/img \
  --profiles "$runs"/t10-n[35]-{dbc,mdbc}-free_slip-F1
MPLBACKEND=Agg $py tools/planing_plate.py plot "$runs/results.csv" docs/img --profiles-file planing-plate-pressure-n8.png \
  --profiles "$runs"/t10-n8-dbc-free_slip-F1 "$runs"/t10-n8-mdbc-free_slip-F1-tow-defaults
