#!/usr/bin/env bash
# The towing-tank validation of docs/validation.md ("Towing tank"), at the resolutions this 2-core
# machine affords: the Fridsma and GPPH hulls against Savitsky at three speeds over two dp, the C1
# hull at Fr 0.618 and 1.443 at a coarse dp (2.5 s, averaged over 1-2.5 s); 3 s of flow averaged over
# 1-3 s for the others. Each tow resumes if
# stopped; `--plan` in place of a name prints the costs only.
#   tools/run_tow_validation.sh [fridsma|gpph|c1|all] [--plan]
set -euo pipefail
cd "$(dirname "$0")/.."
FROUDE=./build/apps/froude
which="${1:-all}"
shift || true
# (Measured under DBC, the tow's default before it became mDBC: named here.)
common=(--set physics.boundary=dbc --set time.end=3.0 --set time.average_from=1.0 --set time.output_interval=0.5 "$@")
if [ "$which" = fridsma ] || [ "$which" = all ]; then
  $FROUDE tow tows/fridsma.yaml -o out/validation/fridsma --set "resolutions=[0.04,0.03]" "${common[@]}"
fi
if [ "$which" = gpph ] || [ "$which" = all ]; then
  $FROUDE tow tows/gpph.yaml -o out/validation/gpph --set "resolutions=[0.09,0.06]" \
    --set "speeds=[5.56,8.89,12.24]" "${common[@]}"
fi
if [ "$which" = c1 ] || [ "$which" = all ]; then
  $FROUDE tow tows/c1.yaml -o out/validation/c1 --set "resolutions=[0.05]" --set "speeds=[3.0,7.0]" "${common[@]}" \
    --set time.end=2.5
fi
