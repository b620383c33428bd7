#!/usr/bin/env bash
# froude quick start, step 2: build (if needed) and run the whole test suite with ctest.
#   ./run-tests.sh              unit tests and the coarse validations (what CI runs)
#   ./run-tests.sh -L unit      only the fast unit tests
set -euo pipefail
cd "$(dirname "$0")"
cmake --preset release > /dev/null
cmake --build --preset release
ctest --test-dir build --output-on-failure -j2 --timeout 1500 "$@"
