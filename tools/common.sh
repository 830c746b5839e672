# Shared by tools/test and tools/demo: install, build LAMMPS (cached) and the project.
# Sourced, not run. Sets ROOT, BUILD and LAMMPS_ROOT.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${SPLITBOTTOM_BUILD_DIR:-$ROOT/build}

"$ROOT/tools/setup-deps.sh"
LAMMPS_ROOT=$("$ROOT/tools/build-lammps.sh" | tail -n 1)
export LAMMPS_ROOT

cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLAMMPS_ROOT="$LAMMPS_ROOT" \
  -DSPLITBOTTOM_UPSTREAM_CHECK="${SPLITBOTTOM_UPSTREAM_CHECK:-ON}" >/dev/null
cmake --build "$BUILD" -j "${JOBS:-$(nproc)}"
