#!/usr/bin/env bash
# README command 1: install what is missing, build, and run SynopSet's main job on the bundled demo.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
bash scripts/build.sh --target synopset
D=../shared/data/snodin-plane-37C
exec build/synopset info "$D/generated.top" "$D/trajectory_sim_10Frame.dat"
