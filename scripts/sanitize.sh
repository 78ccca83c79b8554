#!/usr/bin/env bash
# The sanitizer run: builds the libraries, the server and the non-GL tests with AddressSanitizer and
# UndefinedBehaviorSanitizer (g++, -O1, any UB report is fatal) in build-asan/, runs those tests, then
# serves a copy of a real dataset with that build under the hostile-client smoke test
# (tests/load/hostile_smoke.py: seek storm from a slow reader, malformed messages, image storm,
# truncate/restore of the served trajectory). Non-zero when a test fails, a sanitizer reports, or the
# server dies. Run it before resolving an issue that touches the server, and quote its result.
# Usage: scripts/sanitize.sh [--build-dir DIR] [--skip-tests] [--seconds-per-phase S]
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build_dir="$repo/build-asan"
run_tests=1 seconds=15
while (($#)); do
  case "$1" in
    --build-dir) build_dir=$2; shift ;;
    --skip-tests) run_tests=0 ;;
    --seconds-per-phase) seconds=$2; shift ;;
    -h | --help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "sanitize: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done

flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
cmake -S "$repo" -B "$build_dir" -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-O1 -g" \
  -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" "${launcher[@]}" >/dev/null
# The tests without the label gl (they render nothing), and the server they and the smoke test run.
targets=(synopset test_trajectory test_analysis test_app test_protocol test_playback test_demo
  test_net test_renderer test_renderer_levels)
cmake --build "$build_dir" -j "${SYNOPSET_BUILD_JOBS:-2}" --target "${targets[@]}"

# Leaks are reported for the test programs; the server's exit path leaves Mesa's (llvmpipe) allocations.
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
status=0
if ((run_tests)); then
  echo "sanitize: running the non-GL tests under ASan+UBSan"
  # Tests of programs not built here (GL, web, deploy, fuzz, load) are left out by label and name.
  # Left out too: the test that runs the server out of file descriptors. UBSan's vptr check probes
  # memory through a pipe(2), so with no descriptor left it reports "invalid vptr" on sound objects.
  (cd "$build_dir" && ASAN_OPTIONS="detect_leaks=1:abort_on_error=0" \
    ctest --output-on-failure -j "${SYNOPSET_BUILD_JOBS:-2}" -LE 'gl|fuzz|load' \
    -E '^(web|deploy|fuzz|load)\.|_NOT_BUILT|^serve out of file descriptors') || status=1
fi

echo "sanitize: hostile-client smoke test against an ASan+UBSan server"
dataset="$repo/tests/data/oxdna-runs/duplex20-melt"
ASAN_OPTIONS="detect_leaks=0" python3 "$repo/tests/load/hostile_smoke.py" "$build_dir/synopset" "$dataset" \
  --seconds-per-phase "$seconds" || status=1
if ((status)); then echo "sanitize: FAILED" >&2; else echo "sanitize: passed"; fi
exit $status
