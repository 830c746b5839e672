#!/usr/bin/env bash
# The studies' manifests and the driver's reading of them (nothing is run):
#  1. every committed studies/*/study.txt is valid and names every analysed folder of its results;
#  2. a bad manifest is refused (exit 2) with a message naming the bad value;
#  3. the plan of a fixture manifest fills, runs, links and analyses what its rows say.
# Usage: manifest-checks.sh WORKDIR
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=${1:?work folder}
rm -rf "$work" && mkdir -p "$work"
run_study=$root/studies/run-study
status=0
fail() { echo "FAIL: $*" >&2; status=1; }

# 1. the committed studies
n=0
for m in "$root"/studies/*/study.txt; do
  n=$((n + 1))
  "$run_study" "$(dirname "$m")" --check >/dev/null || fail "$m does not pass --check"
done
[[ $n -ge 3 ]] || fail "only $n committed studies found"

# 2. bad manifests: each is a good one with one line changed
good='scene: tiny
kcs: 0 5
ref-a  ref  -  own   -      seed=1
ref-b  ref  -  own   -      seed=2
var-a  var  -  of:ref-a  ref-a  kp=110'
refused() { # refused NAME EXPECTED-IN-MESSAGE MANIFEST-TEXT [driver args]
  local dir=$work/bad-$1 expect=$2 text=$3 rc=0
  shift 3
  mkdir -p "$dir"
  printf '%s\n' "$text" >"$dir/study.txt"
  "$run_study" "$dir" --check "$@" >"$dir/out.txt" 2>&1 || rc=$?
  [[ $rc -eq 2 ]] || { fail "bad manifest '$1' gave exit $rc, not 2: $(cat "$dir/out.txt")"; return; }
  grep -qF -- "$expect" "$dir/out.txt" || fail "bad manifest '$1': message does not name '$expect': $(cat "$dir/out.txt")"
}
refused role "role 'refx'" "${good/var-a  var/var-a  refx}"
refused kc "kc 'abc'" "${good/kcs: 0 5/kcs: 0 abc}"
refused pair "pair 'nosuch'" "${good/ref-a  kp=110/nosuch  kp=110}"
refused packing "names no row 'nosuch'" "${good/of:ref-a/of:nosuch}"
refused packing-kind "packing 'from:ref-a'" "${good/of:ref-a/from:ref-a}"
refused knob "'kp'" "${good/kp=110/kp}"
refused analysis "'@zmaxx=1'" "${good/kp=110/@zmaxx=1}"
refused setting "unknown setting 'scenery'" "${good/scene: tiny/scenery: tiny}"
refused null "a null row needs a pair" "${good/var-a  var  -  of:ref-a  ref-a/var-a  null  -  of:ref-a  -}"
refused twice "row 'ref-b' given twice" "$good
ref-b  ref  -  own  -  seed=3"
refused line ":5:" "${good/kp=110/kp}"
refused only "no row 'nosuch'" "$good" --only nosuch
# an analysed folder that no row names
mkdir -p "$work/bad-orphan/results/gone/kc0"
refused orphan "gone: analyses of no row" "$good"

# 3. the plan of a fixture
fixture=$work/fixture
mkdir -p "$fixture"
cat >"$fixture/study.txt" <<'MANIFEST'
scene: half
np: 2
kcs: 0 50
base: dt_frac=12.5
ref-a      ref   -     own                   -      seed=1
var-a      var   -     of:ref-a              ref-a  speedup=2
again-a    var   -     runs:ref-a            ref-a  seed=1 @zmax@0=1.0 @zmax@50=0.6 @base=floor
more-a     var   0,75  runs:var-a            ref-a  speedup=2
long-a     var   -     extend:ref-a          ref-a  seed=1 angle=1.5 @skip-angle=0.5
glue-a     var   -     reglue:ref-a:glue_keep=0.5,split_gap=1  ref-a  -
legacy-a   sweep 0     own                   -      scene=paper preset=legacy
MANIFEST
plan=$("$run_study" "$fixture" --plan --runs /runs --results /results 2>&1) || fail "--plan failed: $plan"
printf '%s\n' "$plan" >"$work/plan.txt"
expect() { grep -qxF -- "$1" <<<"$plan" || fail "the plan lacks: $1"; }
refuse() { ! grep -qF -- "$1" <<<"$plan" || fail "the plan has: $1"; }
expect 'fill ref-a: inputs/run-scene --scene half --np 2 --var dt_frac=12.5 --var seed=1 --fill-only --out /runs/ref-a'
expect 'run ref-a kc=0: inputs/run-scene --scene half --np 2 --var dt_frac=12.5 --var seed=1 --kc 0 --packing <packing of ref-a> --out /runs/ref-a'
# of:ROW shears that row's packing with its own knobs, into its own folder
expect 'run var-a kc=50: inputs/run-scene --scene half --np 2 --var dt_frac=12.5 --var speedup=2 --kc 50 --packing <packing of ref-a> --out /runs/var-a'
# runs:ROW analyses that row's runs with its own options, per kc
expect 'analyse again-a kc=0: studies/analyse-run /runs/ref-a/half/kc0 /results/again-a/kc0 --zmax 1.0 --base floor'
expect 'analyse again-a kc=50: studies/analyse-run /runs/ref-a/half/kc50 /results/again-a/kc50 --zmax 0.6 --base floor'
# ... and without options links the kc that row has, running only the new one in its folder
expect 'link more-a kc=0: var-a/kc0'
expect 'run more-a kc=75: inputs/run-scene --scene half --np 2 --var dt_frac=12.5 --var speedup=2 --kc 75 --packing <packing of ref-a> --out /runs/var-a'
refuse 'run more-a kc=0'
# extend:ROW continues that row's run of the same kc
expect 'run long-a kc=50: inputs/run-scene --scene half --np 2 --var dt_frac=12.5 --var seed=1 --var angle=1.5 --kc 50 --extend /runs/ref-a/half/kc50 --out /runs/long-a'
expect 'analyse long-a kc=50: studies/analyse-run /runs/long-a/half/kc50 /results/long-a/kc50 --skip-angle 0.5'
# reglue:ROW glues ROW's packing again with in.reglue's variables
expect 'reglue glue-a: in.reglue of <packing of ref-a> with -var glue_keep 0.5 -var split_gap 1'
expect 'run glue-a kc=0: inputs/run-scene --scene half --np 2 --var dt_frac=12.5 --kc 0 --packing <packing of glue-a> --out /runs/glue-a'
# scene= and preset= are run-scene's options, not deck knobs
expect 'run legacy-a kc=0: inputs/run-scene --scene paper --np 2 --preset legacy --var dt_frac=12.5 --kc 0 --packing <packing of legacy-a> --out /runs/legacy-a'
# --side-by-side shares the ranks between a row's kc
side=$("$run_study" "$fixture" --plan --side-by-side --only var-a --runs /runs --results /results 2>&1)
grep -qF 'run var-a kc=0: inputs/run-scene --scene half --np 1 ' <<<"$side" || fail "--side-by-side does not run each kc on 1 rank: $side"

[[ $status -eq 0 ]] && echo "manifest checks: all passed"
exit "$status"
