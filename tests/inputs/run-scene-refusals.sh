#!/usr/bin/env bash
# run-scene refuses mistakes before anything runs or is written: a --var that is no knob of the
# decks (named, with the nearest knob), a name run-scene sets itself, and kc given twice with two
# values; a knob, --var kc=N alone, every name of --preset legacy and a knob new in the decks
# pass. Cheap modes only (--describe, --packing-path, --partial-path): seconds.
#
#   LMP=... LAMMPS_PLUGIN_PATH=... run-scene-refusals.sh <inputs/run-scene> <work folder>
set -euo pipefail
run_scene=$1 work=$2
rm -rf "$work"
mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

# refused RUN-SCENE TEXT ARGS...: exit 2, a message with TEXT, and no --out folder afterwards.
# Every refusal comes before lmp is needed: an lmp that does not exist is not reached (and a
# refusal that went missing fails here at once instead of filling and shearing).
refused() {
  local rs=$1 text=$2 status=0
  shift 2
  LMP=/nonexistent/lmp "$rs" --scene tiny --np 1 "$@" --out "$work/bad" >"$work/bad.txt" 2>&1 || status=$?
  [[ $status -eq 2 ]] || fail "$*: exit $status, not 2: $(cat "$work/bad.txt")"
  grep -q -F -- "$text" "$work/bad.txt" || fail "$*: no '$text' in: $(cat "$work/bad.txt")"
  [[ ! -e $work/bad ]] || fail "$*: something was written: $(find "$work/bad")"
}

# a misspelt knob, named with the knob it is near, in every mode; and with the real lmp
refused "$run_scene" "run-scene: --var spedup=2: no such knob in inputs/split-bottom (did you mean speedup?)" \
  --var spedup=2
status=0
"$run_scene" --scene tiny --np 1 --var spedup=2 --out "$work/bad" >"$work/bad.txt" 2>&1 || status=$?
[[ $status -eq 2 && ! -e $work/bad ]] && grep -q -- "--var spedup=2: no such knob" "$work/bad.txt" ||
  fail "--var spedup=2 with lmp: exit $status, $(cat "$work/bad.txt")"
refused "$run_scene" "--var spedup=2: no such knob" --var spedup=2 --fill-only
refused "$run_scene" "--var spedup=2: no such knob" --var spedup=2 --describe
refused "$run_scene" "--var spedup=2: no such knob" --kc 50 --var mu=0.02 --var spedup=2 --packing-path
refused "$run_scene" "--var zzqx=1: no such knob in inputs/split-bottom" --var zzqx=1
grep -q 'did you mean' "$work/bad.txt" && fail "zzqx: a far name got a suggestion: $(cat "$work/bad.txt")"
# a variable of the decks that is not an index variable is no knob either (-var cannot set it)
refused "$run_scene" "--var rot=1: no such knob" --var rot=1
# the names run-scene sets itself
refused "$run_scene" "--var packing=p.restart: packing is set by run-scene itself" --var packing=p.restart
refused "$run_scene" "resuming is set by run-scene itself" --var resuming=1
refused "$run_scene" "--var deckdir=.: deckdir is set by run-scene itself" --var deckdir=.
refused "$run_scene" "profile_file is set by run-scene itself" --var profile_file=x.txt

# kc given twice: both values named
refused "$run_scene" "kc given twice: --kc 0 and --var kc=50" --kc 0 --var kc=50
refused "$run_scene" "kc given twice: --var kc=50 and --var kc=25" --var kc=50 --var kc=25
refused "$run_scene" "kc given twice: --kc 10 and --kc 20" --kc 10 --kc 20
refused "$run_scene" "--var kc=lots: kc = 'lots' is not a non-negative number" --var kc=lots
# --var kc=N alone is --kc N (the folder says kc50), and the same value twice is kc once
partial() { "$run_scene" --scene tiny --np 1 "$@" --out "$work/ok" --partial-path; }
[[ $(partial --var kc=50) == "$(partial --kc 50)" ]] || fail "--var kc=50 keys the run otherwise than --kc 50"
[[ $(basename "$(partial --var kc=50)") == .kc50-*.partial ]] || fail "--var kc=50: $(partial --var kc=50)"
[[ $(partial --kc 50 --var kc=50) == "$(partial --kc 50)" ]] || fail "--kc 50 --var kc=50 is not kc = 50"

# a knob passes, in the cheap modes too
out=$("$run_scene" --scene tiny --var speedup=2 --describe) || fail "--var speedup=2 --describe: $out"
grep -qx 'scene=tiny' <<<"$out" || fail "--describe: $out"
pk=$("$run_scene" --scene tiny --np 1 --var speedup=2 --out "$work/ok" --packing-path) ||
  fail "--var speedup=2 --packing-path: $pk"
[[ $pk == "$work/ok/packings/tiny-"*.restart ]] || fail "--packing-path: $pk"
# speedup is a shear knob: the same packing as without it
[[ $pk == "$("$run_scene" --scene tiny --np 1 --out "$work/ok" --packing-path)" ]] ||
  fail "--var speedup=2 changed the packing"
# every name of --preset legacy is a knob, and a --var after it still is
"$run_scene" --scene tiny --np 1 --preset legacy --var seed=7 --out "$work/ok" --packing-path >"$work/legacy.txt" 2>&1 ||
  fail "--preset legacy refused: $(cat "$work/legacy.txt")"
for scene in tiny small half paper; do
  "$run_scene" --scene "$scene" --describe >/dev/null 2>"$work/scene.txt" || fail "--scene $scene: $(cat "$work/scene.txt")"
done
[[ ! -e $work/ok ]] || fail "--describe, --packing-path or --partial-path wrote something: $(find "$work/ok")"

# the knobs come from the decks: a copy of the inputs with a new index variable accepts it, and
# one whose deck lost a knob refuses it (and a preset that names it)
copy=$work/decks
mkdir -p "$copy"
cp -r "$(dirname "$run_scene")" "$copy/inputs"
ln -s "$(cd "$(dirname "$run_scene")/.." && pwd)/tools" "$copy/tools"
decks=$copy/inputs/split-bottom
refused "$copy/inputs/run-scene" "--var brand_new=3: no such knob" --var brand_new=3
echo "variable brand_new index 1  # a knob new in the decks" >>"$decks/glue.lmp"
"$copy/inputs/run-scene" --scene tiny --np 1 --var brand_new=3 --out "$work/ok" --packing-path >"$work/new.txt" 2>&1 ||
  fail "a knob new in glue.lmp is refused: $(cat "$work/new.txt")"
sed -i 's/^variable drop_skin .*$//' "$copy/inputs/split-bottom/in.fill"
refused "$copy/inputs/run-scene" "--var drop_skin=1: no such knob" --var drop_skin=1
refused "$copy/inputs/run-scene" "--preset legacy (drop_skin=0.3): no such knob" --preset legacy
[[ ! -e $work/ok ]] || fail "--packing-path wrote something: $(find "$work/ok")"
echo "refused: misspelt and run-scene's own names, kc twice; accepted: knobs, --preset legacy, a new knob"
