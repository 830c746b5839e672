#!/usr/bin/env bash
# fix sector/periodic (angular periodic faces) on tiny decks, against what the faces must not
# change: a pair across a face follows the same law and history as the same pair away from the
# faces; a contact keeps its history when its grains are remapped; a gas conserves the angular
# momentum about the axis to rounding and its energy to the integrator's accuracy while crossing
# the faces; a restart continues bit for bit; 1 and 2 ranks agree; bad input is refused naming
# it. Usage: sector-checks.sh WORKDIR (LMP and LAMMPS_PLUGIN_PATH set; SPLITBOTTOM_BUILD_DIR for
# the MPI launcher).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/../../.." && pwd)
work=${1:?work folder}
source "$root/tools/toolchain.sh"
need_lmp
rm -rf "$work" && mkdir -p "$work" && cd "$work"
status=0
fail() { echo "FAIL: $*" >&2; status=1; }
lmp() { # lmp RANKS DECK OUT [-var ...]
  local n=$1 deck=$2 out=$3 mpi
  shift 3
  mapfile -t mpi < <(mpi_launcher "$n")
  "${mpi[@]}" "$LMP" -nocite -log none -in "$here/$deck" "$@" >"$out" 2>&1 ||
    { fail "$deck $* failed: $(grep -m1 ERROR "$out" || tail -n 3 "$out")"; return 1; }
}
samples() { grep '^SAMPLE' "$1" | cut -d' ' -f2-; }
# same FILE1 FILE2 WHAT: every number of the samples within 1e-9 relative (forces to 1e-13 N)
same() {
  paste -d' ' <(samples "$1") <(samples "$2") | awk -v what="$3" '
    { n = NF / 2; if (n != int(n) || NF == 0) { print what ": sample lines differ in shape"; bad = 1; exit }
      for (k = 1; k <= n; k++) { a = $k; b = $(k + n); d = a - b; if (d < 0) d = -d; s = (a < 0 ? -a : a)
        if (d > 1e-9 * s + 1e-13) { printf "%s: step %s column %d: %s against %s\n", what, $1, k, a, b; bad = 1; exit } } }
    END { exit bad }' || fail "$3"
}
[[ -f $LAMMPS_PLUGIN_PATH/ludingplugin.so ]] || { echo "no plugin in $LAMMPS_PLUGIN_PATH" >&2; exit 2; }

# 1. a pair across the face theta = 0 against the same pair at the sector's middle
lmp 1 in.two-grains face.txt -var place face && lmp 1 in.two-grains middle.txt -var place middle && {
  same face.txt middle.txt "the pair across the face against the pair at the middle"
  for b in 1 2 4; do
    [[ -n $(samples face.txt | awk -v b=$b '$6 == b') ]] || fail "the path never reached branch $b"
  done
  grep -q '^IMAGES 2 REMAPS 1$' face.txt || fail "across the face: $(grep IMAGES face.txt) (want 2 images, 1 remap)"
  grep -q '^IMAGES 0 REMAPS 0$' middle.txt || fail "at the middle: $(grep IMAGES middle.txt) (want none)"
}
# ... and on two ranks, where the two grains and their images live on different ranks
lmp 2 in.two-grains face2.txt -var place face && same face.txt face2.txt "the pair across the face on 2 ranks against 1"

# 2. a loaded pair on its unloading branch turned rigidly through the face theta = 2 pi / N
lmp 1 in.two-grains cross.txt -var place middle -var phase crossing && {
  grep -q '^IMAGES 0 REMAPS 2$' cross.txt || fail "the turn: $(grep IMAGES cross.txt) (want each grain remapped once)"
  samples cross.txt | awk '$1 >= 24800 { if (!n++) { f = $4; b = $6; d = $8 }
      if ($6 != b || $7 != b) { print "branch " $6 " at step " $1 ", was " b; bad = 1; exit }
      r = ($4 - f) / f; if (r < 0) r = -r; s = ($5 - f) / f; if (s < 0) s = -s
      if (r > 1e-9 || s > 1e-9) { print "force " $4 " " $5 " at step " $1 ", was " f; bad = 1; exit }
      if ($8 != d || $9 != d) { print "delta_max " $8 " at step " $1 ", was " d; bad = 1; exit } }
    END { if (n < 300) { print "only " n " samples"; bad = 1 }; if (b != 2) { print "not on the unloading branch: " b; bad = 1 }; exit bad }' ||
    fail "the contact turned through the face lost its force or history"
}

