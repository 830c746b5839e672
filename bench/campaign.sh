#!/usr/bin/env bash
# The cohesion sweep of the paper's Table I at one scene scale: runs, analysis, table and plots.
#
#   bench/campaign.sh [--scene half] [--kc "0 5 10 25 33 50 75 100 200"] [--np 2]
#                     [--runs DIR] [--results DIR] [--zmin 0.1] [--zmax 0.9] [--var NAME=VALUE ...]
#
# Resumable: a run whose folder DIR/<scene>/kc<kc>/ is complete is not run again (inputs/run-scene
# moves a run there only when it ended well, and continues an interrupted run from its last
# restart file); a run's analysis is redone only when the run is newer than it. A failed run is
# reported and the sweep goes on with the next kc. All kc share one packing.
#
# Per run, into RESULTS/kc<kc>/ (small files, meant to be committed):
#   scene.env (the run's knobs and costs), fields.json, profile.csv (sbtool fields), fit.json,
#   band.csv (sbtool fit), bond.json (sbtool bond), forces.json (sbtool forces, inside the band),
#   bands.png (Rc(z), W(z) with the Unger and Ries fits)
# and for the sweep: RESULTS/table.md, table.csv, sweep.png (sbtool table), command.txt.
# Defaults: --runs out/campaign (large dumps, not committed), --results bench/results/campaign-<scene>.
# Exit status: 0 when every run and fit succeeded, 1 when some failed (see the table), 2 for bad usage.
BUILD_TARGETS="ludingplugin sbtool"
source "$(dirname "${BASH_SOURCE[0]}")/../tools/common.sh"

scene=half
kcs="0 5 10 25 33 50 75 100 200"
np=$(nproc)
runs=$ROOT/out/campaign
results=
zmin=0.1
zmax=0.9
skip_angle=0.1
vars=()
die() { echo "campaign: $*" >&2; exit 2; }
args=("$@")
while [[ $# -gt 0 ]]; do
  case $1 in
    --scene) scene=${2:?}; shift 2 ;;
    --kc) kcs=${2:?}; shift 2 ;;
    --np) np=${2:?}; shift 2 ;;
    --runs) runs=${2:?}; shift 2 ;;
    --results) results=${2:?}; shift 2 ;;
    --zmin) zmin=${2:?}; shift 2 ;;
    --zmax) zmax=${2:?}; shift 2 ;;
    --var) vars+=(--var "${2:?}"); shift 2 ;;
    -h|--help) sed -n '2,19p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done
results=${results:-$ROOT/bench/results/campaign-$scene}
for kc in $kcs; do
  [[ $kc =~ ^[0-9]*\.?[0-9]+$ ]] || die "kc = '$kc' is not a non-negative number"
done
mkdir -p "$runs" "$results"
runs=$(cd "$runs" && pwd)
results=$(cd "$results" && pwd)
sbtool=$BUILD/analysis/sbtool

failed=()
for kc in $kcs; do
  run=$runs/$scene/kc$kc
  if [[ -f $run/scene.env ]]; then
    echo "campaign: kc = $kc: run done ($run)" >&2
  elif ! "$ROOT/inputs/run-scene" --scene "$scene" --kc "$kc" --np "$np" --out "$runs" "${vars[@]}" >/dev/null; then
    failed+=("kc=$kc: run failed")
    continue
  fi

  dest=$results/kc$kc
  if [[ -f $dest/fit.json && $dest/fit.json -nt $run/scene.env ]]; then
    echo "campaign: kc = $kc: analysis up to date" >&2
    continue
  fi
  echo "campaign: kc = $kc: analysing" >&2
  tmp=$(mktemp -d "$results/.kc$kc-XXXXXX")
  # the packing's path names this machine's folders: keep its name only
  sed 's|^packing=.*/|packing=|' "$run/scene.env" >"$tmp/scene.env"
  scale=$(sed -n 's/^scale=//p' "$run/scene.env")
  Rs=$(awk -v s="$scale" 'BEGIN {printf "%.10g", 0.085 * s}')
  status=0
  "$sbtool" fields --run "$run" --skip-angle "$skip_angle" --out "$tmp/profile.csv" \
    --json "$tmp/fields.json" >"$tmp/fields.txt" || status=$?
  if [[ $status -eq 0 ]]; then
    "$sbtool" fit --profile "$tmp/profile.csv" --H auto --fields "$tmp/fields.json" --Rs "$Rs" \
      --zmin "$zmin" --zmax "$zmax" --csv "$tmp/band.csv" --json "$tmp/fit.json" >"$tmp/fit.txt" ||
      status=$?
  fi
  if [[ $status -le 1 ]]; then
    "$sbtool" bond --run "$run" --all --skip-angle "$skip_angle" --json "$tmp/bond.json" \
      >"$tmp/bond.txt" || status=$((status > 1 ? status : $?))
    H=$(sed -n 's/.*"H_m": *\([-0-9.eE+]*\).*/\1/p' "$tmp/fields.json" | head -n 1)
    "$sbtool" forces --run "$run" --all --skip-angle "$skip_angle" --fit "$tmp/fit.json" \
      --select inside --json "$tmp/forces.json" >"$tmp/forces.txt" || true
    "$sbtool" plot --profile "$tmp/profile.csv" --H "$H" --Rs "$Rs" --zmin "$zmin" --zmax "$zmax" \
      --what bands --out "$tmp/bands.png" >/dev/null || true
  fi
  if [[ $status -gt 1 || ! -f $tmp/fit.json ]]; then
    cat "$tmp"/*.txt >&2 || true
    rm -rf "$tmp"
    failed+=("kc=$kc: analysis failed")
    continue
  fi
  [[ $status -eq 0 ]] || failed+=("kc=$kc: a fit failed (see $dest/fit.txt)")
  rm -rf "$dest"
  mv "$tmp" "$dest"
done

folders=()
for kc in $kcs; do [[ -f $results/kc$kc/fit.json ]] && folders+=("$results/kc$kc"); done
[[ ${#folders[@]} -gt 0 ]] || { echo "campaign: no run was analysed" >&2; exit 1; }
(cd "$results" && "$sbtool" table --in "${folders[@]#"$results/"}" --markdown table.md \
  --csv table.csv --plot sweep.png) || failed+=("table: a fit or a Bond number failed")
echo "bench/campaign.sh ${args[*]}" >"$results/command.txt"

if [[ ${#failed[@]} -gt 0 ]]; then
  printf 'campaign: %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "campaign: results in $results" >&2
