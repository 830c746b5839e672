#!/usr/bin/env bash
# Cost of the contact models on one settled packing, as ratios measured side by side.
#
#   bench/contact-models.sh [--np N] [--steps N] [--rounds N] [--out DIR]
#
# The packing is held still (no integrator): every model evaluates the same contacts each step,
# with its history updated, so the pair time per atom-step compares the force kernels alone.
# Rounds interleave the models, so that a busy machine slows them alike; the median round counts.
# Prints a table; writes it to bench/results/contact-models-np<N>.txt.
# luding: the plugin's specialised kernel (default) and pair granular's generic path (fast no);
# paper: luding/fn with kp = 500 and a viscous tangential force (the decks' default set), both ways;
# gran_hooke_history: LAMMPS's classic granular pair style.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
root=$(cd "$here/.." && pwd)
np=1; steps=1000; rounds=3; out=$root/out/bench
while [[ $# -gt 0 ]]; do
  case $1 in
    --np) np=$2; shift 2 ;; --steps) steps=$2; shift 2 ;; --rounds) rounds=$2; shift 2 ;;
    --out) out=$2; shift 2 ;; *) echo "unknown argument $1" >&2; exit 2 ;;
  esac
done
source "$root/tools/toolchain.sh"
need_lmp
mapfile -t mpi < <(mpi_launcher "$np")
mkdir -p "$out"

if [[ ! -f $out/packing.data ]]; then
  echo "making the packing (once)" >&2
  (cd "$out" && "$LMP" -nocite -log packing.log -in "$here/packing.lmp" -var out packing.data.part >/dev/null)
  mv "$out/packing.data.part" "$out/packing.data"
fi

tail_args="damping velocity tangential linear_history 28.57 0.25 0.01"
viscous_args="damping velocity tangential linear_nohistory 0.25 0.01"
# name -> "pair_style line | pair_coeff line"; luding runs the plugin's specialised kernel unless
# "fast no" keeps pair granular's generic path. gran/hooke/history is LAMMPS's classic granular
# kernel, the peer to beat: kn = 100 N/m, kt = 2/7 kn, its damping per unit effective mass set
# to 0.002 kg/s over the effective mass of two mean grains (5.6e-6 kg), as the others'.
declare -A models=(
  [hooke]="granular | * * hooke 100 0.002 $tail_args"
  [gran_hooke_history]="gran/hooke/history 100 28.57 357 178 0.01 1 | * *"
  [luding_kc0_generic]="granular fast no | * * luding 100 0.002 110 0 0.05 $tail_args"
  [luding_kc0]="granular | * * luding 100 0.002 110 0 0.05 $tail_args"
  [luding_kc50_generic]="granular fast no | * * luding 100 0.002 110 50 0.05 $tail_args"
  [luding_kc50]="granular | * * luding 100 0.002 110 50 0.05 $tail_args"
  [paper_kc50_generic]="granular fast no | * * luding/fn 100 0.002 500 50 0.05 $viscous_args"
  [paper_kc50]="granular | * * luding/fn 100 0.002 500 50 0.05 $viscous_args"
  [jkr]="granular | * * jkr 1e5 0.002 0.3 0.05 $tail_args"
)
order=(hooke gran_hooke_history luding_kc0_generic luding_kc0 luding_kc50_generic luding_kc50
  paper_kc50_generic paper_kc50 jkr)

run_model() {
  cat >"$out/in.bench" <<DECK
units si
atom_style sphere
atom_modify map array
boundary p p fm
comm_modify vel yes
read_data packing.data
pair_style ${2%%|*}
pair_coeff ${2#*|}
neighbor 0.0002 bin
neigh_modify every 1000000 delay 1000000 check no
timestep 1.5e-5
thermo 0
run 10
run $steps
DECK
  (cd "$out" && "${mpi[@]}" "$LMP" -nocite -log "log.$1" -in in.bench >/dev/null)
  local natoms pair
  natoms=$(awk '/^Loop time/ {n=$(NF-1)} END {print n}' "$out/log.$1")
  pair=$(awk '/^Pair  *\|/ {t=$5} END {print t}' "$out/log.$1")    # avg over ranks, last run
  awk -v t="$pair" -v n="$natoms" -v s="$steps" -v p="$np" 'BEGIN {printf "%.6g\n", t*p/(n*s)*1e6}'
}

declare -A samples
for ((r = 1; r <= rounds; r++)); do
  for m in "${order[@]}"; do samples[$m]+="$(run_model "$m" "${models[$m]}") "; done
done
median() { tr ' ' '\n' | sed '/^$/d' | sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
ref=$(echo "${samples[hooke]}" | median)
natoms=$(awk '/^Loop time/ {n=$(NF-1)} END {print n}' "$out/log.hooke")
mkdir -p "$here/results"
{
  echo "# contact model cost on a settled packing of $natoms grains, $np rank(s), $steps steps,"
  echo "# median of $rounds interleaved rounds; pair time in core-microseconds per atom-step"
  echo "# command: bench/contact-models.sh --np $np --steps $steps --rounds $rounds"
  printf '%-20s %12s %10s   %s\n' model us/atom-step vs_hooke samples
  for m in "${order[@]}"; do
    med=$(echo "${samples[$m]}" | median)
    printf '%-20s %12.4g %10.3f   %s\n' "$m" "$med" "$(awk -v a="$med" -v b="$ref" 'BEGIN {print a/b}')" "${samples[$m]}"
  done
} | tee "$here/results/contact-models-np$np.txt"
