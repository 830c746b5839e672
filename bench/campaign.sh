#!/usr/bin/env bash
# The cohesion sweep of the paper's Table I at one scene scale: runs, analysis, table and plots.
#
#   bench/campaign.sh [--scene half] [--kc "0 5 10 25 33 50 75 100 200"] [--np 2]
#                     [--runs DIR] [--results DIR] [--zmin 0.1] [--zmax 0.9] [--var NAME=VALUE ...]
#                     [--reanalyse] [--packing FILE] [--extend RUNS] [--skip-angle 0.1] [--no-run]
#
# Resumable: a run whose folder DIR/<scene>/kc<kc>/ is complete is not run again (inputs/run-scene
# moves a run there only when it ended well, and continues an interrupted run from its last
# restart file); a run's analysis is redone only when the run is newer than it, or for every run
# with --reanalyse (after a change to the analysis). A failed run is reported and the sweep goes
# on with the next kc. All kc share one packing: the scene's own (made by the first run if missing),
# or FILE with --packing, which pins it, so that a later change to the fill's decks (which renames
# the scene's packing) neither refills nor orphans the unfinished runs of the sweep.
# --extend RUNS continues the finished runs of another sweep (RUNS/<scene>/kc<kc>/, e.g. of 0.5 rad)
# to a larger --var angle, into DIR (inputs/run-scene --extend; a kc without one there starts anew).
# --skip-angle: the rotation (rad) left out of the averages, from the runs' steady.md.
# A run that is not finished (a segment ended at --var segment_angle, or --no-run: analyse only)
# is analysed as far as it got, from its partial folder; its scene.env says shear_finished=0.
#
# Per run, into RESULTS/kc<kc>/ (small files, meant to be committed): what bench/analyse-run.sh
# writes (the run's scene.env, the fields, the fits, the Bond numbers, force statistics, a plot),
# and windows.txt/csv (sbtool windows: Rc and W at the top, beta, gamma and <delta>/delta* per
# 0.1 rad, the approach to the steady state)
# and for the sweep: RESULTS/table.md, table.csv, sweep.png, forces.png (sbtool table),
# windows.png (sbtool windows-plot: every run's windows), steady.md (sbtool steady: per run and
# quantity, relaxing, drifting or steady, and from which angle; what --skip-angle should follow),
# command.txt (this command).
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
reanalyse=
no_run=
packing=()
extend=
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
    --reanalyse) reanalyse=1; shift ;;
    --no-run) no_run=1; shift ;;
    --extend) [[ -d ${2:-} ]] || die "--extend '${2:-}': no such folder"; extend=$(cd "$2" && pwd); shift 2 ;;
    --skip-angle) skip_angle=${2:?}; shift 2 ;;
    --packing) [[ -f ${2:-} ]] || die "--packing '${2:-}': no such file"; packing=(--packing "$2"); shift 2 ;;
    -h|--help) sed -n '2,/^[^#]/p' "$0" | sed '$d' | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) die "unknown argument '$1' (see --help)" ;;
  esac
done
results=${results:-$ROOT/bench/results/campaign-$scene}
for kc in $kcs; do
  [[ $kc =~ ^[0-9]*\.?[0-9]+$ ]] || die "kc = '$kc' is not a non-negative number"
done
[[ $skip_angle =~ ^[0-9]*\.?[0-9]+$ ]] || die "--skip-angle '$skip_angle' is not a non-negative number (rad)"
mkdir -p "$runs" "$results"
runs=$(cd "$runs" && pwd)
results=$(cd "$results" && pwd)
root=$ROOT
source "$root/tools/toolchain.sh"
need_sbtool
sbtool=$SBTOOL

