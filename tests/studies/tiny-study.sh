#!/usr/bin/env bash
# A tiny study run for real by studies/run-study: two reference packings (seeds 1 and 2), a
# variant on the first's packing (of:), a second analysis of the first's runs (runs: with an
# analysis option) and a kc added to the variant's runs (runs: without options: its kc = 0 is
# linked). Checks what each row made, the comparison table, and that a second call runs and
# analyses nothing. Usage: tiny-study.sh WORKDIR (LMP, SBTOOL, LAMMPS_PLUGIN_PATH set).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
work=${1:?work folder}
rm -rf "$work" && mkdir -p "$work/study"
cat >"$work/study/study.txt" <<'MANIFEST'
scene: tiny
np: 1
kcs: 0 50
ref-a   ref  -     own         -      seed=1
ref-b   ref  -     own         -      seed=2
var-a   var  -     of:ref-a    ref-a  speedup=8
again   var  -     runs:ref-a  ref-a  seed=1 @zmax@0=0.8
more    var  0,25  runs:var-a  ref-a  speedup=8
MANIFEST
status=0
fail() { echo "FAIL: $*" >&2; status=1; }
run() { "$root/studies/run-study" "$work/study" --runs "$work/runs" --side-by-side "$@"; }
run >"$work/first.log" 2>&1 || { cat "$work/first.log" >&2; fail "the first call failed"; exit 1; }
res=$work/study/results
# of:ROW: the variant sheared the reference's packing, with its own knob
for kc in 0 50; do
  p_ref=$(sed -n 's/^packing=//p' "$res/ref-a/kc$kc/scene.env")
  p_var=$(sed -n 's/^packing=//p' "$res/var-a/kc$kc/scene.env")
  [[ -n $p_ref && $p_ref == "$p_var" ]] || fail "var-a kc=$kc sheared '$p_var', not ref-a's '$p_ref'"
  grep -qx 'speedup=8' "$res/var-a/kc$kc/scene.env" || fail "var-a kc=$kc: no speedup=8 in its scene.env"
done
p_b=$(sed -n 's/^packing=//p' "$res/ref-b/kc0/scene.env")
[[ $p_b != "$(sed -n 's/^packing=//p' "$res/ref-a/kc0/scene.env")" ]] || fail "ref-b shares ref-a's packing"
# runs:ROW with an option: ref-a's runs analysed again, to z/H 0.8 at kc = 0 only
grep -q 'z/H range \[0.1, 0.8\]' "$res/again/kc0/fit.txt" || fail "again/kc0 was not fitted to z/H 0.8"
grep -q 'z/H range \[0.1, 0.9\]' "$res/again/kc50/fit.txt" || fail "again/kc50 was not fitted to the default 0.9"
grep -q 'z/H range \[0.1, 0.9\]' "$res/ref-a/kc0/fit.txt" || fail "ref-a/kc0 was not fitted to the default 0.9"
[[ ! -e $work/runs/again ]] || fail "again ran shears of its own"
[[ ! -f $res/again/kc0/windows.csv ]] || fail "again repeats its source's windows"
# runs:ROW without options: kc = 0 is the variant's analysis, linked; kc = 25 ran in its folder
[[ -L $res/more/kc0 && $(readlink "$res/more/kc0") == ../var-a/kc0 ]] || fail "more/kc0 is not a link to var-a/kc0"
[[ -f $work/runs/var-a/tiny/kc25/scene.env && -f $res/more/kc25/fit.json ]] || fail "more's kc = 25 was not run in var-a's folder"
[[ -f $res/ref-a/kc0/windows.csv ]] || fail "ref-a/kc0 has no windows"
# the comparison: both references, every variant, as run-study's command says
for r in ref-a ref-b var-a again; do grep -q "^| $r |" "$res/compare.md" || fail "compare.md has no row $r"; done
grep -q '^| reference (mean ± sd, n) |.*(2)' "$res/compare.md" || fail "compare.md has no reference row over two packings"
[[ $(cat "$res/command.txt") == "studies/run-study study --np 1" ]] || fail "command.txt: $(cat "$res/command.txt")"
# a second call: everything is done
cp "$res/compare.md" "$work/compare.first.md"
run >"$work/second.log" 2>&1 || fail "the second call failed: $(cat "$work/second.log")"
! grep -q 'run-scene: \(filling\|shearing\)' "$work/second.log" || fail "the second call ran: $(grep run-scene "$work/second.log")"
[[ $(grep -c 'analysis up to date' "$work/second.log") -eq 9 ]] || fail "the second call analysed again: $(cat "$work/second.log")"
cmp -s "$res/compare.md" "$work/compare.first.md" || fail "the second call changed compare.md"
[[ $status -eq 0 ]] && echo "tiny study: all passed"
exit "$status"
