#!/usr/bin/env bash
# The CPU speed measurements of docs/performance.md in one sitting: each DualSPHysics twin run by
# `froude run ... --end-time` (particle_steps_per_s from summary.json), on every instruction set
# this processor has and on 1 and 2 threads, REPEAT times each; prints the median and the range.
# Usage: bench/run_benchmarks.sh [REPEAT (default 3)]   (after a Release build in build/)
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=${1:-3}
froude=./build/apps/froude
[[ -x $froude ]] || { echo "bench: build first (cmake --preset release && cmake --build build)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
median() { /usr/bin/python3 -c 'import sys, statistics as s; v = sorted(float(x) for x in sys.argv[1:]); print(f"{s.median(v)/1e6:.2f} M  ({v[0]/1e6:.2f}-{v[-1]/1e6:.2f})")' "$@"; }
field() { /usr/bin/python3 -c 'import json, sys; print(json.load(open(sys.argv[1]))[sys.argv[2]])' "$1" "$2"; }
printf '%-28s %-8s %-7s %-24s %s\n' case isa threads particle-steps/s "bytes/particle, lanes in support"
for spec in "dambreak-2d-dsph 0.05" "dambreak-3d-dsph 0.02"; do
  read -r name end <<<"$spec"
  for isa in avx512 avx2 generic; do
    for threads in 2 1; do
      vals=()
      for ((k = 0; k < repeat; ++k)); do
        FROUDE_ISA=$isa $froude run "cases/bench/$name.yaml" --threads "$threads" --end-time "$end" -o "$out/run" >/dev/null 2>&1
        vals+=("$(field "$out/run/summary.json" particle_steps_per_s)")
      done
      ran=$(field "$out/run/summary.json" instruction_set)
      [[ $ran == "$isa" ]] || continue # this processor lacks it
      printf '%-28s %-8s %-7s %-24s %.1f, %.1f %%\n' "$name" "$isa" "$threads" "$(median "${vals[@]}")" \
        "$(field "$out/run/summary.json" bytes_per_particle)" "$(/usr/bin/python3 -c "print(100 * $(field "$out/run/summary.json" lane_use))")"
    done
  done
done
