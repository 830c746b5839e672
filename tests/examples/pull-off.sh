#!/usr/bin/env bash
# Runs examples/pull-off in a temporary folder and checks its output against Luding's law in
# closed form, computed here independently of the plugin (the formulas of docs/luding.rst and of
# ReferenceLaw in tests/plugin/two_spheres.hpp):
#   delta* = kp/(kp-k1) phi_f a12,  m = min(delta_max, delta*),
#   k2 = k1 + (kp-k1) m/delta*,  delta0 = (1 - k1/k2) m,
#   f = k1 delta on virgin loading (delta = delta_max growing),
#   f = k2 (delta - delta0) on un/reloading, unless that is below -kc delta: then f = -kc delta,
#   f = 0 once the contact is open; pull-off force -kc (k2-k1)/(k2+kc) m.
# Also compares the output with the committed excerpt log.expected.
#   pull-off.sh <examples/pull-off>        LMP and LAMMPS_PLUGIN_PATH from the environment
set -euo pipefail
: "${LMP:?LMP: the lmp executable}" "${LAMMPS_PLUGIN_PATH:?LAMMPS_PLUGIN_PATH: the plugin folder}"
src=$(cd "$1" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/pull-off.XXXXXX")
trap 'echo "pull-off: output kept in $work" >&2' ERR

# the deck's coefficients, set explicitly so that the oracle below uses the same ones
k1=100 kp=500 kc=50 phif=0.05 a=1.1e-3
cd "$work"
"$LMP" -in "$src/in.pull-off" -var k1 $k1 -var kp $kp -var kc $kc -var phif $phif \
  >screen.txt 2>&1 || { tail -20 screen.txt >&2; exit 1; }
[[ -s pull-off.dat ]] || { echo "pull-off: no pull-off.dat" >&2; exit 1; }

awk -v k1=$k1 -v kp=$kp -v kc=$kc -v phif=$phif -v a=$a '
function abs(x) { return x < 0 ? -x : x }
function close_to(x, y) { return abs(x - y) <= 1e-9 * abs(y) + 1e-15 }
BEGIN { a12 = 2 * a * a / (a + a); ds = kp / (kp - k1) * phif * a12
        dm = 0; peak = 0; fmin = 0; step_d = 0; n = 0; bad = 0 }
/^#/ { next }
{
  s = $1; d = $2; f = $3; br = $4; n++
  if (n > 1 && abs(d - dprev) > step_d) step_d = abs(d - dprev)
  dprev = d
  if (d <= 0) { dm = 0; fe = 0; be = 0; nopen++ }
  else if (d >= ds) { if (d > dm) dm = d; fe = kp * (d - phif * a12); be = 3 }
  else if (d >= dm) { dm = d; fe = k1 * d; be = 1; nload++ }
  else {
    m = dm < ds ? dm : ds; k2 = k1 + (kp - k1) * m / ds; d0 = (1 - k1 / k2) * m
    fe = k2 * (d - d0); be = 2
    if (fe < -kc * d) { fe = -kc * d; be = 4; nadh++ } else nun++
  }
  if (dm > peak) peak = dm
  if (!close_to(f, fe)) {
    if (bad++ < 10) printf "step %d: delta %.17g f %.17g, the law gives %.17g\n", s, d, f, fe
  }
  if (br != be && !(be == 1 && br == 2 && d == dm)) {
    if (bad++ < 10) printf "step %d: delta %.17g branch %d, the law gives %d\n", s, d, br, be
  }
  if (f < fmin) fmin = f
  flast = f; dlast = d
}
END {
  if (bad) { printf "FAIL: %d samples off the law\n", bad; exit 1 }
  # the run must cover every branch and end with the contact broken
  if (nload < 10 || nun < 10 || nadh < 10 || nopen < 2 || dlast > 0 || flast != 0) {
    printf "FAIL: samples loading %d, unloading %d, adhesive %d, open %d; last delta %g f %g\n",
      nload, nun, nadh, nopen, dlast, flast; exit 1
  }
  if (peak < 0.4 * ds || peak > 0.6 * ds) { printf "FAIL: delta_max %g, delta* %g\n", peak, ds; exit 1 }
  # the strongest attraction sampled is the pull-off force to within the sampling of the path
  m = peak < ds ? peak : ds; k2 = k1 + (kp - k1) * m / ds
  pull = -kc * (k2 - k1) / (k2 + kc) * m
  slope = k2 > kc ? k2 : kc
  if (fmin < pull - 1e-9 * abs(pull) || fmin - pull > slope * step_d) {
    printf "FAIL: largest attraction %.10g N, pull-off force %.10g N (sampling %.3g m)\n",
      fmin, pull, step_d; exit 1
  }
  printf "%d samples on the law (loading %d, unloading %d, adhesive %d, open %d); ", n, nload, nun, nadh, nopen
  printf "delta_max %.4g m = %.3f delta*, largest attraction %.6g N, pull-off force %.6g N\n",
    peak, peak / ds, fmin, pull
}' pull-off.dat

# the committed excerpt: each of its lines, matched by step (and by occurrence), to 1e-9
awk '
function abs(x) { return x < 0 ? -x : x }
/^#/ { next }
FNR == NR { want[$1, ++nw[$1]] = $0; next }
{ k = ++seen[$1]; if (($1, k) in want) { got[$1, k] = $0 } }
END {
  for (key in want) {
    if (!(key in got)) { print "FAIL: log.expected line missing: " want[key]; bad++; continue }
    nx = split(want[key], x); ny = split(got[key], y)
    ok = nx == ny
    for (i = 1; ok && i <= nx; i++) ok = abs(x[i] - y[i]) <= 1e-9 * abs(x[i]) + 1e-15
    if (!ok) { print "FAIL: expected " want[key] "\n          got " got[key]; bad++ }
  }
  if (bad) exit 1
  print length(want) " lines match log.expected"
}' "$src/log.expected" pull-off.dat

trap - ERR
rm -rf "$work"
