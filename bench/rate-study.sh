#!/usr/bin/env bash
# The rotation rate down to the paper's text (0.01 rad/s) on a scene small enough to afford it:
# the paper's set at kc = 0 and at a kc of Bo about 2.4-3.1, every rate on the same three
# packings, so that each rate's cohesion response has its own scatter. At half scale the two kc
# of one packing at 0.01 rad/s take about 2.6 hours here side by side (6.3 times the 1500 s of
# each 1x run, bench/results/screening/rate1-s*/kc*/scene.env); at scale 1/3 (the small scene)
# half an hour for 0.4 rad.
#
#   bench/rate-study.sh [--scene small] [--kc "0 33"] [--seeds "4711 1 2"]
#                       [--rates "2 1 0.159154943091895"] [--angle 0.4] [--np 2]
#                       [--runs DIR] [--results DIR] [--no-run]
#
# --rates: the speedups of the variants (the decks' `speedup`: the rotation in units of
# 2 pi 0.01 rad/s; 0.159154943091895 is 0.01 rad/s), besides the reference's 4 (the decks'
# default). Variant names: ref-s<seed> (speedup 4) and rate<speedup, 2 digits>-s<seed>, e.g.
# rate0.16-s1; each rate's runs are paired with the reference run on their packing, and the
# pairs pooled over the seeds (sbtool compare). kc = 33 N/m gives Bo 2.4-3.1 at scale 1/3
# (bench/results/rate-small/*/kc33/bond.txt).
# A variant's kc run side by side, each on np / (number of kc) ranks: two 1-rank runs at once do
# a little more work than one 2-rank run (bench/results/mpi-speedup-half.txt: each of the pair
# costs 0.95 of a 1-rank run alone, 2 ranks give 1.95).
# Every run writes a snapshot every 0.1 rad (the mean overlap per window).
# Resumable: a finished run (RUNS/<variant>/<scene>/kc<kc>/scene.env) is not run again, an
# interrupted one continues from its last restart file; a run is analysed (bench/analyse-run.sh
# into RESULTS/<variant>/kc<kc>/, and sbtool windows) when its analysis is missing or older.
# --no-run starts nothing: it analyses the finished runs and compares them.
# Then RESULTS/compare.md and compare.csv: sbtool compare, every variant against the mean and sd
# of the reference packings, and the pooled paired differences; RESULTS/command.txt.
# Defaults: --runs out/rate-<scene>, --results bench/results/rate-<scene>. Exit 1 if a run failed.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
no_run= scene=small kcs="0 33" seeds="4711 1 2" rates="2 1 0.159154943091895" angle=0.4 np=2 runs= results=
die() { echo "rate-study: $*" >&2; exit 2; }
args=("$@")
while [[ $# -gt 0 ]]; do
  case $1 in
    --scene) scene=${2:?}; shift 2 ;;
    --kc) kcs=${2:?}; shift 2 ;;
    --seeds) seeds=${2:?}; shift 2 ;;
    --rates) rates=${2:?}; shift 2 ;;
    --angle) angle=${2:?}; shift 2 ;;
    --np) np=${2:?}; shift 2 ;;
    --runs) runs=${2:?}; shift 2 ;;
    --results) results=${2:?}; shift 2 ;;
    --no-run) no_run=1; shift ;;
    *) die "unknown argument '$1'" ;;
  esac
