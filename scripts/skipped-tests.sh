#!/usr/bin/env bash
# Lists the tests the last ctest run in BUILD_DIR skipped, each with the reason it printed
# ("SKIPPED: ..."), from BUILD_DIR/Testing/Temporary/LastTest.log. Prints nothing when none was skipped.
# Usage: scripts/skipped-tests.sh [BUILD_DIR]
set -euo pipefail
log="${1:-build}/Testing/Temporary/LastTest.log"
[[ -f "$log" ]] || exit 0
list=$(awk '
  /^[0-9]+\/[0-9]+ Test: / { name = $0; sub(/^[0-9]+\/[0-9]+ Test: /, "", name); reason = ""; next }
  /^SKIPPED: / && reason == "" { reason = substr($0, 10) }
  # CTest logs a test skipped by SKIP_RETURN_CODE as "Test Passed."; a failed one keeps failing.
  /^Test Passed\./ { if (reason != "") skipped[name] = reason }
  END { for (t in skipped) printf "  %s: %s\n", t, skipped[t] }' "$log" | sort)
[[ -n "$list" ]] || exit 0
echo "$(wc -l <<<"$list") tests skipped (their data is absent; see README.md, Tests):"
echo "$list"
