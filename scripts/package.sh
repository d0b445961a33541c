#!/usr/bin/env bash
# The Debian package: configures build/ for an install under /usr (the Python module in
# Debian's /usr/lib/python3/dist-packages), builds the program and the module, and runs
# CPack (cmake/package.cmake). Writes build/package/hydroride_<version>_amd64.deb and
# prints its name and contents' summary. The build is the portable one (kernel paths
# chosen at run time): a build with HYDRORIDE_NATIVE=ON is refused, its package would
# only run on CPUs like this one.
# Usage: scripts/package.sh     then: sudo dpkg -i build/package/hydroride_*_amd64.deb
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
  -DHYDRORIDE_PYTHON_INSTALL_DIR=lib/python3/dist-packages >/dev/null
if grep -q '^HYDRORIDE_NATIVE:BOOL=ON' build/CMakeCache.txt; then
  echo "package: build/ is configured with HYDRORIDE_NATIVE=ON (this CPU only); reconfigure it with -DHYDRORIDE_NATIVE=OFF" >&2
  exit 2
fi
targets=(hydroride)
grep -q '^pybind11_DIR:PATH=/' build/CMakeCache.txt && targets+=(hydroride_python)
cmake --build build --parallel "$(nproc)" --target "${targets[@]}"
(cd build && cpack -G DEB -B package >/dev/null)
deb=$(ls -t build/package/hydroride_*_amd64.deb | head -1)
echo "package: $deb"
dpkg-deb --field "$deb" Package Version Architecture Depends
