#!/usr/bin/env bash
# Mobile grains pressed into the smooth floor, per particle snapshot of finished runs: how many sink
# by more than a tenth of their radius, the deepest (overlap / radius), and how far from the split
# they lie. A diagnostic of the glued bottom's split, where glued grains that move as prescribed
# sweep over grains lying on the floor (inputs/split-bottom/in.shear, `fix floor_stop`).
#
#   bench/floor-squeeze.sh RUN... [--report FILE]      (RUN: a run-scene folder with scene.env)
set -euo pipefail
runs=() report=
while [[ $# -gt 0 ]]; do
  case $1 in
    --report) report=${2:?}; shift 2 ;;
    -h|--help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) runs+=("$1"); shift ;;
  esac
done
[[ ${#runs[@]} -gt 0 ]] || { echo "floor-squeeze: no run folder given (see --help)" >&2; exit 2; }

table() {
  echo "# bench/floor-squeeze.sh ${runs[*]##*/out/}"
  printf '%-22s %8s %7s %9s %14s %12s\n' run step n_sunk deepest "r_min-Rs_mm" "r_max-Rs_mm"
  for run in "${runs[@]}"; do
    [[ -f $run/scene.env ]] || { echo "floor-squeeze: $run: no scene.env (not a finished run)" >&2; return 2; }
    scale=$(sed -n 's/^scale=//p' "$run/scene.env")
    [[ -n $scale ]] || { echo "floor-squeeze: $run/scene.env has no scale" >&2; return 2; }
    name=$(sed -n 's/^scene=//p' "$run/scene.env")/$(basename "$run")
    # by step (a sort on the whole path would split it at any dot in a folder name)
    for step in $(ls "$run" | sed -n 's/^particles\.\([0-9]*\)\.dump$/\1/p' | sort -n); do
      dump=$run/particles.$step.dump
      # columns: id type radius mass x y z ...; mobile grains are type 1
      awk -v name="$name" -v Rs="$(awk -v s="$scale" 'BEGIN { print s * 0.085 }')" '
        /^ITEM: TIMESTEP/ { getline; step = $1 }
        /^ITEM: ATOMS/ { atoms = 1; next }
        atoms && $2 == 1 { s = ($3 - $7) / $3; if (s > deep) deep = s
          if (s > 0.1) { n++; d = (sqrt($5 * $5 + $6 * $6) - Rs) * 1e3
            if (lo == "" || d < lo) lo = d; if (hi == "" || d > hi) hi = d } }
        END { printf "%-22s %8d %7d %9.3f %14s %12s\n", name, step, n, deep,
                lo == "" ? "-" : sprintf("%.1f", lo), hi == "" ? "-" : sprintf("%.1f", hi) }' "$dump"
    done
  done
}

if [[ -n $report ]]; then
  table >"$report.part"
  mv "$report.part" "$report"
  cat "$report"
else
  table
fi
