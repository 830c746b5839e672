#!/usr/bin/env bash
# Cost of LIGGGHTS's own Luding (hysteretic) normal model against our LAMMPS plugin, on one settled
# packing, as ratios measured side by side.
#
#   bench/liggghts-luding.sh [--steps N] [--rounds N] [--kc 0|50] [--out DIR]
#
# Serial only (1 rank). The packing is held still (no integrator), as in bench/contact-models.sh:
# every model evaluates the same contacts each step, so the pair time per atom-step compares the
# force kernels (and each code's pair loop) alone. Rounds interleave
#   lammps_hooke     pair_style granular hooke (the reference of contact-models.sh)
#   lammps_luding    pair_style granular luding, the plugin's default (specialised) kernel
#   liggghts_hooke   LIGGGHTS pair gran model hooke/stiffness tangential history (same constants
#                    as lammps_hooke: this separates LIGGGHTS's pair loop from its Luding kernel)
#   liggghts_luding  LIGGGHTS pair gran model hooke/hysteresis tangential history
# and the median round counts. Writes bench/results/liggghts-luding-np<N>[-kc<kc>].txt.
#
# LIGGGHTS 3.8 (Debian package "liggghts", executable /usr/bin/liggghts) has no model called
# "luding": Luding's hysteretic spring is "model hooke/hysteresis" (src/normal_model_hooke_hysteresis.h),
# built on "model hooke" (src/normal_model_hooke.h). Its parameters:
#   kn      = 16/15 sqrt(reff) Yeff (15 meff v^2 / (16 sqrt(reff) Yeff))^(1/5)   (per contact!)
#             Yeff = Y / (2 (1 - nu^2)) for equal types, v = characteristicVelocity
#   k2Max   = kn * coefficientMaxElasticStiffness   (our kp = k1 * that: 1.1)
#   kc      = kn * coefficientAdhesionStiffness     (our kc = k1 * that: 0 or 0.5)
#   phiF    = coefficientPlasticityDepth            (deltaMaxLim = k2Max/(k2Max-kn) * phiF * 2 reff)
# (registry keys kn2kcMax, kn2kc, phiF in the source; the fix property/global names are those of
# src/global_properties.cpp, which the Debian library libliggghts.so.3 also contains)
#   gamman  = sqrt(4 meff kn / (1 + (pi/ln e)^2)),  e = coefficientRestitution
#   kt = kn, gammat = gamman (tangential_damping on, the default), Coulomb limit coefficientFriction.
# So kn and gamman depend on each contact's reduced radius and mass: the constants below are chosen
# so that a contact between two grains of the mean diameter (2.2 mm, 2000 kg/m^3) gets exactly
# k1 = 100 N/m and gamma_n = 0.002 kg/s; other pairs differ (kn ~ reff^0.4 meff^0.2). kt is kn,
# not 28.57 N/m, and gammat is gamman, not 0.25 gamman: LIGGGHTS offers no knob for these in
# hooke/hysteresis. None of this changes the work per contact, which is what is measured here.
# Y comes out ~5e5 Pa, below LIGGGHTS's SI sanity floor (5e6), hence "soft_particles yes".
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
steps=1000; rounds=3; kc=0; np=1; out=$root/out/bench
# the command line as recorded in the results, without the (machine-specific) --out folder
args=$(printf '%s ' "$@" | sed -E 's/--out [^ ]+ ?//')
while [[ $# -gt 0 ]]; do
  case $1 in
    --steps) steps=$2; shift 2 ;; --rounds) rounds=$2; shift 2 ;; --kc) kc=$2; shift 2 ;;
    --np) np=$2; shift 2 ;;
    --out) out=$2; shift 2 ;; *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
source "$root/tools/toolchain.sh"
need_lmp
mkdir -p "$out"

# LIGGGHTS is not a project dependency: install Debian's package on demand.
LIGGGHTS=${LIGGGHTS:-$(command -v liggghts || true)}
if [[ -z $LIGGGHTS ]]; then
  echo "installing Debian's liggghts" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y liggghts >/dev/null || { apt-get update >/dev/null && apt-get install -y liggghts >/dev/null; }
  LIGGGHTS=$(command -v liggghts)
fi

if [[ ! -f $out/packing.data ]]; then
  echo "making the packing (once)" >&2
  (cd "$out" && "$LMP" -nocite -log packing.log -in "$here/packing.lmp" -var out packing.data.part \
    -var deckdir "$root/inputs/split-bottom" >/dev/null)
  mv "$out/packing.data.part" "$out/packing.data"
