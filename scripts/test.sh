#!/usr/bin/env bash
# The test command: set up, build, and run every test (lit + GoogleTest) through CTest.
# SLC_FULL_TESTS=1 selects the long runs of the property tests.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh
# CTest lists the skipped tests after its summary; repeat the summary line last so
# the run ends with it.
status=0
ctest --preset default 2>&1 | tee build/ctest-last.log || status=$?
grep -E '^[0-9]+% tests passed' build/ctest-last.log | tail -1 || true
exit "$status"