failed=()
for kc in $kcs; do
  run=$runs/$scene/kc$kc
  from=()
  [[ -z $extend || ! -f $extend/$scene/kc$kc/scene.env ]] || from=(--extend "$extend/$scene/kc$kc")
  scene_args=(--scene "$scene" --kc "$kc" --np "$np" --out "$runs" "${vars[@]}" "${packing[@]}" "${from[@]}")
  if [[ -f $run/scene.env ]]; then
    echo "campaign: kc = $kc: run done ($run)" >&2
  else
    rc=3
    [[ -n $no_run ]] || { rc=0; "$ROOT/inputs/run-scene" "${scene_args[@]}" >/dev/null || rc=$?; }
    if [[ $rc -eq 3 ]]; then
      # unfinished: analysed as far as it got, if it got anywhere
      run=$("$ROOT/inputs/run-scene" "${scene_args[@]}" --partial-path)
      if [[ ! -f $run/scene.env ]]; then
        failed+=("kc=$kc: not run${no_run:+ (--no-run)}")
        continue
      fi
      failed+=("kc=$kc: unfinished ($run, analysed as far as it got); run the same command (without --no-run) to continue it")
    elif [[ $rc -ne 0 ]]; then
      failed+=("kc=$kc: run failed (running the same command continues it from its last restart)")
      continue
    fi
  fi

  dest=$results/kc$kc
  if [[ -z $reanalyse && -f $dest/fit.json && $dest/fit.json -nt $run/scene.env ]]; then
    echo "campaign: kc = $kc: analysis up to date" >&2
    continue
  fi
  echo "campaign: kc = $kc: analysing" >&2
  status=0
  SBTOOL=$sbtool "$ROOT/bench/analyse-run.sh" "$run" "$dest" --skip-angle "$skip_angle" \
    --zmin "$zmin" --zmax "$zmax" || status=$?
  case $status in
    0) ;;
    1) failed+=("kc=$kc: a fit failed (see $dest/fit.txt)") ;;
    *) failed+=("kc=$kc: analysis failed") ;;
  esac
  # the approach to the steady state, per 0.1 rad, to judge the averaging window by
  [[ ! -d $dest ]] || sbtool_windows "$run" "$dest" ||
    failed+=("kc=$kc: sbtool windows failed (see $dest/windows.txt)")
done

folders=()
for kc in $kcs; do [[ -f $results/kc$kc/fit.json ]] && folders+=("$results/kc$kc"); done
[[ ${#folders[@]} -gt 0 ]] || { echo "campaign: no run was analysed" >&2; exit 1; }
(cd "$results" && "$sbtool" table --in "${folders[@]#"$results/"}" --markdown table.md \
  --csv table.csv --plot sweep.png --force-plot forces.png --paper "$root/bench/paper/table1.csv" \
  --side-by-side side-by-side.md) || failed+=("table: a fit or a Bond number failed")
# the approach to the steady state of every run, side by side
csvs=()
for kc in $kcs; do [[ ! -s $results/kc$kc/windows.csv ]] || csvs+=(--in "kc$kc/windows.csv"); done
[[ ${#csvs[@]} -eq 0 ]] || (cd "$results" && "$sbtool" windows-plot "${csvs[@]}" --out windows.png >/dev/null) ||
  failed+=("windows.png: sbtool windows-plot failed")
[[ ${#csvs[@]} -eq 0 ]] || (cd "$results" && "$sbtool" steady "${csvs[@]}" --markdown steady.md >/dev/null) ||
  failed+=("steady.md: sbtool steady failed")
# quoted, so that it runs again as written (--kc "0 200"); notes on how the runs were made belong
# in RESULTS/notes.txt, which this leaves alone
{
  printf 'bench/campaign.sh'
  for a in "${args[@]}"; do [[ $a =~ [[:space:]] ]] && printf ' "%s"' "$a" || printf ' %s' "$a"; done
  printf '\n'
} >"$results/command.txt"

if [[ ${#failed[@]} -gt 0 ]]; then
  printf 'campaign: %s\n' "${failed[@]}" >&2
  exit 1
fi
echo "campaign: results in $results" >&2
