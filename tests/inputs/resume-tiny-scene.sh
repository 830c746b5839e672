#!/usr/bin/env bash
# An interrupted shear continues from its last restart file: run the tiny scene in two segments
# (--var segment_angle) and compare with the same run in one go, with a newer restart file cut
# short (a run killed while writing it) in the way. And a bad knob stops run-scene before
# anything runs, --packing shears a given packing without filling again, and --extend continues a
# finished run to a larger angle as if it had been run in one go.
#
#   SBTOOL=... resume-tiny-scene.sh <inputs/run-scene> <folder with packings/ of the tiny scene> <work folder>
set -euo pipefail
run_scene=$1 packings=$2/packings work=$3
rm -rf "$work"
mkdir -p "$work/one" "$work/two"
cp -r "$packings" "$work/one/" && cp -r "$packings" "$work/two/"
# restart files every 0.03 rad, not a whole number of the tiny scene's 0.025 rad profile blocks:
# the shear rounds them to block ends, or the resumed run would lose the block it began inside
knobs=(--scene tiny --kc 10 --np 1 --var angle=0.05 --var restart_every=0.03
  --var snapshot_every=0.025)
fail() { echo "FAIL: $*" >&2; exit 1; }

# a bad shear knob stops before the fill (and names the value)
status=0
"$run_scene" --scene tiny --var speedup=-2 --out "$work/bad" >"$work/bad.txt" 2>&1 || status=$?
[[ $status -eq 2 ]] || fail "speedup = -2: exit $status, not 2"
grep -q 'speedup = -2 must be > 0' "$work/bad.txt" || fail "speedup = -2 not named: $(cat "$work/bad.txt")"
[[ ! -e $work/bad ]] || fail "speedup = -2: something was written"
status=0
"$run_scene" --scene tiny --var normal_model=hooke --out "$work/bad" >"$work/bad.txt" 2>&1 || status=$?
[[ $status -eq 2 ]] || fail "normal_model = hooke: exit $status, not 2"
grep -q "normal_model = hooke must be luding or luding/fn" "$work/bad.txt" ||
  fail "normal_model = hooke not named: $(cat "$work/bad.txt")"
[[ ! -e $work/bad ]] || fail "normal_model = hooke: something was written"
status=0
"$run_scene" --scene tiny --var tangential=sticky --out "$work/bad" >"$work/bad.txt" 2>&1 || status=$?
[[ $status -eq 2 ]] || fail "tangential = sticky: exit $status, not 2"
grep -q "tangential = sticky must be viscous or spring" "$work/bad.txt" ||
  fail "tangential = sticky not named: $(cat "$work/bad.txt")"
status=0
"$run_scene" --scene tiny --preset rough --out "$work/bad" >"$work/bad.txt" 2>&1 || status=$?
[[ $status -eq 2 ]] && grep -q "unknown --preset 'rough'" "$work/bad.txt" ||
  fail "--preset rough: exit $status, $(cat "$work/bad.txt")"
[[ ! -e $work/bad ]] || fail "a bad tangential model or preset: something was written"

