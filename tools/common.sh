# Shared by tools/test and tools/demo: install, build LAMMPS (cached) and the project.
# Sourced, not run. Sets ROOT, BUILD and LAMMPS_ROOT.
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
BUILD=${SPLITBOTTOM_BUILD_DIR:-$ROOT/build}

"$ROOT/tools/setup-deps.sh"
LAMMPS_ROOT=$("$ROOT/tools/build-lammps.sh" | tail -n 1)
export LAMMPS_ROOT

# SPLITBOTTOM_UPSTREAM_CHECK=ON (tools/test) also builds a LAMMPS with luding built in (cached)
cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DLAMMPS_ROOT="$LAMMPS_ROOT" \
  ${SPLITBOTTOM_UPSTREAM_CHECK:+-DSPLITBOTTOM_UPSTREAM_CHECK=$SPLITBOTTOM_UPSTREAM_CHECK} >/dev/null
# BUILD_TARGETS (set by the caller) limits the build to what it needs
# shellcheck disable=SC2086
cmake --build "$BUILD" -j "${JOBS:-$(nproc)}" ${BUILD_TARGETS:+--target $BUILD_TARGETS}
