#!/usr/bin/env bash
# The screening study of the paper-parameter issue at half scale: one knob at a time away from the
# paper's set (kp = 500 N/m, viscous tangential force, friction limit mu |f_n|; dt = t_c/12.5,
# rotation 4 x 2 pi 0.01 rad/s, 0.5 rad), at kc = 0 and kc = 50 N/m (Bo about 2.8 at this
# scale), with three independent packings of the reference set for the run-to-run scatter.
#
#   bench/screening.sh [--runs DIR] [--results DIR] [--np N] [--only "VARIANT ..."] [--list]
#                      [--no-run] [--side-by-side] [--segment-angle RAD]
#
# Variants (name: what differs from the reference, seed 4711):
#   ref-s4711 ref-s1 ref-s2   the reference set, packings filled with seeds 4711, 1 and 2
#   kp110                     kp = 110 N/m (a new fill: the fill's unloading branch changes)
#   kp110-s1 kp110-s2         the same on packings filled with seeds 1 and 2 (its scatter)
#   kp110-kc75-s1 kp110-kc75-s2
#                             kp = 110 at kc = 75 instead of 50 (Bo about 2.9, the reference's at
#                             kc = 50): the kp110 runs of that seed with a kc = 75 shear added
#   spring                    tangential spring kt = 2/7 k1 (the reference packing)
#   luding                    friction limit mu |f_n + kc delta| (the reference packing)
#   dt25                      dt = t_c/25
#   rate2                     rotation 2 x 2 pi 0.01 rad/s (2 times slower, 2 times the steps)
#   rate1                     rotation 2 pi 0.01 rad/s (4 times slower, 4 times the steps)
#   rate0.16                  rotation 0.01 rad/s, the paper's text (25 times the steps), on the
#                             decks' fill of seed 4711 (glue-full's packing, which is its pair)
#   rate0.16-s1 rate0.16-s2   the same on the decks' fills of seeds 1 and 2 (its scatter), paired
#                             with glue-full-s1 and glue-full-s2
#   rate1-s1 rate1-s2         rate1 on packings of seeds 1 and 2 (its scatter): the decks have
#                             changed since ref-s1 and ref-s2 were filled (the packings' keys
#                             differ; seed 1 now glues 1776 bottom grains, then 1777), so these
#                             are other packings of those seeds, and their pairs with ref-s<seed>
#                             carry the packing scatter of both, as kp110-s* do
#   long                      1.5 rad instead of 0.5
#   sparse-profile            the velocity profile sampled about 100 times per block (the decks'
#                             default now) instead of every 10 steps: the same trajectory
#   glue-sparse               glue-full's packing glued again with glue_keep = 0.355 (in.reglue:
#                             a third of the touching grains glued, the rest mobile; at full size
#                             2.98 % of the grains glued against 8.45 %, the paper's text: about 3 %)
#   glue-full                 the packing glue-sparse reglues, sheared as filled: its pair. The
#                             decks' fill of seed 4711 is no longer ref-s4711's packing (14884
#                             mobile grains, 1793 rotating; ref-s4711 14900, 1783)
#   glue-full-s1 glue-sparse-s1 glue-full-s2 glue-sparse-s2
#                             the same pair on the decks' fills of seeds 1 and 2 (its scatter)
#   stiff-floor               a floor of 5000 N/m under the mobile grains (the reference packing):
#                             holds the grains wedged into the glued bottom's gaps at the split
#   count                     the paper's mobile grain count, 4 x 34518 scaled by the cell's volume
#                             (n_mobile = 17259 at scale 1/2; a new fill, from a lattice of 1.6
#                             times the grains of a packing of height H)
#   fill-s4711 fill-s1 fill-s2
#                             packings of seeds 4711, 1 and 2 made by the decks' fill (dt =
#                             t_c/12.5, settled to 3e-3 sqrt(g d), cut at 3e-2) instead of the
#                             study's (t_c/25, 1e-3, cut at 1e-2); each paired with ref-s<seed>
#   base-floor-s4711 base-floor-s1 base-floor-s2
#                             the reference runs analysed with z and H from the floor
#                             instead of the top of the glued bottom layer (no new run)
#   range-s4711 range-s1 range-s2
#                             the reference runs fitted over the paper's z/H ranges (Table I:
#                             0.1-1 at Bo = 0, 0.1-0.6 above Bo = 2) instead of 0.1-0.9 (no new run)
# Resumable: a finished run (DIR/<variant>/half/kc<kc>/scene.env) is not run again, and an
# interrupted one continues from its last restart file; a finished run is analysed (with
# bench/analyse-run.sh, into RESULTS/<variant>/kc<kc>/) when its analysis is missing or older.
# A run that stopped at the end of a segment (--var segment_angle, exit 3), or any unfinished run
# with --no-run (which starts nothing), is analysed as far as it got, from its partial folder (its
# scene.env says shear_finished=0); the same command without --no-run continues it.
# --side-by-side runs a variant's kc at once, each on (np + 1) / 2 ranks: two 1-rank runs at once do a
# little more work than one 2-rank run (bench/results/mpi-speedup-half.txt: each of the pair
# costs 0.95 of a 1-rank run alone, 2 ranks give 1.95); the trajectories are another
# realization of the same runs, not the same digits.
# --segment-angle RAD: each run stops after at most RAD rad of rotation now (run-scene's
# segment_angle, exit 3) and is analysed as far as it got; the same command continues it.
# Then RESULTS/compare.md and compare.csv (sbtool compare: every variant against the mean and
# standard deviation of the ref-s* packings, and the variants on a reference packing as paired
# differences from that run, also against the rms of those of dt25 and long, which should change
# nothing: the scatter between realizations of one packing) and per run windows.txt/csv (sbtool
# windows: the approach to the steady state per 0.1 rad), and RESULTS/command.txt.
# Defaults: --runs out/screening, --results bench/results/screening. Exit 1 if a run failed.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
runs=$root/out/screening
results=$root/bench/results/screening
np=2
only=
no_run=
side_by_side=
segment=()
all_variants="ref-s4711 ref-s1 ref-s2 base-floor-s4711 base-floor-s1 base-floor-s2 range-s4711 range-s1 range-s2 spring luding dt25 kp110 kp110-s1 kp110-s2 kp110-kc75-s1 kp110-kc75-s2 rate2 rate1 long sparse-profile count stiff-floor fill-s4711 fill-s1 fill-s2 rate0.16 rate0.16-s1 rate0.16-s2 rate1-s1 rate1-s2 glue-full glue-sparse glue-full-s1 glue-sparse-s1 glue-full-s2 glue-sparse-s2"
while [[ $# -gt 0 ]]; do
  case $1 in
    --runs) runs=${2:?}; shift 2 ;;
    --results) results=${2:?}; shift 2 ;;
    --np) np=${2:?}; shift 2 ;;
    --only) only=${2:?}; shift 2 ;;
    --no-run) no_run=1; shift ;;
    --side-by-side) side_by_side=1; shift ;;
    --segment-angle) segment=(--var "segment_angle=${2:?}"); shift 2 ;;
    --list) echo "$all_variants"; exit 0 ;;
    *) echo "screening: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
