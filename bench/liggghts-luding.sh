#!/usr/bin/env bash
# Cost of LIGGGHTS's own Luding normal model against our LAMMPS plugin, on one settled packing,
# as ratios measured side by side.
#
#   bench/liggghts-luding.sh [--steps N] [--rounds N] [--kc 0|50] [--np N] [--out DIR]
#
# The packing is held still (no integrator), as in bench/contact-models.sh: every model evaluates
# the same contacts each step, so the pair time per atom-step compares the force kernels (and each
# code's pair loop) alone. Rounds interleave
#   lammps_hooke     pair_style granular hooke (the reference of contact-models.sh)
#   lammps_luding    pair_style granular luding k1 gamma_n kp kc phi_f, the plugin's default
#                    (specialised) kernel, friction limit mu |f_n + kc delta|
#   liggghts_hooke   LIGGGHTS pair gran model hooke/stiffness tangential history absolute_damping on
#                    (the constants of lammps_hooke exactly: separates LIGGGHTS's pair loop from
#                    its Luding kernel)
#   liggghts_luding  LIGGGHTS pair gran model luding tangential tan_luding limitForce off
# and the median round counts (sbtool timing --section Pair). Writes
# bench/results/liggghts-luding-np<N>[-kc<kc>].txt. The coefficients are the decks'
# (inputs/split-bottom/parameters.lmp: k1, gamma_n, kt = 2/7 k1, gamma_t/gamma_n, mu, phi_f, grains)
# with the benchmark's kp = 110 N/m and kc = --kc.
#
# LIGGGHTS 3.8 (Debian package "liggghts", /usr/bin/liggghts, libliggghts.so.3) has Luding's law
# as "model luding" (src/normal_model_luding.h), with a matching "tangential tan_luding" (both by
# R. Mohanty). Their fix property/global names (peratomtypepair), and ours:
#   LoadingStiffness              k1 [N/m]; also LIGGGHTS's kn and kt base (sidata.kn = kt = k1)
#   UnloadingStiffness            kp / k1 (a ratio, despite the name): k2Max = k1 * that
#   coefficientAdhesionStiffness  kc / k1: kc = k1 * that
#   coefficientPlasticityDepth    phi_f: delta* = kp/(kp - k1) phi_f 2 reff, as ours (a12 = 2 Reff)
#   pullOffForce                  f_0 [N], a constant added to f_n: 0 (we have none)
#   coefficientRestitution        e: gamma_n = sqrt(4 meff k1 / (1 + (pi/ln e)^2)), per contact
#   coeffFrictionStiffness        kt / k1 (tan_luding): kt = k1 * that
#   FrictionViscosity             gamma_t / gamma_n (tan_luding): gamma_t = gamma_n * that
#   coefficientFriction           mu (static; the Coulomb limit mu |f_n + kc delta - f_0|, as ours)
#   FluidViscosity                mu_dynamic / mu (tan_luding): 1, a single mu as ours
# and the setting limitForce off (on by default: f_n < 0 clipped to 0 when kc = f_0 = 0; pair
# granular does not clip without limit_damping). So k1, kp, kc, phi_f, kt, gamma_t/gamma_n, mu
# match exactly. What does not:
#   - gamma_n: LIGGGHTS derives it from e and each contact's reduced mass; e is chosen so that two
#     grains of the mean diameter (2 a0) get our gamma_n, other pairs get gamma_n sqrt(meff/meff0)
#     (about 0.55x to 1.5x over the packing's size range); gamma_t = 0.25 of that likewise.
#   - the adhesive branch: LIGGGHTS lowers the history with the lagged k2, dm = (k2 + kc)/(k2 - k1)
#     delta, which leaves the contact off the -kc delta line at the next step (the force jumps);
#     ours solves for the dm whose k2(dm) line passes through (delta, -kc delta). Only kc > 0.
#   - sliding: tan_luding tests the spring force alone against the Coulomb limit and drops the
#     tangential damping while sliding; linear_history tests spring + damping.
#   - LIGGGHTS runs luding/tan_luding through its generic (not whitelisted) contact-model template
#     ("not located in any whitelist ... up to 20%" at startup); hooke/stiffness + history is
#     whitelisted. That is part of LIGGGHTS's measured cost.
# Two grains of the mean diameter, loaded, unloaded and sheared into sliding, get the same forces
# from both codes except at the adhesive step and the onset of sliding (the points above).
# None of this changes the work per contact much, which is what is measured here.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
steps=1000; rounds=3; kc=0; kp=110; np=1; out=$root/out/bench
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
need_sbtool
mkdir -p "$out"

