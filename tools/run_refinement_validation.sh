#!/usr/bin/env bash
# Variable resolution (docs/validation.md "Refinement levels"): the 2-D dam break, channel and wedge
# drop of tests/data/refinement/ refined, uniform at the coarse dp and uniform at the fine dp (and
# the wedge's half tank refined, and a smaller box following the wedge down), their gauges and the wedge's velocity in docs/img/refinement.png, then each run's particle-steps and wall time from its summary.json
# (one sitting: the runs follow one another).
#   tools/run_refinement_validation.sh [RUNS_DIR]   (default runs/refinement; about 45 s on 2 cores)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-runs/refinement}
froude=${FROUDE:-./build/apps/froude}
mkdir -p "$runs"
for c in dambreak channel wedge; do
  src=tests/data/refinement/$c-2d.yaml
  [ $c = wedge ] && src=tests/data/refinement/wedge-drop-2d.yaml
  dp=$(sed -n 's/^dp: //p' "$src")
  fine=$(/usr/bin/python3 -c "print($dp / 2)")
  # The uniform cases: the same file without its refinement key (mesh paths made absolute).
  /usr/bin/python3 - "$src" "$runs/$c-uniform.yaml" <<'PY'
import os, sys
folder = os.path.dirname(os.path.abspath(sys.argv[1]))
lines = open(sys.argv[1]).read().split("\n")
lines = [l.replace("mesh: ", "mesh: " + folder + "/") if l.strip().startswith("mesh: ") else l for l in lines]
out, skip = [], False
for l in lines:
    if l.startswith("refinement:"):
        skip = True
        continue
    if skip and l.startswith("  "):
        continue
    skip = False
    out.append(l)
open(sys.argv[2], "w").write("\n".join(out))
PY
  $froude run "$src" -o "$runs/$c-refined" --set output_interval=0 > "$runs/$c-refined.log" 2>&1
  $froude run "$runs/$c-uniform.yaml" -o "$runs/$c-coarse" --set output_interval=0 > "$runs/$c-coarse.log" 2>&1
  $froude run "$runs/$c-uniform.yaml" -o "$runs/$c-fine" --set output_interval=0 --set dp=$fine > "$runs/$c-fine.log" 2>&1
done
$froude run tests/data/refinement/wedge-drop-half-2d.yaml -o "$runs/wedge-half" > "$runs/wedge-half.log" 2>&1
$froude run tests/data/refinement/wedge-drop-following-2d.yaml -o "$runs/wedge-following" > "$runs/wedge-following.log" 2>&1
MPLBACKEND=Agg /usr/bin/python3 tools/plot_refinement.py "$runs" docs/img
for r in dambreak-refined dambreak-coarse dambreak-fine channel-refined channel-coarse channel-fine wedge-refined \
         wedge-half wedge-following wedge-coarse wedge-fine; do
  /usr/bin/python3 -c "
import json, sys
s = json.load(open('$runs/$r/summary.json'))
ps = s.get('particle_steps', s['particles'] * s['steps'])
print(f'$r: {s[\"particles\"]:.0f} particles, {ps:.4g} particle-steps, step loop {s[\"step_loop_s\"]:.1f} s')"
done