fi

# LIGGGHTS (LAMMPS of 2012) reads atom_style granular: id type diameter density x y z [ix iy iz];
# Velocities: id vx vy vz wx wy wz, like atom_style sphere. Drop the "# sphere" section comment.
if [[ ! -f $out/packing.liggghts.data || $out/packing.data -nt $out/packing.liggghts.data ]]; then
  awk '/^Atoms/ {print "Atoms"; next} /^Velocities/ {print "Velocities"; next}
       NR == 1 {print "LIGGGHTS data file converted from " FILENAME; next} {print}' \
    "$out/packing.data" >"$out/packing.liggghts.data"
fi

# LIGGGHTS constants for the mean-diameter contact (see the header): reff = d/4, meff = m/2, v = 1.
read -r Y e < <(awk -v d=0.0022 -v rho=2000 -v k1=100 -v g=0.002 -v nu=0.25 -v v=1 'BEGIN {
  pi = atan2(0, -1); reff = d / 4; meff = pi / 6 * d^3 * rho / 2
  yeff = (k1 / ((16/15)^0.8 * reff^0.4 * (meff * v * v)^0.2))^1.25
  x = 4 * meff * k1 / (g * g) - 1                       # (pi/ln e)^2
  printf "%.6g %.6g\n", 2 * (1 - nu * nu) * yeff, exp(-pi / sqrt(x)) }')
kp2k1=1.1                                                   # kp / k1 = 110 / 100
kc2k1=$(awk -v kc="$kc" 'BEGIN {print kc / 100}')

tail_args="damping velocity tangential linear_history 28.57 0.25 0.01"
declare -A models=(
  [lammps_hooke]="hooke 100 0.002 $tail_args"
  [lammps_luding]="luding 100 0.002 110 $kc 0.05 $tail_args"
  [liggghts_hooke]="hooke/stiffness tangential history absolute_damping on"
  [liggghts_luding]="hooke/hysteresis tangential history"
)
order=(lammps_hooke lammps_luding liggghts_hooke liggghts_luding)

lammps_deck() {
  cat <<DECK
units si
atom_style sphere
atom_modify map array
boundary p p fm
comm_modify vel yes
read_data packing.data
pair_style granular
pair_coeff * * $1
neighbor 0.0002 bin
neigh_modify every 1000000 delay 1000000 check no
timestep 1.5e-5
compute nc all contact/atom
compute contacts all reduce sum c_nc
compute fmax all reduce max fx
thermo_style custom step atoms c_contacts c_fmax
thermo_modify format 4 %.4g
thermo 0
run 10
run $steps
DECK
}

liggghts_deck() {
  cat <<DECK
atom_style granular
atom_modify map array
boundary p p fm
newton off
communicate single vel yes
units si
soft_particles yes
read_data packing.liggghts.data
neighbor 0.0002 bin
neigh_modify every 1000000 delay 1000000 check no
# hooke/stiffness: the constants of lammps_hooke exactly
fix kn all property/global kn peratomtypepair 1 100
fix kt all property/global kt peratomtypepair 1 28.57
fix gn all property/global gamman_abs peratomtypepair 1 0.002
fix gt all property/global gammat_abs peratomtypepair 1 0.0005
# hooke/hysteresis: Y, e give kn = 100 N/m, gamman = 0.002 kg/s on a mean-diameter contact
fix Y all property/global youngsModulus peratomtype $Y
fix nu all property/global poissonsRatio peratomtype 0.25
fix e all property/global coefficientRestitution peratomtypepair 1 $e
fix v all property/global characteristicVelocity scalar 1.0
fix kp all property/global coefficientMaxElasticStiffness peratomtypepair 1 $kp2k1
fix kc all property/global coefficientAdhesionStiffness peratomtypepair 1 $kc2k1
fix phi all property/global coefficientPlasticityDepth peratomtypepair 1 0.05
fix mu all property/global coefficientFriction peratomtypepair 1 0.01
pair_style gran model $1
pair_coeff * *
timestep 1.5e-5
compute nc all contact/atom
compute contacts all reduce sum c_nc
compute fmax all reduce max fx
thermo_style custom step atoms c_contacts c_fmax
thermo_modify format 4 %.4g
thermo 0
run 10
run $steps
DECK
}

