#!/usr/bin/env bash
# Installs every Debian package the project needs (Debian 12). Run as root, or
# as a user with sudo. A no-op when everything is already installed.
set -euo pipefail
packages=(
  cmake ninja-build g++ gfortran pkg-config
  liblapack-dev libopenblas-dev libeigen3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev liblbfgspp-dev
  clang libclang-rt-14-dev
  pybind11-dev python3-dev python3-numpy
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
