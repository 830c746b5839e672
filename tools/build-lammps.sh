#!/usr/bin/env bash
# Fetch, verify and build the pinned LAMMPS into a cache outside the project's build tree.
#
# The build is keyed by version and options, so a second run (and CI on the same machine) reuses it.
# Prints the install prefix on the last line of stdout.
#
# Environment:
#   SPLITBOTTOM_CACHE   cache root (default: ${XDG_CACHE_HOME:-$HOME/.cache}/splitbottom)
#   LAMMPS_SOURCE       an existing LAMMPS 4Feb2025 source tree or orig tarball to use instead of downloading
#   LAMMPS_EXTRA_SRC    space-separated files dropped into src/GRANULAR before building: the check that
#                       the plugin's sub model compiles into LAMMPS itself (cached apart, by content)
#   JOBS                parallel build jobs (default: nproc)
set -euo pipefail

LAMMPS_VERSION=20250204
DEB_VERSION=20250204+dfsg.1-2
ORIG_TARBALL=lammps_20250204+dfsg.1.orig.tar.xz
ORIG_SHA256=3671165bd52fad36734e0a9136c5bc5ecb225e03988f8c89aa13366a8b53b1c7

# Packages: GRANULAR (the contact models), PLUGIN (run-time loading of ours). Nothing else is needed by
# the scenes: fix move, fix ave/chunk, compute chunk/atom, dump custom/local are in the core. No
# KSPACE, so no FFT library (see docs/design.md on why the analysis has none either).
CMAKE_OPTS=(
  -DCMAKE_BUILD_TYPE=Release
  -DBUILD_SHARED_LIBS=on
  -DBUILD_MPI=on
  -DBUILD_OMP=off
  -DLAMMPS_SIZES=smallbig
  -DPKG_GRANULAR=on
  -DPKG_PLUGIN=on
  -DWITH_JPEG=off -DWITH_PNG=off -DWITH_FFMPEG=off -DWITH_GZIP=on
)

cache=${SPLITBOTTOM_CACHE:-${XDG_CACHE_HOME:-$HOME/.cache}/splitbottom}
jobs=${JOBS:-$(nproc)}
extra=${LAMMPS_EXTRA_SRC:-}

key_input="$LAMMPS_VERSION rpath ${CMAKE_OPTS[*]} $(uname -m) $(c++ -dumpfullversion 2>/dev/null || true)"
tag=""
if [[ -n $extra ]]; then
  # shellcheck disable=SC2086
  key_input+=" extra:$(cat $extra | sha256sum | cut -c1-16)"
  tag="upstream-"
fi
key=$(printf '%s' "$key_input" | sha256sum | cut -c1-12)
prefix="$cache/lammps-$LAMMPS_VERSION-$tag$key"

if [[ -x $prefix/bin/lmp && -f $prefix/.complete ]]; then
  echo "LAMMPS $LAMMPS_VERSION cached at $prefix" >&2
  echo "$prefix"
  exit 0
fi

mkdir -p "$cache"
work=$(mktemp -d "$cache/build-XXXXXX")
trap 'rm -rf "$work"' EXIT

fetch_tarball() {
  local dest=$1
  local tarball="$cache/$ORIG_TARBALL"
  if [[ ! -f $tarball ]] || ! echo "$ORIG_SHA256  $tarball" | sha256sum -c --quiet - 2>/dev/null; then
    # A deb-src entry for trixie, derived from this machine's own Debian mirror.
    local uri
    uri=$(awk '/^URIs:/ {print $2; exit}' /etc/apt/sources.list.d/debian.sources 2>/dev/null || true)
    if [[ -z $uri ]]; then
      uri=$(awk '$1 == "deb" {print $2; exit}' /etc/apt/sources.list 2>/dev/null || true)
    fi
    [[ -n $uri ]] || { echo "error: no Debian mirror found in /etc/apt/sources.list{,.d}" >&2; exit 1; }
    local apt="$work/apt"
    mkdir -p "$apt/etc" "$apt/lists/partial" "$apt/dl"
    printf 'Types: deb-src\nURIs: %s\nSuites: trixie\nComponents: main\nSigned-By: /usr/share/keyrings/debian-archive-keyring.gpg\n' \
      "$uri" >"$apt/etc/trixie-src.sources"
    local aptopts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$apt/etc"
      -o "Dir::State::Lists=$apt/lists" -o APT::Sandbox::User=root)
    apt-get "${aptopts[@]}" update >&2
    # The .dsc may answer 404 while the tarballs arrive: trust the checksum below, not the exit code.
    (cd "$apt/dl" && apt-get "${aptopts[@]}" source --download-only "lammps=$DEB_VERSION" >&2) || true
    [[ -f $apt/dl/$ORIG_TARBALL ]] || { echo "error: could not download $ORIG_TARBALL" >&2; exit 1; }
    mv "$apt/dl/$ORIG_TARBALL" "$tarball.part"
    if ! echo "$ORIG_SHA256  $tarball.part" | sha256sum -c --quiet -; then
      rm -f "$tarball.part"
      echo "error: $ORIG_TARBALL does not match sha256 $ORIG_SHA256" >&2
      exit 1
    fi
    mv "$tarball.part" "$tarball"
  fi
  tar xJf "$tarball" -C "$dest"
}

src=""
if [[ -n ${LAMMPS_SOURCE:-} ]]; then
  if [[ -d $LAMMPS_SOURCE ]]; then
    src=$LAMMPS_SOURCE
  else
    tar xf "$LAMMPS_SOURCE" -C "$work"
    src=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'lammps*' | head -n1)
  fi
else
  fetch_tarball "$work"
  src=$(find "$work" -mindepth 1 -maxdepth 1 -type d -name 'lammps*' | head -n1)
fi
[[ -f $src/src/version.h ]] || { echo "error: $src is not a LAMMPS source tree" >&2; exit 1; }
grep -q '4 Feb 2025' "$src/src/version.h" ||
  { echo "error: $src is not LAMMPS 4Feb2025 ($(grep LAMMPS_VERSION "$src/src/version.h"))" >&2; exit 1; }

if [[ -n $extra ]]; then
  # Upstream-contribution check: our files become part of LAMMPS's GRANULAR package.
  [[ $src == "$work"* ]] || { cp -a "$src" "$work/src-copy"; src="$work/src-copy"; }
  # shellcheck disable=SC2086
  cp $extra "$src/src/GRANULAR/"
fi

echo "building LAMMPS $LAMMPS_VERSION into $prefix ($jobs jobs)" >&2
rm -rf "$prefix"
# an upstream build made from older versions of the dropped-in files is of no further use
[[ -z $tag ]] || rm -rf "$cache/lammps-$LAMMPS_VERSION-$tag"*
# rpath: the installed lmp finds its liblammps.so without LD_LIBRARY_PATH
cmake -S "$src/cmake" -B "$work/build" -G Ninja "${CMAKE_OPTS[@]}" -DCMAKE_INSTALL_PREFIX="$prefix" \
  -DCMAKE_INSTALL_RPATH="$prefix/lib" >&2
cmake --build "$work/build" -j "$jobs" >&2
cmake --install "$work/build" >&2
# The plugin compiles against the source headers (src/ and src/GRANULAR/), which install does not copy.
mkdir -p "$prefix/share/lammps-src/src"
cp "$src"/src/*.h "$prefix/share/lammps-src/src/"
cp -a "$src/src/GRANULAR" "$src/src/PLUGIN" "$src/src/fmt" "$prefix/share/lammps-src/src/"
find "$prefix/share/lammps-src/src" -type f ! -name '*.h' -delete
touch "$prefix/.complete"
echo "$prefix"
