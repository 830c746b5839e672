#!/usr/bin/env bash
# The shear's neighbour skin: how often the lists are rebuilt against how long they are.
#
#   bench/neighbor.sh [--scene half] [--kc 0] [--angle 0.005] [--rounds 2] [--np 2]
#                     [--skins "0.3 0.6 1.0"] [--packings DIR | --packing FILE]
#                     [--resume RUN/shear[.<step>].restart] [--knob NAME --values "A B ..."]
#
# --knob NAME --values: another shear knob than the skin in its place (e.g. --knob floor_k
# --values "0 5000": a stiff floor, which holds the grains that reach it at the split, against the
# default; report bench/results/neighbor-<scene>-np<np>-<knob>.txt).
#
# Shears the scene's packing (made by inputs/run-scene in DIR/packings, default out/campaign, so
# that it is the sweep's) by `angle` rad with each skin (in.shear's `skin`, in units of the
# smallest radius), interleaved over rounds so that a busy machine slows them alike, and prints
# `sbtool timing --breakdown` against the first skin plus each run's list builds and neighbours
# per atom into bench/results/neighbor-<scene>-np<np>.txt. --resume continues a run from one of
# its restart files instead, for `angle` rad more: a cell in steady shear, whose lists are
# rebuilt far more often than those of a packing at rest; the run's parameters.txt, beside the
# file, gives the angle per step. The skin changes no force, only the order of the sums, so the
# trajectories part at round-off only.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$here/shear-lib.sh"
need_sbtool
scene=half kc=0 angle=0.005 rounds=2 np=2 values="0.3 0.6 1.0" packings=$root/out/campaign
packing="" resume="" knob=skin
while [[ $# -gt 0 ]]; do
  case $1 in
    --scene) scene=$2; shift 2 ;; --kc) kc=$2; shift 2 ;; --angle) angle=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;; --np) np=$2; shift 2 ;; --skins) values=$2; shift 2 ;;
    --packings) packings=$2; shift 2 ;; --packing) packing=$2; shift 2 ;;
    --resume) resume=$2; shift 2 ;;
    --knob) knob=$2; shift 2 ;; --values) values=$2; shift 2 ;;
    *) echo "neighbor: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ $knob =~ ^[a-z_]+$ ]] || { echo "neighbor: --knob '$knob' is not a knob name" >&2; exit 2; }
for s in $values; do
  [[ $s =~ ^[0-9]*\.?[0-9]+([eE][-+]?[0-9]+)?$ ]] || { echo "neighbor: $knob '$s' is not a non-negative number" >&2; exit 2; }
done
scale=$(scene_scale "$scene") || exit 2
[[ -n $packing ]] || packing=$("$root/inputs/run-scene" --scene "$scene" --out "$packings" --fill-only)
[[ -f $packing ]] || { echo "neighbor: no packing '$packing'" >&2; exit 2; }
packing=$(realpath "$packing") # the runs work in their own folders
[[ -z $resume ]] || resume=$(realpath -m "$resume")
end=$angle from=()
if [[ -n $resume ]]; then
  end=$(resume_end "$resume" "$angle") ||
    { echo "neighbor: --resume '$resume' is not a run's shear.<step>.restart or shear.restart beside its parameters.txt" >&2; exit 2; }
  from=(-var resuming 1 -var resume "$resume")
fi
work=$root/out/neighbor
mkdir -p "$work"
logs=()
for round in $(seq 1 "$rounds"); do
  for s in $values; do
    dir=$work/$scene-np$np-$knob$s-$round
    short_shear "$dir" "$np" "$scale" "$packing" "$kc" "$end" ${from[@]+"${from[@]}"} -var "$knob" "$s" ||
      { tail -n 5 "$dir/screen.txt" >&2; echo "neighbor: the run with $knob $s failed" >&2; exit 1; }
    logs+=(--log "$knob$s=$dir/screen.txt")
  done
done
first=${values%% *}
suffix=
[[ $knob == skin ]] || suffix=-$knob
report=$root/bench/results/neighbor-$scene-np$np$suffix.txt
{
  echo "# bench/neighbor.sh --scene $scene --kc $kc --angle $angle --rounds $rounds --np $np --knob $knob --values \"$values\"${resume:+ --resume <run>/$(basename "$resume")} (packing $(basename "$packing"))"
  echo "# $(grep -m1 '^GRAINS' "$work/$scene-np$np-$knob$first-1/screen.txt")"
  [[ $knob != skin ]] || echo "# skin in units of the smallest radius (in.shear's default: 0.3)"
  "$SBTOOL" timing --reference "$knob$first" --breakdown "${logs[@]}"
  echo
  echo "# round 1: list builds, dangerous builds, neighbours per atom"
  for s in $values; do
    f=$work/$scene-np$np-$knob$s-1/screen.txt
    printf '%s%-6s builds %6s  dangerous %4s  neighbours/atom %s\n' "$knob" "$s" \
      "$(sed -n 's/^Neighbor list builds = //p' "$f")" "$(sed -n 's/^Dangerous builds = //p' "$f")" \
      "$(sed -n 's/^Ave neighs\/atom = //p' "$f")"
  done
} | tee "$report"