done
number='^[0-9]*\.?[0-9]+$'
for x in $kcs $rates $angle; do [[ $x =~ $number ]] || die "'$x' is not a non-negative number"; done
for s in $seeds; do [[ $s =~ ^[0-9]+$ ]] || die "seed '$s' is not a positive integer"; done
[[ $np =~ ^[1-9][0-9]*$ ]] || die "--np '$np' is not a positive integer"
# lowest first: the response is the highest kc against the lowest, whatever order they came in
read -ra kc_list <<<"$(tr ' ' '\n' <<<"$kcs" | sort -g | tr '\n' ' ')"
read -ra seed_list <<<"$seeds"
[[ ${#kc_list[@]} -ge 2 ]] || die "--kc needs two or more values (the response is lowest to highest)"
[[ ${#seed_list[@]} -ge 2 ]] || die "--seeds needs two or more packings (the scatter)"
runs=$(realpath -m "${runs:-$root/out/rate-$scene}")
results=$(realpath -m "${results:-$root/bench/results/rate-$scene}")
mkdir -p "$runs" "$results"
source "$root/tools/toolchain.sh"
need_sbtool
sbtool=$SBTOOL

shear=(--scene "$scene" --var angle="$angle" --var snapshot_every=0.1)
packing_of() { "$root/inputs/run-scene" --scene "$scene" --np "$np" --var seed="$1" --fill-only --out "$runs"; }

name_of() { printf 'rate%.2g' "$1"; }
# variant name, seed, speedup: the references first, then the rates as given (fastest first)
variants=()
for s in "${seed_list[@]}"; do variants+=("ref-s$s:$s:4"); done
for r in $rates; do
  for s in "${seed_list[@]}"; do variants+=("$(name_of "$r")-s$s:$s:$r"); done
done

failed=0
for entry in "${variants[@]}"; do
  IFS=: read -r v seed speedup <<<"$entry"
  todo=()
  for kc in "${kc_list[@]}"; do [[ -n $no_run || -f $runs/$v/$scene/kc$kc/scene.env ]] || todo+=("$kc"); done
  if [[ ${#todo[@]} -gt 0 ]]; then
    packing=$(packing_of "$seed") || { echo "rate-study: the fill of seed $seed failed" >&2; exit 1; }
    ranks=$((np / ${#todo[@]}))
    ((ranks >= 1)) || ranks=1
    pids=()
    for kc in "${todo[@]}"; do
      "$root/inputs/run-scene" "${shear[@]}" --np "$ranks" --kc "$kc" --packing "$packing" \
        --var speedup="$speedup" --out "$runs/$v" >"$runs/$v-kc$kc.log" 2>&1 &
      pids+=($!)
    done
    for i in "${!pids[@]}"; do
      wait "${pids[$i]}" || { echo "rate-study: $v kc = ${todo[$i]} failed (see $runs/$v-kc${todo[$i]}.log)" >&2; failed=1; }
    done
  fi
  for kc in "${kc_list[@]}"; do
    run=$runs/$v/$scene/kc$kc dest=$results/$v/kc$kc
    [[ -f $run/scene.env ]] || continue
    if [[ ! -f $dest/fit.json || $run/scene.env -nt $dest/fit.json ]]; then
      "$here/analyse-run.sh" "$run" "$dest" || { echo "rate-study: analysis of $v kc = $kc failed" >&2; failed=1; continue; }
      sbtool_windows "$run" "$dest" || true
    fi
  done
done

# a variant counts once its lowest kc is analysed
low=kc${kc_list[0]}
refs=() others=() paired=()
for s in "${seed_list[@]}"; do [[ -d $results/ref-s$s/$low ]] && refs+=(--reference "$results/ref-s$s"); done
for r in $rates; do
  for s in "${seed_list[@]}"; do
    v=$(name_of "$r")-s$s
    [[ -d $results/$v/$low && -d $results/ref-s$s/$low ]] || continue
    others+=(--in "$results/$v") paired+=(--paired "$v=ref-s$s")
  done
done
if [[ ${#refs[@]} -ge 4 ]]; then
  "$sbtool" compare "${refs[@]}" ${others[@]+"${others[@]}"} ${paired[@]+"${paired[@]}"} \
    --markdown "$results/compare.md" --csv "$results/compare.csv" >/dev/null
fi
# the command that makes the whole study (--no-run left out: finished runs are kept)
{
  printf 'bench/rate-study.sh'
  for a in ${args[@]+"${args[@]}"}; do [[ $a == --no-run ]] || printf ' %q' "$a"; done
  echo
} >"$results/command.txt"
exit "$failed"
