#!/usr/bin/env bash
# README command 2: install what is missing, build everything, run every test. Non-zero on any failure.
set -euo pipefail
cd "$(dirname "$0")/.."
SYNOPSET_TEST_DEPS=1 bash scripts/setup.sh
bash scripts/build.sh
status=0
(cd build && ctest --no-tests=error --output-on-failure -j 2) || status=1
exit $status