runs=$(realpath -m "$runs") results=$(realpath -m "$results")
variants=${only:-$all_variants}
# the study's runs sample the profile every 10 steps, and its packings come from the fill of
# t_c/25 settled to 1e-3 sqrt(g d), and its floor is as soft as a grain (the decks' defaults
# when it was made)
study_fill=(--var fill_dt_frac=25 --var drop_skin=0.3 --var settle_tol=1e-3 --var cut_tol=1e-2)
base=(--scene half --np "$np" --var dt_frac=12.5 --var profile_nevery=10 --var floor_k=0 "${study_fill[@]}")

# the reference packing of a seed (4711 unless given): ref-s<seed>'s, shared by the variants
# that change only the shear
ref_packing() { "$root/inputs/run-scene" "${base[@]}" --var seed="${1:-4711}" --fill-only --out "$runs/ref-s${1:-4711}"; }

# a packing glued again by glue.lmp's rule with other knobs (in.reglue): the same grains in the
# same places, so that only the glued layer differs from the packing's own runs; named after its
# source (whose name is the fill's key), so that a new fill makes a new one
reglued_packing() { # <packing> <name> <lmp -var pairs ...>
  local src=$1 dst scale
  dst=$runs/$2/packings/$(basename "$src" .restart)-$2.restart
  shift 2
  if [[ ! -f $dst ]]; then
    mkdir -p "$(dirname "$dst")"
    # the scene's scale, from run-scene (its one home)
    scale=$("$root/inputs/run-scene" --scene half --describe | sed -n 's/^scale=//p')
    "$LMP" -nocite -log "${dst%.restart}.log" -screen none -in "$root/inputs/split-bottom/in.reglue" \
      -var deckdir "$root/inputs/split-bottom" -var scale "$scale" -var packing_in "$src" \
      -var packing "$dst" "$@" >&2 ||
      { echo "screening: in.reglue of $src failed (${dst%.restart}.log)" >&2; return 2; }
    grep "^GLUED" "${dst%.restart}.log" >&2
  fi
  echo "$dst"
}

