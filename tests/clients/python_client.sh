#!/usr/bin/env bash
# The Python client's tests: installs clients/python offline into a fresh venv (Debian's setuptools,
# pytest and pandas through --system-site-packages) and runs pytest against a real `synopset serve`.
# Usage: python_client.sh PYTHON SYNOPSET_BIN SOURCE_DIR WORK_DIR. Exits 77 (skipped) without venv or pytest.
set -euo pipefail
python=$1 bin=$2 src=$3 work=$4
if ! "$python" -c 'import venv, ensurepip' 2>/dev/null; then
  echo "SKIPPED: $python has no venv/ensurepip (apt-get install python3-venv)"
  exit 77
fi
if ! "$python" -c 'import pytest, setuptools' 2>/dev/null; then
  echo "SKIPPED: $python has no pytest or setuptools (apt-get install python3-pytest python3-setuptools)"
  exit 77
fi
rm -rf "$work"
"$python" -m venv --system-site-packages "$work/venv"
# From a copy: setuptools writes build/ and *.egg-info beside the sources, and tests write only to WORK_DIR.
mkdir -p "$work/src"
cp -r "$src/clients/python/pyproject.toml" "$src/clients/python/README.md" "$src/clients/python/synopset_client" "$work/src/"
"$work/venv/bin/pip" install --quiet --no-index --no-build-isolation "$work/src"
cd "$work"
export SYNOPSET_BIN=$bin
export SYNOPSET_DATASETS=$src/tests/data/oxdna-runs/duplex20-melt:$src/tests/data/oxdna-runs/duplex20-zstd-85C
exec "$work/venv/bin/python" -m pytest -q -p no:cacheprovider "$src/clients/python/tests"