# --packing shears a given packing: a missing one is named and nothing is written; a knob that
# would make a new fill (mu) reaches the shear, while the fill is not made again; so does the
# friction limit (normal_model, a shear knob)
status=0
"$run_scene" --scene tiny --packing "$work/none.restart" --out "$work/nopk" >"$work/nopk.txt" 2>&1 || status=$?
[[ $status -eq 2 ]] || fail "--packing of a missing file: exit $status, not 2"
grep -q -- "--packing $work/none.restart: no such file" "$work/nopk.txt" || fail "missing packing not named: $(cat "$work/nopk.txt")"
[[ ! -e $work/nopk ]] || fail "missing packing: something was written"
given=$(ls "$packings"/*.restart | head -n 1)
"$run_scene" --scene tiny --kc 0 --np 1 --var angle=0.01 --var snapshot_every=0.01 --var mu=0.02 \
  --var normal_model=luding/fn --packing "$given" --out "$work/pk" >"$work/pk.txt" 2>&1 || { cat "$work/pk.txt"; fail "--packing run"; }
[[ -z $(ls "$work/pk/packings" 2>/dev/null) ]] || fail "--packing: a new fill was made"
grep -q "filling" "$work/pk.txt" && fail "--packing: run-scene filled the cell"
grep -qx "packing=$given" "$work/pk/tiny/kc0/scene.env" || fail "scene.env does not name the given packing"
grep -qx "mu=0.02" "$work/pk/tiny/kc0/scene.env" || fail "scene.env does not record mu = 0.02"
grep -q "^pair_coeff .*linear_nohistory [0-9.e+-]* 0.02$" "$work/pk/tiny/kc0/log.0.lammps" ||
  fail "the shear did not use a viscous tangential force with mu = 0.02"
grep -q "^pair_coeff * \* \* luding/fn " "$work/pk/tiny/kc0/log.0.lammps" || fail "the shear did not use luding/fn"
grep -qx "normal_model=luding/fn" "$work/pk/tiny/kc0/scene.env" || fail "scene.env does not record luding/fn"

# an unfinished run of a given packing and a packing are keyed by every file of their stage,
# defaults included: a changed default starts a new run, where it would have continued the old
# one with other physics, and a changed deck makes a new packing
copy=$work/decks
mkdir -p "$copy"
cp -r "$(dirname "$run_scene")" "$copy/inputs"
ln -s "$(cd "$(dirname "$run_scene")/.." && pwd)/tools" "$copy/tools"
decks=$copy/inputs/split-bottom
key() { "$1" "${knobs[@]}" --packing "$given" --out "$work/keys" --partial-path; }
pk() { "$1" --scene tiny --out "$work/keys" --packing-path; }
before=$(key "$copy/inputs/run-scene") pk_before=$(pk "$copy/inputs/run-scene")
[[ $before == "$(key "$run_scene")" ]] || fail "a copy of the decks keys the run otherwise"
[[ $pk_before == "$(pk "$run_scene")" ]] || fail "a copy of the decks keys the packing otherwise"
sed -i 's/^\(variable floor_k *index\) [0-9.]* /\1 1234.5 /' "$decks/parameters.lmp"
grep -q '^variable floor_k *index 1234.5 ' "$decks/parameters.lmp" ||
  fail "the test could not change the default of floor_k"
after=$(key "$copy/inputs/run-scene")
[[ $after != "$before" ]] || fail "a changed default of parameters.lmp keeps the run's key"
echo "# changed" >>"$decks/timestep.lmp"
[[ $(key "$copy/inputs/run-scene") != "$after" ]] || fail "a changed timestep.lmp keeps the run's key"
pk_after=$(pk "$copy/inputs/run-scene")
echo "# changed" >>"$decks/cut-to-count.lmp"
[[ $(pk "$copy/inputs/run-scene") != "$pk_after" ]] || fail "a changed cut-to-count.lmp keeps the packing's key"
pk_after=$(pk "$copy/inputs/run-scene")
echo "# changed" >>"$decks/glue.lmp"
[[ $(pk "$copy/inputs/run-scene") != "$pk_after" ]] || fail "a changed glue.lmp keeps the packing's key"
[[ ! -e $work/keys ]] || fail "--partial-path or --packing-path wrote something"
# the run's parameter file says what ran
params=$work/pk/tiny/kc0/parameters.txt
for line in law.normal_model=luding/fn law.tangential=viscous law.mu=0.02 law.kp_N_per_m=500 \
  law.kt_N_per_m=none cell.floor_stiffness_N_per_m=5000; do
  grep -qx "$line" "$params" || fail "parameters.txt has no line $line: $(cat "$params")"
done
grep -q '^grains.mobile=[1-9][0-9]*$' "$params" || fail "parameters.txt: no mobile grain count"

"$run_scene" "${knobs[@]}" --out "$work/one" >"$work/one.txt" 2>&1 || { cat "$work/one.txt"; fail "reference run"; }
status=0
"$run_scene" "${knobs[@]}" --var segment_angle=0.025 --out "$work/two" >"$work/two-1.txt" 2>&1 || status=$?
[[ $status -eq 3 ]] || { cat "$work/two-1.txt"; fail "first segment exited $status, not 3 (unfinished)"; }
[[ ! -e $work/two/tiny/kc10 ]] || fail "an unfinished run was moved into place"
partial=$(ls -d "$work"/two/tiny/.kc10-*.partial)
ls "$partial"/shear.*.restart >/dev/null || fail "no restart file in $partial"
# an unfinished run is analysed as far as it got
grep -qx 'shear_finished=0' "$partial/scene.env" || fail "no scene.env with shear_finished=0 in $partial"
"${SBTOOL:?}" windows --run "$partial" --every 0.025 >"$work/two-windows.txt" 2>&1 ||
  { cat "$work/two-windows.txt"; fail "sbtool windows on the unfinished run"; }
[[ $(awk 'NR > 2 && NF == 0 { exit } NR > 2 { n++; to = $2 } END { print n, to }' "$work/two-windows.txt") == "1 0.025" ]] ||
  fail "sbtool windows on the unfinished run: not one window up to 0.025 rad: $(cat "$work/two-windows.txt")"
good=$(ls "$partial" | sed -n 's/^shear\.\([0-9]*\)\.restart$/\1/p' | sort -n | tail -n 1)
head -c 20000 "$partial/shear.$good.restart" >"$partial/shear.$((good * 2)).restart"
# and a segment was killed after it: it started 7 s before the restart file that is resumed from
echo "$(($(stat -c %Y "$partial/shear.$good.restart") - 7))" >"$partial/segment.start"
"$run_scene" "${knobs[@]}" --var segment_angle=0.025 --out "$work/two" >"$work/two-2.txt" 2>&1 ||
  { cat "$work/two-2.txt"; fail "second segment"; }
grep -q "continuing the tiny run with kc = 10 from step $good " "$work/two-2.txt" ||
  fail "did not continue from step $good: $(grep continuing "$work/two-2.txt")"
grep -q "shear.$((good * 2)).restart cannot be read" "$work/two-2.txt" || fail "the cut restart file was not reported"
a=$work/one/tiny/kc10 b=$work/two/tiny/kc10
grep -qx 'shear_segments=3' "$b/scene.env" && grep -qx 'shear_finished=1' "$b/scene.env" ||
  fail "scene.env does not count three segments (one killed), finished: $(cat "$b/scene.env")"
grep -qx '7 interrupted' "$b/segments.txt" || fail "the killed segment's 7 s are not counted: $(cat "$b/segments.txt")"
[[ ! -e $b/segment.start ]] || fail "segment.start was left behind"
[[ ! -e $partial ]] || fail "the partial folder was left behind"
ls "$b"/shear.*.restart >/dev/null 2>&1 && fail "intermediate restart files were left behind"

# the state at the step where the run was cut is the same, bit for bit
step=$(ls "$b" | sed -n 's/^log\.\([1-9][0-9]*\)\.lammps$/\1/p')
[[ -n $step ]] || fail "no log of the continued segment"
cmp "$a/particles.$step.dump" "$b/particles.$step.dump" || fail "particles differ at step $step"
# the velocity profiles have the same blocks, in time order, once each
blocks() { awk 'NR > 3 && NF == 3 { print $1 }' "$1/omega_rz.txt"; }
[[ $(blocks "$a") == "$(blocks "$b")" ]] || fail "profile blocks differ: $(blocks "$a" | xargs) vs $(blocks "$b" | xargs)"
[[ $(blocks "$b" | sort -n -u | wc -l) -eq $(blocks "$b" | wc -l) ]] || fail "repeated profile blocks"
[[ $(blocks "$b" | wc -l) -ge 2 ]] || fail "too few profile blocks"
# no grain lost, the last snapshot is at the end of the run
last=$(ls "$a" | sed -n 's/^particles\.\([0-9]*\)\.dump$/\1/p' | sort -n | tail -n 1)
n() { sed -n '4p' "$1/particles.$last.dump"; }
[[ $(n "$a") -eq $(n "$b") ]] || fail "atom counts differ at step $last"
echo "resumed at step $step; $(blocks "$b" | wc -l) profile blocks as in one go; $(n "$b") grains"

# --extend continues a finished run to a larger angle. A changed knob or an angle not beyond the
# run's is refused before anything is written. The extension has the profile blocks and snapshots
# of a run made in one go to that angle, the rotating wall where that run has it, and leaves the
# run it extends as it was.
sums() { (cd "$1" && find . -type f -exec md5sum {} + | sort); }
before=$(sums "$a")
status=0
"$run_scene" "${knobs[@]}" --var angle=0.075 --var mu=0.02 --extend "$a" --out "$work/extbad" \
  >"$work/extbad.txt" 2>&1 || status=$?
[[ $status -eq 2 ]] && grep -q '^> mu=0.02$' "$work/extbad.txt" ||
  fail "--extend with mu = 0.02: exit $status, $(cat "$work/extbad.txt")"
status=0
"$run_scene" "${knobs[@]}" --extend "$a" --out "$work/extbad" >"$work/extbad.txt" 2>&1 || status=$?
[[ $status -eq 2 ]] && grep -q 'angle = 0.05 rad is not beyond its 0.05 rad' "$work/extbad.txt" ||
  fail "--extend to the same angle: exit $status, $(cat "$work/extbad.txt")"
[[ ! -e $work/extbad ]] || fail "a refused --extend wrote something"
"$run_scene" "${knobs[@]}" --var angle=0.075 --extend "$a" --out "$work/ext" >"$work/ext.txt" 2>&1 ||
  { cat "$work/ext.txt"; fail "--extend"; }
mkdir -p "$work/long" && cp -r "$packings" "$work/long/"
"$run_scene" "${knobs[@]}" --var angle=0.075 --out "$work/long" >"$work/long.txt" 2>&1 ||
  { cat "$work/long.txt"; fail "the run in one go to 0.075 rad"; }
c=$work/ext/tiny/kc10 d=$work/long/tiny/kc10
from=$(sed -n 's/^drive\.steps=//p' "$a/parameters.txt")
grep -q "extending $a (0.05 rad, step $from) to 0.075 rad" "$work/ext.txt" && [[ -f $c/log.$from.lammps ]] ||
  fail "the extension did not continue from step $from: $(cat "$work/ext.txt")"
[[ $(sums "$a") == "$before" ]] || fail "--extend changed the run it extends"
grep -qx 'angle=0.075' "$c/scene.env" && grep -qx 'shear_segments=2' "$c/scene.env" ||
  fail "scene.env of the extension: $(cat "$c/scene.env")"
[[ $(blocks "$c") == "$(blocks "$d")" ]] || fail "profile blocks differ: $(blocks "$c" | xargs) vs $(blocks "$d" | xargs)"
snaps() { ls "$1" | sed -n 's/^particles\.\([0-9]*\)\.dump$/\1/p' | sort -n | xargs; }
[[ $(snaps "$c") == "$(snaps "$d")" ]] || fail "snapshots differ: $(snaps "$c") vs $(snaps "$d")"
last=$(snaps "$d" | awk '{ print $NF }')
[[ $(n "$c") -eq $(n "$d") ]] || fail "atom counts differ at step $last"
# the wall is driven by time alone: the extension's is where the run in one go has it
walls() { awk 'NR > 9 && $2 == 3 { print $1, $5, $6, $7 }' "$1/particles.$last.dump"; }
shift_m=$(paste <(walls "$c") <(walls "$d") | awk '$1 != $5 { print "ids"; exit }
  { for (i = 2; i <= 4; i++) { e = $i - $(i + 4); if (e < 0) e = -e; if (e > m) m = e } } END { print m + 0 }')
awk -v m="$shift_m" 'BEGIN { exit !(m < 1e-9) }' || fail "the rotating wall differs by $shift_m m at step $last"
[[ $(walls "$c" | wc -l) -gt 100 ]] || fail "too few rotating grains in the snapshot"
# the analysis reads the extension as one run of 0.075 rad
"${SBTOOL:?}" windows --run "$c" --every 0.025 >"$work/ext-windows.txt" 2>&1 ||
  { cat "$work/ext-windows.txt"; fail "sbtool windows on the extension"; }
[[ $(awk 'NR > 2 && NF == 0 { exit } NR > 2 { n++; to = $2 } END { print n, to }' "$work/ext-windows.txt") == "3 0.075" ]] ||
  fail "sbtool windows: not three windows up to 0.075 rad: $(cat "$work/ext-windows.txt")"
echo "extended to 0.075 rad: $(blocks "$c" | wc -l) profile blocks, snapshots at $(snaps "$c"), wall as in one go"
