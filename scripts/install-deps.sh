#!/usr/bin/env bash
# Installs the Debian 12 packages the project builds and tests with (run as root).
# Calls apt-get only for what is missing, so a second run costs nothing.
set -euo pipefail
packages=(
  build-essential cmake git pkg-config python3 clang-format
  libboost-dev libboost-program-options-dev
  libsundials-dev libsuitesparse-dev
  nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libboost-mpi-dev openmpi-bin python3-matplotlib python3-pil python3-pandas
  chromium
  python3-openturns
  clang libclang-rt-14-dev
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "installing: ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi
