#!/usr/bin/env bash
# README command 1: install what is missing, build, and run SynopSet's main job on the bundled demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh --target synopset
# The bundled demo (768 nt, 2000 frames, seed 1) is generated once into the cache directory.
D="${XDG_CACHE_HOME:-$HOME/.cache}/synopset/demo"
if [[ ! -f "$D/dataset.json" ]]; then
  build/synopset demo "$D" --nucleotides 768 --frames 2000 --seed 1
fi
# Serve it (SPEC §5: `serve` with no dataset serves the bundled demo from the same place).
echo "serve-demo: open http://127.0.0.1:8080 (Ctrl-C stops the server)" >&2
exec build/synopset serve --host 127.0.0.1 --port 8080 "$@"