knobs() {
  case $1 in
    ref-s*) echo "--var seed=${1#ref-s}" ;;
    kp110) echo "--var seed=4711 --var kp=110" ;;
    kp110-s*) echo "--var seed=${1#kp110-s} --var kp=110" ;;
    kp110-kc75-s*) echo "--var seed=${1#kp110-kc75-s} --var kp=110" ;;
    spring) echo "--packing $(ref_packing) --var tangential=spring" ;;
    luding) echo "--packing $(ref_packing) --var normal_model=luding" ;;
    dt25) echo "--packing $(ref_packing) --var dt_frac=25" ;;
    rate2) echo "--packing $(ref_packing) --var speedup=2" ;;
    rate1) echo "--packing $(ref_packing) --var speedup=1" ;;
    rate1-s*) echo "--packing $(ref_packing "${1#rate1-s}") --var speedup=1" ;;
    rate0.16*) s=${1#rate0.16} && echo "--packing $(ref_packing "${s#-s}") --var speedup=0.159154943091895" ;;
    long) echo "--packing $(ref_packing) --var angle=1.5" ;;
    sparse-profile) echo "--packing $(ref_packing) --var profile_nevery=0" ;;
    count) echo "--var seed=4711 --var n_mobile=17259 --var fill_excess=1.6" ;; # 1.25 makes 17189
    stiff-floor) echo "--packing $(ref_packing) --var floor_k=5000" ;;
    # glue-full and glue-sparse on seed 4711, glue-*-s<seed> on another
    glue-full*) s=${1#glue-full} && echo "--packing $(ref_packing "${s#-s}")" ;;
    glue-sparse*) s=${1#glue-sparse} && echo "--packing $(reglued_packing "$(ref_packing "${s#-s}")" "$1" -var glue_keep 0.355)" ;;
    base-floor-s*) echo "--var seed=${1#base-floor-s}" ;; # the ref-s* run itself, analysed differently
    range-s*) echo "--var seed=${1#range-s}" ;;
    fill-s*) echo "--var seed=${1#fill-s} --var fill_dt_frac=12.5 --var drop_skin=0.3 --var settle_tol=3e-3 --var cut_tol=3e-2" ;;
    *) echo "screening: unknown variant '$1' (--list)" >&2; return 2 ;;
  esac
}

# the analysis-only variants re-analyse a reference run: its variant's name (nothing for the others)
reanalysed() {
  case $1 in
    base-floor-s*) echo "ref-s${1#base-floor-s}" ;;
    range-s*) echo "ref-s${1#range-s}" ;;
  esac
}

# the run folder of a variant that adds a kc to another's runs (its kc = 0 is that variant's)
runs_of() {
  case $1 in
    kp110-kc75-s*) echo "kp110-s${1#kp110-kc75-s}" ;;
  esac
}
# the kc of a variant's runs
kcs_of() { case $1 in kp110-kc75-s*) echo "0 75" ;; *) echo "0 50" ;; esac; }

