#!/usr/bin/env bash
# Installs the Debian packages the project builds and runs with, if any are missing.
set -euo pipefail

PACKAGES=(
  build-essential cmake ninja-build pkg-config git xz-utils dpkg-dev ca-certificates
  openmpi-bin libopenmpi-dev libhdf5-dev
  libgtest-dev libgmock-dev
  libgsl-dev libcli11-dev libfmt-dev nlohmann-json3-dev
  gnuplot-nox clang-format python3
)

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "installing: ${missing[*]}" >&2
SUDO=""
[[ $(id -u) -eq 0 ]] || SUDO="sudo"
$SUDO apt-get update -q >&2
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}" >&2