# LIGGGHTS is not a project dependency: install Debian's package on demand.
LIGGGHTS=${LIGGGHTS:-$(command -v liggghts || true)}
if [[ -z $LIGGGHTS ]]; then
  echo "installing Debian's liggghts" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get install -y liggghts >/dev/null || { apt-get update >/dev/null && apt-get install -y liggghts >/dev/null; }
  LIGGGHTS=$(command -v liggghts)
fi

bench_packing "$out"

# LIGGGHTS (LAMMPS of 2012) reads atom_style granular: id type diameter density x y z [ix iy iz];
# Velocities: id vx vy vz wx wy wz, like atom_style sphere. Drop the "# sphere" section comment.
if [[ ! -f $out/packing.liggghts.data || $out/packing.data -nt $out/packing.liggghts.data ]]; then
  awk '/^Atoms/ {print "Atoms"; next} /^Velocities/ {print "Velocities"; next}
       NR == 1 {print "LIGGGHTS data file converted from " FILENAME; next} {print}' \
    "$out/packing.data" >"$out/packing.liggghts.data"
fi

# LIGGGHTS cannot include parameters.lmp (its checks use string comparisons): lmp reads it once
# and hands the values on, so both codes get the same numbers.
params=(k1 gamma_n kt xgammat mu phi_f a0 rho)
printf 'include %s\nprint "%s" file params.ll.txt screen no\n' "$root/inputs/split-bottom/parameters.lmp" \
  "$(printf '${%s} ' "${params[@]}")" >"$out/in.ll.params"
(cd "$out" && "$LMP" -nocite -log none -screen none -in in.ll.params)
read -r "${params[@]}" <"$out/params.ll.txt"
liggghts_vars=()
for p in "${params[@]}" kp kc; do liggghts_vars+=(-var "$p" "${!p}"); done

# $ escaped: the LAMMPS deck includes parameters.lmp and expands them itself
tail_args='damping velocity tangential linear_history ${kt} ${xgammat} ${mu}'
declare -A models=(
  [lammps_hooke]="hooke \${k1} \${gamma_n} $tail_args"
  [lammps_luding]="luding \${k1} \${gamma_n} $kp $kc \${phi_f} $tail_args"
  [liggghts_hooke]="hooke/stiffness tangential history absolute_damping on"
  [liggghts_luding]="luding tangential tan_luding limitForce off"
)
order=(lammps_hooke lammps_luding liggghts_hooke liggghts_luding)

