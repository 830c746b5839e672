#!/usr/bin/env bash
# Where the time of the shear loop goes: a short shear of a scene's packing on one rank under
# `perf record`, LAMMPS's own section breakdown (sbtool timing --breakdown) and perf's hottest
# functions (self time), into one report.
#
#   bench/profile.sh [--scene half] [--kc 50] [--angle 0.01] [--top 30] [--report FILE]
#                    [--packing FILE] [--var NAME=VALUE ...]
#
# The packing: FILE, or the scene's (inputs/run-scene --fill-only, in out/campaign/packings). The deck is
# in.shear with the decks' defaults, snapshots and restart files off. Needs perf (linux-perf).
# Default report: bench/results/profile-<scene>.txt.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$here/shear-lib.sh"
need_sbtool
scene=half kc=50 angle=0.01 top=30 report='' packing='' extra=()
while [[ $# -gt 0 ]]; do
  case $1 in
    --scene) scene=$2; shift 2 ;; --kc) kc=$2; shift 2 ;; --angle) angle=$2; shift 2 ;;
    --top) top=$2; shift 2 ;; --report) report=$2; shift 2 ;; --packing) packing=$2; shift 2 ;;
    --var) extra+=(-var "${2%%=*}" "${2#*=}"); shift 2 ;;
    *) echo "profile: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
command -v perf >/dev/null || { echo "profile: perf is not installed (Debian: linux-perf)" >&2; exit 2; }
report=${report:-$root/bench/results/profile-$scene.txt}
scale=$(scene_scale "$scene") || exit 2
[[ -n $packing ]] || packing=$("$root/inputs/run-scene" --scene "$scene" --out "$root/out/campaign" --fill-only)
[[ -f $packing ]] || { echo "profile: no packing $packing" >&2; exit 2; }
packing=$(realpath "$packing") # the run works in its own folder
dir=$root/out/profile/$scene
rm -rf "$dir" && mkdir -p "$dir"
# short_shear's deck and arguments, under perf (one rank: perf follows one process)
(cd "$dir" && perf record -q -o perf.data -- "$LMP" -nocite -in "$root/inputs/split-bottom/in.shear" \
  -var deckdir "$root/inputs/split-bottom" -var scale "$scale" -var speedup 4 \
  -var packing "$packing" -var kc "$kc" -var angle "$angle" -var profile_every "$angle" \
  -var snapshot_every 100 -var restart_every 0 "${extra[@]}" >screen.txt 2>&1) ||
  { tail -n 5 "$dir/screen.txt" >&2; echo "profile: the run failed" >&2; exit 1; }
{
  echo "# bench/profile.sh --scene $scene --kc $kc --angle $angle --top $top ${extra[*]} (packing $(basename "$packing"))"
  echo "# $(grep -m1 '^GRAINS' "$dir/screen.txt")"
  "$SBTOOL" timing --breakdown --log "$scene-np1=$dir/screen.txt"
  echo
  echo "# perf report: self time per function, the $top hottest"
  # (sed reads to the end: head would cut the pipe, which pipefail counts as a failure)
  perf report -i "$dir/perf.data" --no-children --sort symbol --stdio 2>/dev/null |
    grep -E '^ +[0-9.]+%' | sed -E 's/[[:space:]]+-[[:space:]]+-[[:space:]]*$//' | sed -n "1,${top}p"
} >"$report.part" || { rm -f "$report.part"; exit 2; }
mv "$report.part" "$report"
cat "$report"
