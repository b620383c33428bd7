#!/usr/bin/env bash
# froude quick start, step 2: build (if needed) and run the whole test suite with ctest.
#   ./run-tests.sh              unit, integration and the coarse validation tests
#   ./run-tests.sh -L unit      only the fast unit tests (any ctest options pass through)
#   ./run-tests.sh --sanitize   AddressSanitizer + UBSan build (build-sanitize/), short test set
# CI (.ci/run) runs the first and the last.
set -euo pipefail
cd "$(dirname "$0")"
if [ "${1:-}" = "--sanitize" ]; then
  shift
  cmake --preset sanitize > /dev/null
  cmake --build --preset sanitize
  # halt_on_error: the first report fails the test; the leak check covers the forked CLI runs too.
  export ASAN_OPTIONS="halt_on_error=1:detect_leaks=1" UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
  # The tiny tow's full chain takes 3 minutes alone under the sanitizers (it runs on both cores),
  # its equilibrium search as long, the held body moved in settled water 2.6 minutes, the SIGKILL
  # and SIGTERM runs 36 s each (their checkpoints are written and read as in the stop-and-resume
  # run here), a refined run resumed (six runs: about 3 minutes here) and the refined tank's levels
  # built (20 s; the refined CLI run builds levels here), a body leaving its box and a following box
  # held at its limit (50 s; the box's motion and its limit are unit tests here), the interaction
  # loops' run-to-run reproducibility (30 s; the instruction-set comparison runs the same loops here),
  # the open-boundary run resumed (45 s; the dam break's stop and resume reads and writes the same
  # checkpoints here) and the 3-D current across periodic seams (32 s; the 2-D one runs here): they
  # run in the release suite; the tow's other CLI tests and the continued flow's other cases run here.
  ctest --test-dir build-sanitize --output-on-failure -j2 --timeout 1500 -L "unit|integration" \
        -E "TowChain.TinyTowRunsReportsAndResumes|TowChain.EquilibriumSearchRunsHeldCaptiveRuns|LongRuns.SigkillMidRunThenResumeMatches|LongRuns.SigtermCheckpointsAndExitsThree|ContinuedFlow.HeldBodyMovedInSettledWaterCarriesItsNewBuoyancy|RefinementCli.ResumeGoesOnBitForBit|TankLayout.RefinedTankHoldsTheHullOnItsFineLevel|RefinementCli.BodyLeavingItsBoxStopsTheRun|RefinementCli.FollowingBoxStopsAtItsLimit|InteractionPaths.RunsAreBitwiseReproducible|LongRuns.OpenBoundaryRunResumesIdentically|Dims/PeriodicBlock.UniformCurrentCrossesTheSeams/3" "$@"
  exit
fi
preset="${FROUDE_PRESET:-release}" # .ci/run sets ci: warnings as errors
cmake --preset "$preset" > /dev/null
cmake --build --preset "$preset"
ctest --test-dir build --output-on-failure -j2 --timeout 1500 "$@"
