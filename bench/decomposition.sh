#!/usr/bin/env bash
# How evenly a decomposition shares the ring's grains out: for each rank count, LAMMPS's
# `balance` on the scene's packing (after read_restart, no run), the brick grid (shift xy) and
# slabs (P x 1 x 1, shift x); the largest over the mean atoms per rank before and after.
# Oversubscribed on a small machine: only the counts matter, not the time.
#
#   bench/decomposition.sh --packing FILE [--ranks "4 16 64"] [--report FILE]
# Default report: bench/results/decomposition.txt.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/toolchain.sh"
need_lmp
packing='' ranks="4 16 64" report=$root/bench/results/decomposition.txt
while [[ $# -gt 0 ]]; do
  case $1 in
    --packing) packing=$(realpath "$2"); shift 2 ;; --ranks) ranks=$2; shift 2 ;;
    --report) report=$2; shift 2 ;;
    *) echo "decomposition: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ -f $packing ]] || { echo "decomposition: give --packing FILE (a run-scene packing)" >&2; exit 2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
{
  echo "# bench/decomposition.sh --packing $(basename "$packing") --ranks \"$ranks\""
  for n in $ranks; do
    for d in "grid|* * 1|xy" "slabs|* 1 1|x"; do
      IFS='|' read -r name grid cuts <<<"$d"
      printf 'plugin load %s\nprocessors %s\nread_restart %s\nbalance 1.0 shift %s 40 1.0\n' \
        "$LAMMPS_PLUGIN_PATH/ludingplugin.so" "$grid" "$packing" "$cuts" >"$work/in.bal"
      mapfile -t mpi < <(mpi_launcher "$n")
      # LAMMPS's own lines: the grid it chose and "initial/final imbalance factor"
      echo "## $n ranks, $name"
      (cd "$work" && "${mpi[@]}" "$LMP" -nocite -log none -in in.bal 2>&1) |
        grep -E 'MPI processor grid|imbalance factor'
    done
  done
} >"$report.part" || { rm -f "$report.part"; exit 2; }
mv "$report.part" "$report"
cat "$report"
