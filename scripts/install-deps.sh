#!/usr/bin/env bash
# Installs every Debian 12 package the project needs, if any is missing. Run as root.
set -euo pipefail

PACKAGES=(
  cmake g++ make pkg-config
  libeigen3-dev libyaml-cpp-dev libode-dev libosmesa6-dev libcli11-dev libstb-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  ffmpeg gnuplot-nox
  python3-dev python3-pybind11 python3-numpy python3-pytest python3-yaml
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
if [ "$(id -u)" -ne 0 ]; then
  echo "install-deps: missing packages: ${missing[*]}; run as root (or install them with apt-get)" >&2
  exit 1
fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" > /dev/null
