#!/usr/bin/env bash
# Runs examples/cohesive-column twice in a temporary folder, without adhesion and with kc = 500
# N/m, and checks that the column collapses without adhesion and stands with it.
#   cohesive-column.sh <examples/cohesive-column>   LMP and LAMMPS_PLUGIN_PATH from the environment
set -euo pipefail
: "${LMP:?LMP: the lmp executable}" "${LAMMPS_PLUGIN_PATH:?LAMMPS_PLUGIN_PATH: the plugin folder}"
src=$(cd "$1" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/cohesive-column.XXXXXX")
trap 'echo "cohesive-column: output kept in $work" >&2' ERR
cd "$work"

# the COLUMN line of a run: kc <kc> height_before <m> height_after <m> com_before <m> com_after <m>
column() {
  "$LMP" -in "$src/in.column" -var kc "$1" -log "log.kc$1" >"screen.kc$1" 2>&1 ||
    { tail -20 "screen.kc$1" >&2; exit 1; }
  grep -h '^COLUMN' "log.kc$1" || { echo "cohesive-column: no COLUMN line, kc $1" >&2; exit 1; }
}
dry=$(column 0)
wet=$(column 500)
echo "$dry"
echo "$wet"

# the heights by name; each must be a positive number
field() { awk -v k="$2" '{ for (i = 1; i < NF; i++) if ($i == k) v = $(i + 1) }
  END { if (v !~ /^[0-9.]+e[-+][0-9]+$/ || v + 0 <= 0) exit 1; print v }' <<<"$1" ||
  { echo "cohesive-column: no $2 in: $1" >&2; exit 1; }; }
h0b=$(field "$dry" height_before)
h0a=$(field "$dry" height_after)
h1b=$(field "$wet" height_before)
h1a=$(field "$wet" height_after)
awk -v h0b="$h0b" -v h0a="$h0a" -v h1b="$h1b" -v h1a="$h1a" 'BEGIN {
  h0b += 0; h0a += 0; h1b += 0; h1a += 0
  if (h1a < 0.9 * h1b) { printf "FAIL: with kc 500 the column sank from %g to %g m\n", h1b, h1a; exit 1 }
  if (h0a > 0.5 * h0b) { printf "FAIL: without adhesion the column stood, %g to %g m\n", h0b, h0a; exit 1 }
  if (h1a < 2 * h0a) { printf "FAIL: height with kc 500 %g m, without %g m\n", h1a, h0a; exit 1 }
  printf "kc 500 keeps %.0f %% of the height, kc 0 %.0f %%; %.1f times taller\n",
    100 * h1a / h1b, 100 * h0a / h0b, h1a / h0a
}'
trap - ERR
rm -rf "$work"
