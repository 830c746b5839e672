#!/usr/bin/env bash
# What the sector cell saves: the shear loop of the ring and of its sectors (--var sectors=N)
# side by side on the same scene, from packings of one seed, interleaved over rounds so that a
# busy machine slows them alike. Every run shears the same angle, so the speed-up over the ring
# (its wall time over the sector's) is the cost ratio per rad of shear; core-us/atom-step
# counts the sector's own grains (its images are ghosts).
#
#   bench/sector-cost.sh [--scene half] [--sectors "1 2 4"] [--kc 50] [--angle 0.02] [--rounds 2]
#                        [--np 2] [--seed 4711] [--result FILE]
#
# Writes bench/results/sector-cost-<scene>-np<np>.txt (or FILE): sbtool timing against N = 1.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$here/shear-lib.sh"
need_sbtool
scene=half sectors="1 2 4" kc=50 angle=0.02 rounds=2 np=2 seed=4711 result=""
while [[ $# -gt 0 ]]; do
  case $1 in
    --scene) scene=$2; shift 2 ;; --sectors) sectors=$2; shift 2 ;; --kc) kc=$2; shift 2 ;;
    --angle) angle=$2; shift 2 ;; --rounds) rounds=$2; shift 2 ;; --np) np=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;; --result) result=$2; shift 2 ;;
    *) echo "sector-cost: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
read -ra list <<<"$sectors"
[[ ${list[0]} == 1 ]] || { echo "sector-cost: --sectors must start with 1 (the ring, the reference)" >&2; exit 2; }
scale=$(scene_scale "$scene") || exit 2
work=$root/out/sector-cost
mkdir -p "$work"
declare -A packing=()
for n in "${list[@]}"; do
  packing[$n]=$("$root/inputs/run-scene" --scene "$scene" --np "$np" --var seed="$seed" --var sectors="$n" \
    --fill-only --out "$work/fills") || { echo "sector-cost: the fill of sectors = $n failed" >&2; exit 1; }
done
logs=()
for round in $(seq 1 "$rounds"); do
  for n in "${list[@]}"; do
    dir=$work/$scene-np$np-N$n-$round
    short_shear "$dir" "$np" "$scale" "${packing[$n]}" "$kc" "$angle" -var sectors "$n" -var seed "$seed" ||
      { tail -n 5 "$dir/screen.txt" >&2; echo "sector-cost: the shear of sectors = $n failed" >&2; exit 1; }
    logs+=(--log "N$n=$dir/screen.txt")
  done
done
report=${result:-$root/bench/results/sector-cost-$scene-np$np.txt}
{
  echo "# bench/sector-cost.sh --scene $scene --sectors \"$sectors\" --kc $kc --angle $angle --rounds $rounds --np $np --seed $seed${result:+ --result $result}"
  "$SBTOOL" timing --reference N1 --breakdown "${logs[@]}"
} | tee "$report"
