#!/usr/bin/env bash
# Stability map: the time step (as t_c / dt) at which the sheared split-bottom cell fails, for no
# cohesion and the largest kc of the sweep.
#
#   bench/stability.sh [--scene tiny] [--kc "0 200"] [--frac "25 15 10 8 6 5 4 3 2.5 2 1.5"]
#                      [--angle 0.05] [--np 2] [--out DIR]
#
# Every run starts from the same packing (made at t_c/25) and shears it for `angle` rad at
# dt = t_c / frac. A run fails (`sbtool stability`) when LAMMPS stops (lost atoms: a grain left
# the cell), when the kinetic energy of the mobile grains is not a finite number, or when its
# largest value exceeds 10 times that of the run at the first frac with the same kc (energy
# blow-up). The table also says whether the plugin warned about the time step. Writes
# bench/results/stability-<scene>.txt.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
source "$here/shear-lib.sh"
need_sbtool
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
screens=()
for kc in $kcs; do
  for f in $fracs; do
    dir=$out/$scene-kc$kc-frac$f
    # a run that LAMMPS stops is judged from its screen output like the others
    short_shear "$dir" "$np" "$scale" "$packing" "$kc" "$angle" -var dt_frac "$f" \
      -var thermo_every 100 || echo "stability: kc = $kc, t_c/dt = $f: LAMMPS stopped" >&2
    screens+=("$dir/screen.txt")
  done
done
# the table: sbtool reads the thermo output (kinetic energy c_kem), the SHEAR line and the
# warnings of each run, and judges it against the first run of its kc
{
  echo "# bench/stability.sh --scene $scene --kc \"$kcs\" --frac \"$fracs\" --angle $angle --np $np"
  echo "# $(grep -m1 '^PACKING' "${packing%.restart}.log")"
  "$SBTOOL" stability --screen "${screens[@]}" --blowup 10
} >"$report.part" || { rm -f "$report.part"; echo "stability: the table failed" >&2; exit 2; }
mv "$report.part" "$report"
cat "$report"
echo "stability: wrote $report" >&2
