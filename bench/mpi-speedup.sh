#!/usr/bin/env bash
# MPI speed-up of the shear stage: the same sheared cell on 1 and on 2 ranks, interleaved.
#
#   bench/mpi-speedup.sh [--scene half] [--kc 0] [--angle 0.05] [--rounds 2] [--ranks "1 2"]
#                        [--packings DIR] [--pair] [--eager-ab]
#
# Times LAMMPS's loop (the "Loop time" line) of a shear of `angle` rad from the scene's packing
# (made by inputs/run-scene in DIR/packings, default out/campaign, so that it is the sweep's).
# Rounds interleave the rank counts, so that a busy machine slows them alike; the median round
# counts. --pair adds, per round, two 1-rank runs at once (label np1-pair, each copy's timing): on
# a machine whose cores share caches, memory or a host, one rank is slower when the other core is
# busy, and twice np1-pair's speed-up is the most that 2 ranks can reach there. --eager-ab adds,
# per round and rank count above 1, a run with Open MPI's own shared-memory eager limit (label
# npN-ompi) against the 64 kB that tools/toolchain.sh sets, and checks that both give the same
# profile to the bit. Writes bench/results/mpi-speedup-<scene>.txt.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$here/shear-lib.sh"
need_sbtool
scene=half kc=0 angle=0.05 rounds=2 ranks="1 2" packings=$root/out/campaign pair= eager_ab=
while [[ $# -gt 0 ]]; do
  case $1 in
    --scene) scene=$2; shift 2 ;; --kc) kc=$2; shift 2 ;; --angle) angle=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;; --ranks) ranks=$2; shift 2 ;; --packings) packings=$2; shift 2 ;;
    --pair) pair=1; shift ;; --eager-ab) eager_ab=1; shift ;;
    *) echo "mpi-speedup: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
scale=$(scene_scale "$scene") || exit 2
packing=$("$root/inputs/run-scene" --scene "$scene" --out "$packings" --fill-only)
work=$root/out/mpi-speedup
mkdir -p "$work"

logs=()
for round in $(seq 1 "$rounds"); do
  for n in $ranks; do
    dir=$work/$scene-np$n-round$round
    short_shear "$dir" "$n" "$scale" "$packing" "$kc" "$angle" ||
      { tail -n 5 "$dir/screen.txt" >&2; echo "mpi-speedup: the run on $n ranks failed" >&2; exit 1; }
    logs+=(--log "np$n=$dir/screen.txt")
    [[ -n $eager_ab && $n -gt 1 ]] || continue
    ompi=$work/$scene-np$n-ompi-round$round
    (unset "${ompi_eager_vars[@]}"
     short_shear "$ompi" "$n" "$scale" "$packing" "$kc" "$angle") ||
      { tail -n 5 "$ompi/screen.txt" >&2; echo "mpi-speedup: the run on $n ranks with Open MPI's eager limit failed" >&2; exit 1; }
    cmp -s "$dir/omega_rz.txt" "$ompi/omega_rz.txt" ||
      { echo "mpi-speedup: the eager limit changed the profile ($dir, $ompi)" >&2; exit 1; }
    logs+=(--log "np$n-ompi=$ompi/screen.txt")
  done
  [[ -n $pair ]] || continue
  declare -A pid=()
  for copy in a b; do
    short_shear "$work/$scene-np1-pair$copy-round$round" 1 "$scale" "$packing" "$kc" "$angle" &
    pid[$copy]=$!
  done
  for copy in a b; do
    dir=$work/$scene-np1-pair$copy-round$round
    wait "${pid[$copy]}" || { tail -n 5 "$dir/screen.txt" >&2; echo "mpi-speedup: a paired 1-rank run failed" >&2; exit 1; }
    logs+=(--log "np1-pair=$dir/screen.txt")
  done
done
first=${ranks%% *}
report=$root/bench/results/mpi-speedup-$scene.txt
# speed-up: the first rank count's loop time over each one's; vs_ref: the cost in core time
# (1 / efficiency); the breakdown shows where the parallel cost goes (Comm, Modify)
{
  echo "# bench/mpi-speedup.sh --scene $scene --kc $kc --angle $angle --rounds $rounds --ranks \"$ranks\"${pair:+ --pair}${eager_ab:+ --eager-ab}"
  [[ -z $eager_ab ]] || echo "# npN: Open MPI shared-memory eager limit ${OMPI_MCA_btl_vader_eager_limit:-} bytes (tools/toolchain.sh); npN-ompi: Open MPI's own; same profiles to the bit"
  echo "# $(grep -m1 '^GRAINS' "$work/$scene-np$first-round1/screen.txt")"
  "$SBTOOL" timing --reference "np$first" --breakdown "${logs[@]}"
} | tee "$report"
