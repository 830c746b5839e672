#!/usr/bin/env bash
# The shear's two shortcuts (in.shear: exclude_glued, the walls' wall_reach and wall_every), off
# and on, side by side.
#
#   bench/shortcuts.sh [--packing FILE] [--kc 50] [--angle 0.01] [--rounds 3] [--np 2]
#
# Shears a packing of the half scene (default: the screening's reference packing, seed 4711,
# made if missing) by `angle` rad at the paper's set (dt = t_c/12.5) with both shortcuts off,
# each alone, both on (the default), and the walls' two knobs varied (wall_reach 4, wall_every
# 20), interleaved over rounds so that a busy machine slows them alike; prints `sbtool timing
# --breakdown` against "off" and checks with cmp that every variant's last particle snapshot is
# the one without shortcuts, byte for byte. Writes
# bench/results/shortcuts-half.txt. Exit 1 if a run failed or a snapshot differs.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$root/tools/toolchain.sh"
need_sbtool
packing= kc=50 angle=0.01 rounds=3 np=2
while [[ $# -gt 0 ]]; do
  case $1 in
    --packing) packing=$2; shift 2 ;; --kc) kc=$2; shift 2 ;; --angle) angle=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;; --np) np=$2; shift 2 ;;
    *) echo "shortcuts: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
base=(--scene half --np "$np" --var dt_frac=12.5)
[[ -n $packing ]] ||
  packing=$("$root/inputs/run-scene" "${base[@]}" --var seed=4711 --fill-only --out "$root/out/screening/ref-s4711")
declare -A knobs=([off]="--var exclude_glued=0 --var wall_every=0" [glued]="--var wall_every=0"
  [walls]="--var exclude_glued=0" [reach4]="--var wall_reach=4" [every20]="--var wall_every=20"
  [on]="")
order=(off glued walls reach4 every20 on)
work=$root/out/shortcuts
rm -rf "$work"
mkdir -p "$work"
logs=()
for round in $(seq 1 "$rounds"); do
  for v in "${order[@]}"; do
    out=$work/$v-$round
    # shellcheck disable=SC2086
    "$root/inputs/run-scene" "${base[@]}" --kc "$kc" --packing "$packing" --var angle="$angle" \
      --var snapshot_every="$angle" --var restart_every=0 ${knobs[$v]} --out "$out" >"$out.txt" 2>&1 ||
      { tail -n 5 "$out.txt" >&2; echo "shortcuts: the run '$v' failed" >&2; exit 1; }
    logs+=(--log "$v=$out/half/kc$kc/log.0.lammps")
  done
done
report=$root/bench/results/shortcuts-half.txt
status=0
{
  echo "# bench/shortcuts.sh --kc $kc --angle $angle --rounds $rounds --np $np (packing $(basename "$packing"))"
  echo "# off: every pair and every mobile grain against each wall and the backstop; glued: pairs of"
  echo "# two glued grains left out (exclude_glued); walls: the walls and the backstop on the grains"
  echo "# within 2 a_max of them (wall_reach), renewed every 10 steps (wall_every); on: both;"
  echo "# reach4: both, the walls' reach 4 a_max (the fill's); every20: both, renewed every 20 steps"
  "$SBTOOL" timing --reference off --breakdown "${logs[@]}"
  echo
  last=$(cd "$work/off-1/half/kc$kc" && ls particles.*.dump | sort -t. -k2 -n | tail -n 1)
  for v in "${order[@]}"; do
    if cmp -s "$work/off-1/half/kc$kc/$last" "$work/$v-1/half/kc$kc/$last"; then
      echo "$v: $last identical to off's"
    else
      echo "$v: $last DIFFERS from off's"; status=1
    fi
  done
} | tee "$report"
[[ ${PIPESTATUS[0]} -eq 0 ]] || status=1
grep -q DIFFERS "$report" && status=1
exit "$status"
