#!/usr/bin/env bash
# Builds the libFuzzer harnesses (tests/fuzz/) with clang, -fsanitize=fuzzer,address,undefined, in a
# build directory of their own, and runs each on its corpus for SECONDS (default 60).
# Usage: scripts/fuzz.sh [SECONDS] [--build-dir DIR] [--build-only | --no-build] [--harness NAME]...
#   NAME: topology frame layout design client_message server_message http_target (default: all)
# Seeds live in tests/fuzz/corpus/NAME (committed, small); inputs the fuzzer adds go to DIR/corpus/NAME.
# A crash is saved under DIR/artifacts/NAME/ and the run fails; commit the input to
# tests/fuzz/corpus/NAME/ as a regression input once it is fixed (every run replays the corpus first).
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
seconds=60
build_dir="$repo/build-fuzz"
build=1 run=1
harnesses=()
all=(topology frame layout design client_message server_message http_target)
while (($#)); do
  case "$1" in
    --build-dir) build_dir=$2; shift ;;
    --build-only) run=0 ;;
    --no-build) build=0 ;;
    --harness) harnesses+=("$2"); shift ;;
    -h | --help) sed -n '2,8p' "$0"; exit 0 ;;
    *) seconds=$1 ;;
  esac
  shift
done
((${#harnesses[@]})) || harnesses=("${all[@]}")

if ((build)); then
  cxx=$(command -v clang++-14 || command -v clang++ || true)
  if [[ -z "$cxx" ]]; then
    echo "fuzz: clang++ not found (SYNOPSET_TEST_DEPS=1 scripts/setup.sh installs clang-14)" >&2
    exit 1
  fi
  launcher=()
  if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi
  cmake -S "$repo/tests/fuzz/standalone" -B "$build_dir" -DCMAKE_CXX_COMPILER="$cxx" "${launcher[@]}" >/dev/null
  targets=()
  for h in "${harnesses[@]}"; do targets+=("fuzz_$h"); done
  cmake --build "$build_dir" -j "${SYNOPSET_BUILD_JOBS:-2}" --target "${targets[@]}"
fi
((run)) || exit 0

status=0
for h in "${harnesses[@]}"; do
  bin="$build_dir/fuzz_$h"
  seeds="$repo/tests/fuzz/corpus/$h"
  [[ -x "$bin" ]] || { echo "fuzz: $bin not built (run without --no-build)" >&2; exit 1; }
  [[ -d "$seeds" ]] || { echo "fuzz: no corpus $seeds" >&2; exit 1; }
  work="$build_dir/corpus/$h" artifacts="$build_dir/artifacts/$h"
  mkdir -p "$work" "$artifacts"
  echo "fuzz: $h for ${seconds} s (seeds: $(find "$seeds" -type f | wc -l))"
  log="$build_dir/fuzz_$h.log"
  # The first directory receives new inputs; the committed seeds are only read.
  if "$bin" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
    -artifact_prefix="$artifacts/" "$work" "$seeds" >"$log" 2>&1; then
    grep -E '^stat::number_of_executed_units|^Done' "$log" | tr '\n' ' ' || true
    echo
  else
    status=1
    echo "fuzz: $h FAILED; the end of $log:" >&2
    tail -n 60 "$log" >&2
    echo "fuzz: inputs in $artifacts:" >&2
    ls -l "$artifacts" >&2
  fi
done
exit $status
