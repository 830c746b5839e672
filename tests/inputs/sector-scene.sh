#!/usr/bin/env bash
# The decks' sector cell (--var sectors=N) end to end at half scale, where a quarter holds about
# 4500 grains: a sector too thin for the scale and a non-integer N are refused before anything
# runs or is written; a quarter fills, glues and shears, with a quarter of the ring's mobile
# grains, its parameters.txt says so, and the analysis reads it: the bulk density is a packing's
# (not a quarter of it) and the contact pressure in the second layer is the weight above it.
# Usage: sector-scene.sh RUN_SCENE WORKDIR (LMP, SBTOOL, LAMMPS_PLUGIN_PATH set).
set -euo pipefail
run_scene=${1:?inputs/run-scene}
work=${2:?work folder}
rm -rf "$work" && mkdir -p "$work"
status=0
fail() { echo "FAIL: $*" >&2; status=1; }

# refused, naming the value, with nothing written
for bad in 8 2.5; do
  out=$("$run_scene" --scene half --kc 0 --np 1 --var sectors=$bad --out "$work/bad" 2>&1) &&
    fail "sectors=$bad was accepted"
  grep -qF "sectors = $bad" <<<"$out" || fail "sectors=$bad: the message does not name it: $out"
  [[ ! -e $work/bad ]] || fail "sectors=$bad left $work/bad behind"
done

# a quarter at half scale, 0.12 rad at 4 x 2 pi 0.01 rad/s
"$run_scene" --scene half --kc 50 --np 1 --var sectors=4 --var angle=0.12 --var snapshot_every=0.06 \
  --var restart_every=0 --out "$work/q" >"$work/run.txt" 2>&1 || { cat "$work/run.txt" >&2; echo "FAIL: the quarter did not run" >&2; exit 1; }
run=$work/q/half/kc50
grep -qx 'cell.sectors=4' "$run/parameters.txt" || fail "parameters.txt lacks cell.sectors=4"
mobile=$(sed -n 's/^grains.mobile=//p' "$run/parameters.txt")
# the full ring at half scale holds 14900-14930 mobile grains (studies/screening/results)
awk -v n="$mobile" 'BEGIN { exit !(n > 0.92 * 14915 / 4 && n < 1.08 * 14915 / 4) }' ||
  fail "the quarter holds $mobile mobile grains, not about a quarter of the ring's 14915"
"$SBTOOL" fields --run "$run" --skip-angle 0.0 --out "$work/profile.csv" --json "$work/fields.json" >"$work/fields.txt" 2>&1 ||
  { cat "$work/fields.txt" >&2; fail "sbtool fields failed"; }
"$SBTOOL" bond --run "$run" --all --json "$work/bond.json" >"$work/bond.txt" 2>&1 ||
  { cat "$work/bond.txt" >&2; fail "sbtool bond failed"; }
python3 - "$work/fields.json" "$work/bond.json" "$run/parameters.txt" <<'PY' || fail "the analysis of the quarter"
import json, sys
fields, bond = json.load(open(sys.argv[1])), json.load(open(sys.argv[2]))
p = dict(l.strip().split("=", 1) for l in open(sys.argv[3]) if "=" in l and not l.startswith("#"))
rho_grain, g = float(p["grains.density_kg_per_m3"]), float(p["cell.gravity_m_per_s2"])
h = fields["filling_height"]
bad = 0
phi = h["bulk_density_kg_per_m3"] / rho_grain
if not 0.55 < phi < 0.70:
    print(f"bulk packing fraction {phi:.3f}: not a packing's (a quarter of it without the sector)"); bad = 1
if fields["cell"]["sectors"] != 4:
    print("fields.json's cell lacks sectors = 4"); bad = 1
layer = bond["local"][1]
lo, hi = (float(v) for v in layer["region"].split("[")[1].split(")")[0].split(","))
weight = h["bulk_density_kg_per_m3"] * g * (h["H_m"] - 0.5 * (lo + hi))
ratio = layer["stress"]["pressure_Pa"] / weight
if not 0.7 < ratio < 1.4:
    print(f"the second layer's pressure is {ratio:.3f} of the weight above it"); bad = 1
print(f"quarter: packing fraction {phi:.3f}, second layer's pressure / weight {ratio:.3f}")
sys.exit(bad)
PY
[[ $status -eq 0 ]] && echo "sector scene: all passed"
exit "$status"
