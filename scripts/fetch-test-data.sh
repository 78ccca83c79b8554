#!/usr/bin/env bash
# Downloads the paper authors' Snodin sample (the SynopSet paper's own data) from its public repository
# at a pinned commit into DIR/snodin-plane-37C, checks every file's sha256, and adds oxDNA's pair list and
# HB energies committed in tests/data/snodin-plane-37C. Then run the tests with SYNOPSET_TEST_DATA=DIR.
# Usage: scripts/fetch-test-data.sh [DIR]   (default: $SYNOPSET_TEST_DATA, else ../shared/data)
# Needs curl (or wget) and internet access; the oxDNA runs (oxdna-runs/) are not public: trimmed copies
# are committed in tests/data/oxdna-runs.
set -euo pipefail
repo_root=$(cd "$(dirname "$0")/.." && pwd)
target=${1:-${SYNOPSET_TEST_DATA:-../shared/data}}
[[ "$target" == /* ]] || target="$repo_root/$target"
dest="$target/snodin-plane-37C"

commit=eda3a746e91fe48eba8e2fefa1f60dc872fd863d
base="https://raw.githubusercontent.com/nanovis/SynopSet/$commit/dataSets"
# file  sha256  folder in nanovis/SynopSet (generated.top sits in the sibling folder: the same topology)
files=(
  "generated.top b5593994f9e967ee8155d04a0a3cbb958a88fe98db85c634668820254601f641 37C_disassemble_big_box_10Frame_AtFrame2000"
  "trajectory_sim_10Frame.dat 779c3f92376f88024212083643583e0b0592438f90d4b634306ebd31a04d7973 37C_disassemble_big_box_10Frame"
  "plane.finalShape 4d63f8b598850be39186239001529744f3c5944f6793ab57fb2eceea620ef410 37C_disassemble_big_box_10Frame"
  "plane.finalShape3D 29473dfb67547b91814a4ba664c4a3b041a0a61cfbbce1d218fbaac7c5124716 37C_disassemble_big_box_10Frame"
  "sim_10Frame.dance a32eb53bbfe5413c4ea46a2b158e686e90b773ab5f93fcb42996f02b5845e140 37C_disassemble_big_box_10Frame"
  "sim_10Frame.SynopBond 3b452580723ff8b4f3bfc37354396a914c4def7a934523801408e2fe8f9b5399 37C_disassemble_big_box_10Frame"
)
# Committed beside this script's repository (tests/data/snodin-plane-37C/README.md says where from).
local_files=(
  "hb_truth.txt fc9ee3fc347b255938ba48aaa2a08399c26439ccf9b117e9f7cd3f59cda299e7"
  "hb_energy_pairs.txt 0405aaf5f8ca81b6bf2601cda5afbcb018a018b45095697af2b25e3ba060b484"
)

download() {  # URL FILE
  if command -v curl >/dev/null; then
    curl -fsSL --retry 3 -o "$2" "$1"
  elif command -v wget >/dev/null; then
    wget -q -O "$2" "$1"
  else
    echo "fetch-test-data: need curl or wget" >&2
    return 1
  fi
}

check() {  # FILE SHA256
  local got
  got=$(sha256sum "$1" | cut -d' ' -f1)
  if [[ "$got" != "$2" ]]; then
    echo "fetch-test-data: $1: sha256 $got, expected $2" >&2
    return 1
  fi
}

mkdir -p "$dest"
tmp=$(mktemp -d "$dest/.fetch-XXXXXX")
trap 'rm -rf "$tmp"' EXIT
for entry in "${files[@]}"; do
  read -r name sum folder <<<"$entry"
  if [[ -f "$dest/$name" ]] && check "$dest/$name" "$sum" 2>/dev/null; then
    echo "fetch-test-data: $name present, checksum ok"
    continue
  fi
  echo "fetch-test-data: downloading $folder/$name @ ${commit:0:12}"
  download "$base/$folder/$name" "$tmp/$name"
  check "$tmp/$name" "$sum"
  mv "$tmp/$name" "$dest/$name"
done
for entry in "${local_files[@]}"; do
  read -r name sum <<<"$entry"
  check "$repo_root/tests/data/snodin-plane-37C/$name" "$sum"
  cp "$repo_root/tests/data/snodin-plane-37C/$name" "$dest/$name"
done
echo "fetch-test-data: $dest complete; run the tests with SYNOPSET_TEST_DATA=$target"