lammps_deck() {
  cat <<DECK
variable deckdir string $root/inputs/split-bottom
variable data string packing.data
include $here/held-packing.lmp
pair_style granular
pair_coeff * * $1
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

# the values of parameters.lmp and kp, kc arrive as -var (see liggghts_vars)
liggghts_deck() {
  cat <<'DECK'
atom_style granular
atom_modify map array
boundary p p fm
newton off
communicate single vel yes
units si
read_data packing.liggghts.data
neighbor 0.0002 bin
neigh_modify every 1000000 delay 1000000 check no
# hooke/stiffness: the constants of lammps_hooke exactly
variable gamma_t equal ${xgammat}*${gamma_n}
fix kn all property/global kn peratomtypepair 1 ${k1}
fix kt all property/global kt peratomtypepair 1 ${kt}
fix gn all property/global gamman_abs peratomtypepair 1 ${gamma_n}
fix gt all property/global gammat_abs peratomtypepair 1 ${gamma_t}
# luding + tan_luding: stiffnesses as ratios to k1; e gives gamma_n on two mean grains (meff0)
variable kp_k1 equal ${kp}/${k1}
variable kc_k1 equal ${kc}/${k1}
variable kt_k1 equal ${kt}/${k1}
variable meff0 equal PI/6*(2*${a0})^3*${rho}/2
variable e equal exp(-PI/sqrt(4*${meff0}*${k1}/${gamma_n}^2-1))
fix k1 all property/global LoadingStiffness peratomtypepair 1 ${k1}
fix kp all property/global UnloadingStiffness peratomtypepair 1 ${kp_k1}
fix kc all property/global coefficientAdhesionStiffness peratomtypepair 1 ${kc_k1}
fix phi all property/global coefficientPlasticityDepth peratomtypepair 1 ${phi_f}
fix f0 all property/global pullOffForce peratomtypepair 1 0
fix e all property/global coefficientRestitution peratomtypepair 1 ${e}
fix ktr all property/global coeffFrictionStiffness peratomtypepair 1 ${kt_k1}
fix gtr all property/global FrictionViscosity peratomtypepair 1 ${xgammat}
fix mud all property/global FluidViscosity peratomtypepair 1 1.0
fix mu all property/global coefficientFriction peratomtypepair 1 ${mu}
print "luding properties: LoadingStiffness ${k1}, UnloadingStiffness ${kp_k1}, coefficientAdhesionStiffness ${kc_k1}, coefficientPlasticityDepth ${phi_f}, pullOffForce 0, coefficientRestitution ${e}, coeffFrictionStiffness ${kt_k1}, FrictionViscosity ${xgammat}, FluidViscosity 1, coefficientFriction ${mu}"
DECK
  cat <<DECK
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

# the last thermo row of a log: contacts (summed over atoms, so each twice), max fx, and the
# neighbour pairs; LIGGGHTS names the computes' columns without the c_
sanity() {
  local prefix=c_
  [[ $1 == lammps_* ]] || prefix=
  "$SBTOOL" thermo --log "$(last "$1")" --column "${prefix}contacts" --column "${prefix}fmax" --neighbors
}

run_model() { # name spec round
  local log=$out/log.ll.$1.$3
  if [[ $1 == lammps_* ]]; then
    lammps_deck "$2" >"$out/in.ll.$1"
    (cd "$out" && "${mpi[@]}" "$LMP" -nocite -log "$log" -in "in.ll.$1" >/dev/null) || { echo "$1 failed: see $log" >&2; exit 1; }
  else
    liggghts_deck "$2" >"$out/in.ll.$1"
    (cd "$out" && "${mpi[@]}" "$LIGGGHTS" -log "$log" "${liggghts_vars[@]}" -in "in.ll.$1" >/dev/null) || { echo "$1 failed: see $log" >&2; exit 1; }
  fi
}

mapfile -t mpi < <(mpi_launcher "$np")
logs=()
for ((r = 1; r <= rounds; r++)); do
  for m in "${order[@]}"; do
    run_model "$m" "${models[$m]}" "$r"
    logs+=(--log "$m=$out/log.ll.$m.$r")
  done
done
last() { echo "$out/log.ll.$1.$rounds"; }
mkdir -p "$here/results"
{
  echo "# LIGGGHTS $(dpkg-query -W -f='${Version}' liggghts 2>/dev/null || echo '?') model luding vs the LAMMPS plugin's luding"
  echo "# (k1 $k1, kp $kp, kc $kc N/m, phi_f $phi_f, gamma_n $gamma_n kg/s, kt $kt N/m, gamma_t/gamma_n $xgammat, mu $mu),"
  echo "# settled packing of $(awk '/ atoms$/ {print $1; exit}' "$out/packing.data") grains, $np rank(s), $steps steps, $rounds interleaved rounds:"
  echo "# the pair time of the last run (sbtool timing --section Pair)"
  echo "# LIGGGHTS $(grep -m1 '^luding properties:' "$(last liggghts_luding)" | sed 's/^luding //')"
  echo "# liggghts_hooke: kn $k1, kt $kt, gamman_abs $gamma_n, gammat_abs = $xgammat gamman_abs"
  echo "# command: bench/liggghts-luding.sh $args"
  "$SBTOOL" timing --section Pair --reference lammps_hooke "${logs[@]}"
  echo
  echo "# sanity, last round: neighbour pairs (LAMMPS newton on, LIGGGHTS newton off); contacts, the sum"
  echo "# over atoms of compute contact/atom at the last step (each contact twice); the largest x force"
  echo "# on a grain then (a check that each pair style exerts the same forces)"
  printf '%-16s %10s %10s %11s\n' label neighbors contacts max_fx_N
  for m in "${order[@]}"; do
    read -r contacts fmax neighbors < <(sanity "$m")
    printf '%-16s %10s %10s %11s\n' "$m" "$neighbors" "$contacts" "$fmax"
  done
} | tee "$here/results/liggghts-luding-np$np$([[ $kc == 0 ]] || echo "-kc$kc").txt"
