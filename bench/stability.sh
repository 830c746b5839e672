#!/usr/bin/env bash
# Stability map: the time step (as t_c / dt) at which the sheared split-bottom cell fails, for no
# cohesion and the largest kc of the sweep.
#
#   bench/stability.sh [--scene tiny] [--kc "0 200"] [--frac "25 15 10 8 6 5 4 3 2.5 2 1.5"]
#                      [--angle 0.05] [--np 2] [--out DIR]
#
# Every run starts from the same packing (made at t_c/25) and shears it for `angle` rad at
# dt = t_c / frac. A run fails when LAMMPS stops (lost atoms: a grain left the cell), when the
# kinetic energy of the mobile grains is not a finite number, or when its largest value exceeds
# 10 times that of the run at the first frac with the same kc (energy blow-up). The table also
# says whether the plugin warned about the time step. Writes bench/results/stability-<scene>.txt.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$here/shear-lib.sh"
scene=tiny kcs="0 200" fracs="25 15 10 8 6 5 4 3 2.5 2 1.5" angle=0.05 np=2 out=$root/out/stability
while [[ $# -gt 0 ]]; do
  case $1 in
    --scene) scene=$2; shift 2 ;; --kc) kcs=$2; shift 2 ;; --frac) fracs=$2; shift 2 ;;
    --angle) angle=$2; shift 2 ;; --np) np=$2; shift 2 ;; --out) out=$2; shift 2 ;;
    *) echo "stability: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
scale=$(scene_scale "$scene") || exit 2
mkdir -p "$out"
packing=$("$root/inputs/run-scene" --scene "$scene" --np "$np" --out "$out" --fill-only)

report=$root/bench/results/stability-$scene.txt
{
  echo "# bench/stability.sh --scene $scene --kc \"$kcs\" --frac \"$fracs\" --angle $angle --np $np"
  echo "# $(grep -m1 '^PACKING' "${packing%.restart}.log")"
  printf '%6s %7s %12s %8s %9s %8s  %s\n' kc t_c/dt dt_s steps KEmax/ref warned status
} >"$report.part"
for kc in $kcs; do
  ref=
  for f in $fracs; do
    dir=$out/$scene-kc$kc-frac$f
    status=ok
    short_shear "$dir" "$np" "$scale" "$packing" "$kc" "$angle" -var dt_frac "$f" \
      -var thermo_every 100 || status=failed
    # thermo rows: step time progress rotated KE inertial atoms sink
    kemax=$(awk '/^ *Step / { rows = 1; next } /^Loop time/ { rows = 0 }
      rows && NF == 8 { if ($5 !~ /^[-+0-9.eE]+$/) { bad = 1; exit }
      if ($5 + 0 > m) m = $5 + 0 } END { if (bad) print "nan"; else if (m != "") print m }' \
      "$dir/screen.txt")
    steps=$(sed -n 's/.*, \([0-9]*\) steps for.*/\1/p' "$dir/screen.txt" | head -n 1)
    dt=$(sed -n 's/.*dt = \([0-9.eE+-]*\) s.*/\1/p' "$dir/screen.txt" | head -n 1)
    warned=no; grep -q 'WARNING.*time step' "$dir/screen.txt" && warned=yes
    if [[ $status == failed ]]; then
      status="failed: $(grep -m1 -o 'ERROR.*' "$dir/screen.txt" | sed 's/ (src.*//' || echo 'no error message')"
    elif [[ -z $kemax || $kemax == nan ]]; then
      status="failed: kinetic energy not finite"
    fi
    ratio=-
    if [[ $status == ok ]]; then
      [[ -n $ref ]] || ref=$kemax
      ratio=$(awk -v a="$kemax" -v b="$ref" 'BEGIN { printf "%.3g", a / b }')
      awk -v r="$ratio" 'BEGIN { exit !(r > 10) }' && status="failed: energy blow-up"
    fi
    printf '%6s %7s %12s %8s %9s %8s  %s\n' "$kc" "$f" "${dt:--}" "${steps:--}" "$ratio" \
      "$warned" "$status" | tee -a "$report.part"
  done
done
mv "$report.part" "$report"
echo "stability: wrote $report" >&2