# 3. a gas crossing the faces: Lz to rounding, the energy to the integrator's accuracy
lmp 1 in.gas gas50.txt -var dt_frac 50 -var nsteps 40000 && cp final.txt final.one &&
  lmp 1 in.gas gas100.txt -var dt_frac 100 -var nsteps 80000 && {
  for f in gas50.txt gas100.txt; do
    samples "$f" | awk 'NR == 1 { l = $2 } { d = ($2 - l) / l; if (d < 0) d = -d; if (d > m) m = d }
      END { if (m > 1e-11) { print "Lz drifts by " m " (relative)"; exit 1 } }' || fail "$f: Lz not conserved"
    remaps=$(sed -n 's/^ATOMS [0-9]* REMAPS \([0-9]*\)$/\1/p' "$f")
    [[ ${remaps:-0} -ge 30 ]] || fail "$f: only ${remaps:-0} remaps"
  done
  # the kinetic energy between two samples without any contact changes only through collisions:
  # its rms change per such interval is the integrator's error, which halves with dt
  rms() { samples "$1" | awk '$4 == 0 && $5 < 0 { if (p != "" && $3 != p) { d = ($3 - p) / p; s += d * d; n++ }; p = $3 }
      END { if (n < 20) print "nan"; else printf "%.6e\n", sqrt(s / n) }'; }
  r50=$(rms gas50.txt) r100=$(rms gas100.txt)
  awk -v a="$r50" -v b="$r100" 'BEGIN { r = b / a; exit !(a + 0 > 0 && a < 1e-4 && r > 0.3 && r < 0.7) }' ||
    fail "the energy error per collision is $r50 at t_c/50 and $r100 at t_c/100: not the integrator's (small, halving with dt)"
}

# 4. a restart between two halves continues bit for bit
lmp 1 in.gas write.txt -var stage write && lmp 1 in.gas read.txt -var stage read &&
  { cmp -s final.txt final.one || fail "the gas continued from its restart file differs from the run in one go"; }
grep -q 'REMAPS [1-9]' read.txt || fail "no grain crossed a face after the restart"

# 5. the gas on two ranks
lmp 2 in.gas gas2.txt -var dt_frac 50 -var nsteps 40000 && {
  paste -d' ' <(tail -n +10 final.one) <(tail -n +10 final.txt) | awk '
    { for (k = 2; k <= 4; k++) { d = $k - $(k + 10); if (d < 0) d = -d; if (d > m) m = d } }
    END { if (NR != 30 || m > 1e-12) { print "positions differ by " m " m over " NR " grains"; exit 1 } }' ||
    fail "the gas on 2 ranks differs from 1 rank"
}

# 6. bad input, refused naming it
refused() { # refused WHAT EXPECTED DECK [-var ...]
  local what=$1 expect=$2 deck=$3 out
  shift 3
  out=$("$LMP" -nocite -log none -in "$here/$deck" "$@" 2>&1) && { fail "$what was accepted"; return; }
  grep -qF -- "$expect" <<<"$out" || fail "$what: the error does not say '$expect': $(grep -m1 ERROR <<<"$out")"
}
refused "N = 1" "N = '1' must be an integer of 2 or more" in.two-grains -var sectors 1
refused "N = 0" "N = '0' must be an integer of 2 or more" in.two-grains -var sectors 0
refused "N = 2.5" "N = '2.5' must be an integer" in.two-grains -var sectors 2.5
refused "N = four" "N = 'four'" in.two-grains -var sectors four
refused "a thin sector" "sector of N = 60" in.gas -var sectors 60
# the same deck with newton on, and with a tangential spring (a vector history)
sed 's/^newton          off$/newton          on/' "$here/in.two-grains" >newton-on.lmp
sed 's/linear_nohistory 0 0/linear_history 28.57 0 0.01/' "$here/in.two-grains" >spring.lmp
out=$("$LMP" -nocite -log none -in newton-on.lmp 2>&1) && fail "newton on was accepted" ||
  grep -qF "needs 'newton off'" <<<"$out" || fail "newton on: $(grep -m1 ERROR <<<"$out")"
out=$("$LMP" -nocite -log none -in spring.lmp 2>&1) && fail "a tangential spring was accepted" ||
  grep -qF "keeps a tangential, rolling or twisting history" <<<"$out" || fail "a spring: $(grep -m1 ERROR <<<"$out")"

[[ $status -eq 0 ]] && echo "sector checks: all passed"
exit "$status"
