#!/usr/bin/env bash
# Runs shellcheck on every shell script of the repository: *.sh, *.sbatch and files with a sh/bash shebang
# (scripts/, deploy/, .ci/run, tests/). Fails when shellcheck is missing or reports anything.
set -euo pipefail
repo=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$repo"
command -v shellcheck >/dev/null || { echo "shellcheck is not installed (scripts/setup.sh test packages)" >&2; exit 1; }
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -co --exclude-standard)
else
  mapfile -t files < <(find . -type f -not -path './build*' -not -path '*/node_modules/*' -printf '%P\n')
fi
scripts=()
for f in "${files[@]}"; do
  [[ -f "$f" ]] || continue
  case "$f" in
    build*/* | */node_modules/*) continue ;;
    *.sh | *.sbatch) scripts+=("$f") ;;
    *) head -c 64 "$f" 2>/dev/null | head -n 1 | grep -Eq '^#!.*\b(ba)?sh\b' && scripts+=("$f") ;;
  esac
done
((${#scripts[@]} > 0)) || { echo "no shell scripts found in $repo" >&2; exit 1; }
echo "shellcheck: ${#scripts[@]} scripts: ${scripts[*]}"
shellcheck -x "${scripts[@]}"