source "$root/tools/toolchain.sh"
need_sbtool
[[ -n $no_run ]] || need_lmp
sbtool=$SBTOOL
failed=0
for v in $variants; do
  k=$(knobs "$v") || exit 2
  runv=$(reanalysed "$v")
  [[ -n $runv ]] || runv=$(runs_of "$v")
  runv=${runv:-$v}
  # the runs first (side by side with --side-by-side), then their analyses
  ranks=$np
  [[ -z $side_by_side ]] || ranks=$(((np + 1) / 2))
  declare -A rc=()
  pids=()
  for kc in $(kcs_of "$v"); do
    run=$runs/$runv/half/kc$kc
    # done, or the kc = 0 run of the variant whose runs these are (linked below)
    [[ -f $run/scene.env || ($kc == 0 && -n $(runs_of "$v") && -d $results/$runv/kc0) ]] && continue
    rc[$kc]=3
    [[ -z $no_run ]] || continue
    # shellcheck disable=SC2086
    if [[ -n $side_by_side ]]; then
      "$root/inputs/run-scene" "${base[@]}" --np "$ranks" --kc "$kc" $k ${segment[@]+"${segment[@]}"} --out "$runs/$runv" &
      pids+=("$kc:$!")
    else
      rc[$kc]=0
      "$root/inputs/run-scene" "${base[@]}" --kc "$kc" $k ${segment[@]+"${segment[@]}"} --out "$runs/$runv" || rc[$kc]=$?
    fi
  done
  for p in ${pids[@]+"${pids[@]}"}; do
    rc[${p%%:*}]=0
    wait "${p#*:}" || rc[${p%%:*}]=$?
  done
  for kc in $(kcs_of "$v"); do
    case $v in
      base-floor-s*) analysis=(--base floor) ;;
      range-s*) analysis=(--zmax "$([[ $kc == 0 ]] && echo 1.0 || echo 0.6)") ;; # Bo 0 and 2.9
      *) analysis=() ;;
    esac
    run=$runs/$runv/half/kc$kc dest=$results/$v/kc$kc
    if [[ $kc == 0 && -n $(runs_of "$v") && -d $results/$runv/kc0 ]]; then
      # the same run as that variant's kc = 0: its analysis, linked
      mkdir -p "$results/$v" && ln -sfn "../$runv/kc0" "$dest"
      continue
    fi
    partial=
    if [[ -n ${rc[$kc]:-} && ${rc[$kc]} -eq 3 ]]; then
      # unfinished: analysed as far as it got, if it got anywhere
      # shellcheck disable=SC2086
      run=$("$root/inputs/run-scene" "${base[@]}" --kc "$kc" $k --out "$runs/$runv" --partial-path)
      [[ -f $run/scene.env ]] || continue
      partial=1
      echo "screening: $v kc = $kc unfinished, analysed as far as it got ($run)" >&2
    elif [[ -n ${rc[$kc]:-} && ${rc[$kc]} -ne 0 ]]; then
      echo "screening: $v kc = $kc failed" >&2
      failed=1
      continue
    fi
    if [[ ! -f $dest/fit.json || $run/scene.env -nt $dest/fit.json ]]; then
      "$here/analyse-run.sh" "$run" "$dest" ${analysis[@]+"${analysis[@]}"} || { echo "screening: analysis of $v kc = $kc failed" >&2; failed=1; }
      # the windows loop below takes finished runs only
      [[ -z $partial ]] || sbtool_windows "$run" "$dest" || true
    fi
  done
  unset rc
done
# the table of effects against the scatter of the reference packings (all variants analysed so far)
refs=() others=() paired=()
for d in "$results"/*/; do
  d=${d%/}
  [[ -d $d/kc0 ]] || continue
  v=$(basename "$d")
  case $v in ref-s*) refs+=(--reference "$d") ;; *) others+=(--in "$d") ;; esac
  # the variants on a reference run's packing, paired with that run (packing scatter drops out)
  r=$(reanalysed "$v")
  case $v in
    spring | luding | dt25 | rate2 | rate1 | long | sparse-profile | stiff-floor) r=ref-s4711 ;;
    rate0.16*) r=glue-full${v#rate0.16} ;; # the decks' fill of that seed at 4 x 2 pi 0.01 rad/s
    glue-sparse*) r=glue-full${v#glue-sparse} ;; # the same packing, glued as filled
    glue-full*) s=${v#glue-full} && s=${s#-s} && r=ref-s${s:-4711} ;; # another fill of that seed
    # kp enters the fill: not the same packing, but the reference's seed (pooled over seeds)
    kp110) r=ref-s4711 ;;
    kp110-s*) r=ref-s${v#kp110-s} ;;
    kp110-kc75-s*) r=ref-s${v#kp110-kc75-s} ;; # at about the reference's Bo
    fill-s*) r=ref-s${v#fill-s} ;; # another fill of the same seed
    rate1-s*) r=ref-s${v#rate1-s} ;;
  esac
  [[ -z $r ]] || paired+=(--paired "$v=$r")
done
if [[ ${#refs[@]} -ge 4 ]]; then
  # the variants that should change nothing give the scatter between realizations of a packing
  nulls=()
  for v in dt25 long; do [[ -d $results/$v/kc0 ]] && nulls+=(--null "$v"); done
  "$sbtool" compare "${refs[@]}" ${others[@]+"${others[@]}"} ${paired[@]+"${paired[@]}"} \
    ${nulls[@]+"${nulls[@]}"} \
    --markdown "$results/compare.md" \
    --csv "$results/compare.csv" >/dev/null
  for d in "$results"/*/kc*/; do
    v=$(basename "$(dirname "$d")")
    [[ -z $(reanalysed "$v") && ! -L ${d%/} ]] || continue # the same runs as another variant's
    runv=$(runs_of "$v")
    runv=${runv:-$v}
    # a committed study's runs need not be here: keep the windows of the runs that are not
    [[ -f $runs/$runv/half/$(basename "$d")/scene.env ]] || continue
    sbtool_windows "$runs/$runv/half/$(basename "$d")" "$d" || true
  done
fi
# the command that regenerates the whole study (finished runs are kept, so it only fills gaps)
echo "bench/screening.sh --runs $(realpath --relative-to="$root" "$runs") --np $np" >"$results/command.txt"
exit "$failed"