# "Pair | min | avg | max |..." (LAMMPS) or "Pair  time (%) = t (p)" (older LAMMPS, LIGGGHTS)
pair_time() { awk '/^Pair  *\|/ {t=$5} /^Pair  *time/ {t=$5} END {print t}' "$1"; }
n_atoms() { awk '/^Loop time/ {for (i = 1; i < NF; i++) if ($i == "with") n = $(i+1)} END {print n}' "$1"; }
# column k of the last thermo line of the last run: 3 contacts (summed over atoms, so each twice), 4 max fx
thermo_last() { awk -v k="$2" '/^ *Step/ {s=1; next} s && NF == 4 && $1 ~ /^[0-9]+$/ {c=$k} /^Loop time/ {s=0} END {print c}' "$1"; }
n_neigh() { awk '/^Total # of neighbors/ {n=$NF} END {print n}' "$1"; }

run_model() {
  local log=$out/log.ll.$1
  if [[ $1 == lammps_* ]]; then
    lammps_deck "$2" >"$out/in.ll.$1"
    (cd "$out" && "${mpi[@]}" "$LMP" -nocite -log "$log" -in "in.ll.$1" >/dev/null) || { echo "$1 failed: see $log" >&2; exit 1; }
  else
    liggghts_deck "$2" >"$out/in.ll.$1"
    (cd "$out" && "${mpi[@]}" "$LIGGGHTS" -log "$log" -in "in.ll.$1" >/dev/null) || { echo "$1 failed: see $log" >&2; exit 1; }
  fi
  # the pair time is the average over ranks: times ranks gives core-seconds
  awk -v t="$(pair_time "$log")" -v n="$(n_atoms "$log")" -v s="$steps" -v p="$np" \
    'BEGIN {if (t == "" || n == "") exit 1; printf "%.6g\n", t*p/(n*s)*1e6}'
}

mapfile -t mpi < <(mpi_launcher "$np")
declare -A samples
for ((r = 1; r <= rounds; r++)); do
  for m in "${order[@]}"; do samples[$m]+="$(run_model "$m" "${models[$m]}") "; done
done
median() { tr ' ' '\n' | sed '/^$/d' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
ref=$(echo "${samples[lammps_hooke]}" | median)
mkdir -p "$here/results"
{
  echo "# LIGGGHTS $(dpkg-query -W -f='${Version}' liggghts 2>/dev/null || echo '?') hooke/hysteresis vs the LAMMPS plugin's luding"
  echo "# (kp 110, kc $kc, phi_f 0.05 N/m), settled packing of $(n_atoms "$out/log.ll.lammps_hooke") grains, $np rank(s),"
  echo "# $steps steps, median of $rounds interleaved rounds; pair time in core-microseconds per atom-step"
  echo "# LIGGGHTS constants: youngsModulus $Y, poissonsRatio 0.25, coefficientRestitution $e,"
  echo "#   characteristicVelocity 1, coefficientMaxElasticStiffness $kp2k1, coefficientAdhesionStiffness $kc2k1,"
  echo "#   coefficientPlasticityDepth 0.05, coefficientFriction 0.01; liggghts_hooke: hooke/stiffness kn 100,"
  echo "#   kt 28.57, gamman_abs 0.002, gammat_abs 0.0005 (absolute_damping on)"
  echo "# command: bench/liggghts-luding.sh $args"
  printf '%-16s %12s %10s %10s %10s %11s   %s\n' model us/atom-step vs_hooke neighbors contacts max_fx_N samples
  for m in "${order[@]}"; do
    med=$(echo "${samples[$m]}" | median)
    printf '%-16s %12.4g %10.3f %10s %10s %11s   %s\n' "$m" "$med" \
      "$(awk -v a="$med" -v b="$ref" 'BEGIN {print a/b}')" \
      "$(n_neigh "$out/log.ll.$m")" "$(thermo_last "$out/log.ll.$m" 3)" \
      "$(thermo_last "$out/log.ll.$m" 4)" "${samples[$m]}"
  done
  echo "# neighbors: pairs in the neighbour list (LAMMPS newton on, LIGGGHTS newton off);"
  echo "# contacts: sum over atoms of compute contact/atom at the last step (each contact twice);"
  echo "# max_fx_N: largest x force on a grain then (a check that the pair style exerts forces)"
} | tee "$here/results/liggghts-luding-np$np$([[ $kc == 0 ]] || echo "-kc$kc").txt"
