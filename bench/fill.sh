#!/usr/bin/env bash
# The fill's cost and the packing it makes, recipe by recipe side by side, seed by seed.
#
#   bench/fill.sh [--scene tiny] [--seeds "1 2 3"] [--np 1] [--ways "before loose"]
#                 [--report FILE] [--out DIR]
#
# Recipes (every knob given, so that a report does not depend on the decks' defaults; settled:
# v_rms < settle_tol sqrt(g d) after the cut, which waits for cut_tol sqrt(g d)):
#   before   the decks' fill before this study: dt = t_c/25, the walls on every grain every
#            step, settle_tol 1e-3, cut_tol 1e-2
#   walls    as before, the walls on the grains near them (wall_every 10: the same trajectory)
#   loose25  walls, settle_tol 3e-3 and cut_tol 3e-2
#   dt12     walls, dt = t_c/12.5 (the shear's validated step)
#   loose    dt12 with settle_tol 3e-3 and cut_tol 3e-2 (the decks' fill before dt4skin)
#   drag     dt12 with a settling drag of 50/s
#   damp5    loose with 5 times the contact damping (fill_damping 5)
#   damp10   loose with 10 times the contact damping
#   quick    loose, a drop of one fall time (not 1.5) and 1.1 times the grains a packing of height H
#            holds (fill_excess, not 1.25), so that the cut removes few and the packing springs back
#            little
#   dt5      loose at dt = t_c/5: t_c is that of the stiffest branch (kp) for the lightest pair, and
#            a typical contact (k2 near k1 + 0.15 (kp - k1), grains of mean size) lasts about 3
#            times longer, so a typical contact still takes about 15 steps
#   dt4      loose at dt = t_c/4
#   dt5skin  dt5 with a neighbour skin of 1 a_min until the cut (drop_skin; 0.3 after it)
#   dt4skin  dt4 with a neighbour skin of 1 a_min until the cut (the decks' default fill)
# Each fill runs in.fill on the scene's cell, in DIR/<scene>/<way>-s<seed>/ (DIR default
# out/bench-fill); a fill whose packing is there is kept, so a second call only fills gaps. The
# ways alternate, so that a busy machine slows them alike. Per packing its statistics
# (bench/packing-stats.lmp: grains, mobile grains, height 2 z_cm, packing fraction, pair contacts
# per mobile grain); then the cost of each whole fill (sbtool timing --all-runs), against the
# first way. Default report: bench/results/fill-<scene>.txt.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$here/shear-lib.sh"
need_sbtool
scene=tiny seeds="1 2 3" np=1 report='' out=$root/out/bench-fill order=(before loose)
while [[ $# -gt 0 ]]; do
  case $1 in
    --scene) scene=$2; shift 2 ;; --seeds) seeds=$2; shift 2 ;; --np) np=$2; shift 2 ;;
    --report) report=$2; shift 2 ;; --out) out=$2; shift 2 ;;
    --ways) read -r -a order <<<"$2"; shift 2 ;;
    *) echo "fill: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
