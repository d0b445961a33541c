#!/usr/bin/env bash
# Installs every Debian package hydroride needs to build, test, run and plot.
# Idempotent and quiet when everything is already there.
# Usage: scripts/setup.sh [--mpi]   (--mpi: also Open MPI, for the HYDRORIDE_MPI build)
set -euo pipefail

packages=(cmake g++ make dpkg-dev qemu-user libeigen3-dev libnlopt-cxx-dev libceres-dev catch2 libcli11-dev
          libtomlplusplus-dev nlohmann-json3-dev libpagmo-dev python3-matplotlib python3-numpy
          libboost-dev pybind11-dev python3-dev python3-scipy libopenturns-dev mkdocs)
[ "${1:-}" = "--mpi" ] && packages+=(libopenmpi-dev openmpi-bin)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
echo "setup: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
