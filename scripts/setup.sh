#!/usr/bin/env bash
# Installs the Debian 12 packages SynopSet needs to build, test and serve.
# Idempotent: packages already present are skipped quickly. Run as root (or with sudo available).
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libboost-dev nlohmann-json3-dev libspdlog-dev libcli11-dev libfast-float-dev
  libegl-dev libopengl-dev libegl-mesa0 libgl1-mesa-dri libglm-dev libturbojpeg0-dev libpng-dev libzstd-dev
  libavcodec-dev libavformat-dev libswscale-dev libavutil-dev libfreetype-dev fonts-dejavu-core
  catch2
)
if [[ "${SYNOPSET_TEST_DEPS:-0}" == 1 ]]; then
  # clang-14 and libclang-rt-14-dev: the libFuzzer harnesses (tests/fuzz, scripts/fuzz.sh).
  packages+=(chromium shellcheck systemd python3-yaml curl iproute2 clang-14 libclang-rt-14-dev)
  # The Python client's tests (clients/python): installed offline into a venv that sees these.
  packages+=(python3-venv python3-setuptools python3-pytest python3-pandas)
  # Node.js may come from outside Debian (with its own npm); only install Debian's when none is there.
  command -v node >/dev/null || packages+=(nodejs)
  command -v npm >/dev/null || packages+=(npm)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]} == 0)); then
  exit 0
fi
echo "setup: installing ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) != 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
