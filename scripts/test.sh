#!/usr/bin/env bash
# README command 2: install what is missing, build everything, run every test. Non-zero on any failure.
# Tests whose external data is absent (SYNOPSET_TEST_DATA, see README) are skipped and listed with why.
set -euo pipefail
cd "$(dirname "$0")/.."
SYNOPSET_TEST_DEPS=1 bash scripts/setup.sh
bash scripts/build.sh
status=0
(cd build && ctest --no-tests=error --output-on-failure -j 2) || status=1
bash scripts/skipped-tests.sh build
exit $status
