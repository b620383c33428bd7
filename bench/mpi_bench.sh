#!/usr/bin/env bash
# The partitioned runs' measurement in one sitting (docs/performance.md "Many ranks"): the 3-D DualSPHysics twin (and the 2-D one) on 1 rank x 2
# threads against 2 ranks x 1 thread (and 3 ranks x 1 thread, oversubscribed on a 2-core machine),
# interleaved, REPEAT times each; prints the median particle-steps/s and the halo figures (ghosts,
# bytes and messages sent per step, communication share) from `froude bench --json`.
# Usage: bench/mpi_bench.sh [REPEAT (default 3)] [STEPS (default 200)]   (after a Release build)
set -euo pipefail
cd "$(dirname "$0")/.."
repeat=${1:-3}
steps=${2:-200}
froude=./build/apps/froude
[[ -x $froude ]] || { echo "bench: build first (cmake --preset release && cmake --build build)" >&2; exit 2; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpi=(mpirun --oversubscribe --allow-run-as-root --bind-to none)
run() { # ranks threads case json
  if [[ $1 == 1 ]]; then $froude bench "$3" --steps "$steps" --threads "$2" --json "$4" >/dev/null
  else "${mpi[@]}" -np "$1" $froude bench "$3" --steps "$steps" --threads "$2" --json "$4" >/dev/null; fi
}
for name in dambreak-3d-dsph dambreak-2d-dsph; do
  for ((k = 0; k < repeat; ++k)); do
    for cfg in "1 2" "2 1" "3 1"; do
      read -r ranks threads <<<"$cfg"
      run "$ranks" "$threads" "cases/bench/$name.yaml" "$out/$name-$ranks-$threads-$k.json"
    done
  done
done
/usr/bin/python3 - "$out" "$repeat" "$steps" <<'PY'
import json, statistics, sys
out, repeat, steps = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
print(f"{'case':18} {'ranks x threads':15} {'particle-steps/s (median, range)':34} {'ghosts/owned':12} {'MB/step':8} {'msgs/step':9} comm share")
for name in ["dambreak-3d-dsph", "dambreak-2d-dsph"]:
    for ranks, threads in [(1, 2), (2, 1), (3, 1)]:
        runs = [json.load(open(f"{out}/{name}-{ranks}-{threads}-{k}.json")) for k in range(repeat)]
        v = sorted(r["particle_steps_per_s"] for r in runs)
        r = runs[0]
        if ranks > 1:
            ghosts, owned = sum(r["rank_ghost_particles"]), sum(r["rank_owned_particles"])
            mb = sum(r["rank_bytes_sent"]) / steps / 1e6
            msgs = sum(r["rank_messages_sent"]) / steps
            comm = statistics.median(max(x["rank_communication_s"]) / x["step_loop_s"] for x in runs)
            halo = f"{ghosts / owned * 100:5.1f} %      {mb:8.3f} {msgs:9.1f} {comm * 100:5.1f} %"
        else:
            halo = "-"
        print(f"{name:18} {ranks} x {threads:<11} {statistics.median(v) / 1e6:6.3f} M ({v[0] / 1e6:.3f}-{v[-1] / 1e6:.3f}){'':13} {halo}")
PY
