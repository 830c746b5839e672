#!/usr/bin/env bash
# The fill's cost and the packing it makes, two ways side by side, seed by seed: the decks' fill
# (dt = t_c/25, no drag) against a faster one (dt = t_c/12.5, a settling drag of 50/s).
#
#   bench/fill.sh [--scene tiny] [--seeds "1 2 3"] [--np 1] [--report FILE] [--out DIR]
#
# Each fill runs in.fill on the scene's cell, in DIR/<scene>/<way>-s<seed>/ (DIR default
# out/bench-fill); a fill whose packing is there is kept, so a second call only fills gaps. The two
# ways alternate, so that a busy machine slows them alike. Per packing its statistics
# (bench/packing-stats.lmp: grains, mobile grains, height 2 z_cm, packing fraction, pair contacts
# per mobile grain); then the cost of each whole fill (sbtool timing --all-runs).
# Default report: bench/results/fill-<scene>.txt.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$here/shear-lib.sh"
need_sbtool
scene=tiny seeds="1 2 3" np=1 report='' out=$root/out/bench-fill
while [[ $# -gt 0 ]]; do
  case $1 in
    --scene) scene=$2; shift 2 ;; --seeds) seeds=$2; shift 2 ;; --np) np=$2; shift 2 ;;
    --report) report=$2; shift 2 ;; --out) out=$2; shift 2 ;;
    *) echo "fill: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
report=${report:-$root/bench/results/fill-$scene.txt}
scale=$(scene_scale "$scene") || exit 2
mapfile -t mpi < <(mpi_launcher "$np")
declare -A ways=([decks]="-var fill_dt_frac 25 -var settle_drag 0"
  [fast]="-var fill_dt_frac 12.5 -var settle_drag 50")
order=(decks fast)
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
  echo "# bench/fill.sh --scene $scene --seeds \"$seeds\" --np $np"
  echo "# the packings, one row per fill (bench/packing-stats.lmp)"
  printf '%s' "$rows"
  echo
  echo "# the whole fill (drop, settle, cut, settle), every run of its log added up"
  "$SBTOOL" timing --all-runs --reference decks "${logs[@]}"
} >"$report.part" || { rm -f "$report.part"; exit 2; }
mv "$report.part" "$report"
cat "$report"