report=${report:-$root/bench/results/fill-$scene.txt}
scale=$(scene_scale "$scene") || exit 2
mapfile -t mpi < <(mpi_launcher "$np")
declare -A ways=([before]="-var fill_dt_frac 25 -var wall_every 0 -var settle_tol 1e-3 -var cut_tol 1e-2 -var settle_drag 0 -var fill_damping 1 -var drop_time 1.5 -var drop_skin 0.3 -var fill_excess 1.25"
  [walls]="-var fill_dt_frac 25 -var wall_every 10 -var settle_tol 1e-3 -var cut_tol 1e-2 -var settle_drag 0 -var fill_damping 1 -var drop_time 1.5 -var drop_skin 0.3 -var fill_excess 1.25"
  [loose25]="-var fill_dt_frac 25 -var wall_every 10 -var settle_tol 3e-3 -var cut_tol 3e-2 -var settle_drag 0 -var fill_damping 1 -var drop_time 1.5 -var drop_skin 0.3 -var fill_excess 1.25"
  [dt12]="-var fill_dt_frac 12.5 -var wall_every 10 -var settle_tol 1e-3 -var cut_tol 1e-2 -var settle_drag 0 -var fill_damping 1 -var drop_time 1.5 -var drop_skin 0.3 -var fill_excess 1.25"
  [loose]="-var fill_dt_frac 12.5 -var wall_every 10 -var settle_tol 3e-3 -var cut_tol 3e-2 -var settle_drag 0 -var fill_damping 1 -var drop_time 1.5 -var drop_skin 0.3 -var fill_excess 1.25"
  [drag]="-var fill_dt_frac 12.5 -var wall_every 10 -var settle_tol 1e-3 -var cut_tol 1e-2 -var settle_drag 50 -var fill_damping 1 -var drop_time 1.5 -var drop_skin 0.3 -var fill_excess 1.25"
  [damp5]="-var fill_dt_frac 12.5 -var wall_every 10 -var settle_tol 3e-3 -var cut_tol 3e-2 -var settle_drag 0 -var fill_damping 5 -var drop_time 1.5 -var drop_skin 0.3 -var fill_excess 1.25"
  [damp10]="-var fill_dt_frac 12.5 -var wall_every 10 -var settle_tol 3e-3 -var cut_tol 3e-2 -var settle_drag 0 -var fill_damping 10 -var drop_time 1.5 -var drop_skin 0.3 -var fill_excess 1.25"
  [quick]="-var fill_dt_frac 12.5 -var wall_every 10 -var settle_tol 3e-3 -var cut_tol 3e-2 -var settle_drag 0 -var fill_damping 1 -var drop_time 1 -var drop_skin 0.3 -var fill_excess 1.1"
  [dt5]="-var fill_dt_frac 5 -var wall_every 10 -var settle_tol 3e-3 -var cut_tol 3e-2 -var settle_drag 0 -var fill_damping 1 -var drop_time 1.5 -var drop_skin 0.3 -var fill_excess 1.25"
  [dt4]="-var fill_dt_frac 4 -var wall_every 10 -var settle_tol 3e-3 -var cut_tol 3e-2 -var settle_drag 0 -var fill_damping 1 -var drop_time 1.5 -var drop_skin 0.3 -var fill_excess 1.25"
  [dt5skin]="-var fill_dt_frac 5 -var wall_every 10 -var settle_tol 3e-3 -var cut_tol 3e-2 -var settle_drag 0 -var fill_damping 1 -var drop_time 1.5 -var fill_excess 1.25 -var drop_skin 1"
  [dt4skin]="-var fill_dt_frac 4 -var wall_every 10 -var settle_tol 3e-3 -var cut_tol 3e-2 -var settle_drag 0 -var fill_damping 1 -var drop_time 1.5 -var fill_excess 1.25 -var drop_skin 1")
for way in "${order[@]}"; do
  [[ -n ${ways[$way]+set} ]] || { echo "fill: unknown way '$way' (${!ways[*]})" >&2; exit 2; }
done
columns=(Atoms v_nmobile v_height v_phi c_coord)
deckdir=$root/inputs/split-bottom

logs=()
rows="# way      seed   grains   mobile  height_m  packing_fraction  contacts_per_grain"$'\n'
for seed in $seeds; do
  for way in "${order[@]}"; do
    dir=$out/$scene/$way-s$seed
    if [[ ! -f $dir/packing.restart ]]; then
      rm -rf "$dir" && mkdir -p "$dir"
      # shellcheck disable=SC2086 # the way's words are -var pairs
      (cd "$dir" && "${mpi[@]}" "$LMP" -nocite -log fill.log -in "$deckdir/in.fill" \
        -var deckdir "$deckdir" -var scale "$scale" -var seed "$seed" \
        -var packing packing.restart.part ${ways[$way]} >screen.txt 2>&1) ||
        { tail -n 5 "$dir/screen.txt" >&2; echo "fill: the $way fill of seed $seed failed" >&2; exit 1; }
      mv "$dir/packing.restart.part" "$dir/packing.restart"
    fi
    (cd "$dir" && "$LMP" -nocite -log stats.log -in "$here/packing-stats.lmp" -var deckdir "$deckdir" \
      -var scale "$scale" -var packing packing.restart >/dev/null) ||
      { echo "fill: no statistics of $dir/packing.restart" >&2; exit 1; }
    logs+=(--log "$way=$dir/fill.log")
    rows+="$(printf '%-9s %5s  ' "$way" "$seed")$("$SBTOOL" thermo --log "$dir/stats.log" --column "${columns[@]}")"$'\n'
  done
done
{
  echo "# bench/fill.sh --scene $scene --seeds \"$seeds\" --np $np --ways \"${order[*]}\""
  echo "# the packings, one row per fill (bench/packing-stats.lmp)"
  printf '%s' "$rows"
  echo
  echo "# the whole fill (drop, settle, cut, settle), every run of its log added up"
  "$SBTOOL" timing --all-runs --reference "${order[0]}" "${logs[@]}"
} >"$report.part" || { rm -f "$report.part"; exit 2; }
mv "$report.part" "$report"
cat "$report"
