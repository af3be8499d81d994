#!/bin/bash
# Explicit EFG step throughput and memory of meshfrac against LAMMPS
# peri/lps (issues 4 and 18), 1 and 2 MPI ranks, in two set-ups side by side:
#
# - tube_125k: a 0.328 m tube section with the same 125,349 particles in both
#   codes (meshfrac's mesh vertices; LAMMPS on the same cylindrical lattice);
# - section_03mm: the standard peridynamic one, a 30 mm section, LAMMPS on a
#   simple cubic lattice of 0.3 mm (horizon 3.015 spacings, ~110 bonds per
#   particle), meshfrac with 0.3 mm cells.
#
#     bash benchmarks/explicit_throughput/run.sh [build_dir]
#
# build_dir (default: build/ next to benchmarks/) holds the meshfrac
# executable; the runs go to build_dir/benchmarks/explicit_throughput/. Per
# round, rank count and set-up the codes alternate: the meshfrac variants
# (nodal: the default EFG entries, stabilised nodal integration on
# ellipsoidal supports; gauss: EFG/Integration = cell Gauss; both elastic,
# fracture off; gauss-fracture, nodal-fracture: the same with
# Fracture/Enable = true and the default Zhou model), then
# LAMMPS. Prints the tables and the ratios meshfrac / LAMMPS and writes
# results.md next to this script (RESULTS=file writes elsewhere).
# Environment: LMP (the LAMMPS executable, default lmp), LAMMPS_STEPS
# (default 200), RANKS (default "1 2"), ROUNDS (default 1), SETUPS (default
# "tube_125k section_03mm"), VARIANTS (default "gauss nodal gauss-fracture
# nodal-fracture"). Takes about 25 minutes on 2 cores.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=$(cd "${1:-$here/../../build}" && pwd)
meshfrac=$build/meshfrac
lmp=${LMP:-lmp}
python=/usr/bin/python3
[ -x "$python" ] || python=python3
lammps_steps=${LAMMPS_STEPS:-200}
ranks_list=${RANKS:-"1 2"}
rounds=${ROUNDS:-1}
setups=${SETUPS:-"tube_125k section_03mm"}
variants=${VARIANTS:-"gauss nodal gauss-fracture nodal-fracture"}
results=${RESULTS:-$here/results.md}

for tool in "$meshfrac" "$lmp" mpirun /usr/bin/time; do
  if ! command -v "$tool" > /dev/null; then
    echo "run.sh: error: $tool not found (build meshfrac; apt-get install lammps openmpi-bin time)" >&2
    exit 1
  fi
done

export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
work=$build/benchmarks/explicit_throughput
rm -rf "$work"
mkdir -p "$work"
cd "$work"
load=$(cut -d' ' -f1-3 /proc/loadavg)
# The version of the runs (taken before them: the tree may change meanwhile).
meshfrac_version=$(git -C "$here" describe --always --dirty 2>/dev/null || echo unknown)

# tube_125k: the LAMMPS lattice has meshfrac's layout: 3 particle layers
# through the wall (2 cells), n_theta around as the mesher counts them
# (2 x ceil(half arc at mean radius / cell size) + 1 slot-sector cell), and
# n_axial = N / (3 n_theta) with N from meshfrac's summary.json.
write_lammps_peer() {
  local setup=$1 summary=$2
  case $setup in
    tube_125k)
      local n_radial=3 n_theta n_particles n_axial
      n_theta=$("$python" -c "
import math
r_o = 0.5 * 0.0413; r_m = r_o - 0.5 * 0.00089; h = 1e-3
w = min(h, 0.5 * r_o)
print(2 * math.ceil(r_m * (math.pi - math.asin(0.5 * w / r_m)) / h) + 1)")
      n_particles=$("$python" -c "import json; print(json.load(open('$summary'))['n_particles'])")
      n_axial=$(( n_particles / (n_radial * n_theta) ))
      if [ $(( n_radial * n_theta * n_axial )) -ne "$n_particles" ]; then
        echo "run.sh: error: meshfrac has $n_particles particles, not 3 x $n_theta x n_axial:" \
             "the LAMMPS lattice would differ" >&2
        exit 1
      fi
      "$python" "$here/lammps_tube.py" --length 0.328 --n-radial $n_radial \
        --n-theta "$n_theta" --n-axial $n_axial --steps "$lammps_steps" --dir "lammps_$setup" ;;
    section_03mm)
      "$python" "$here/lammps_tube.py" --lattice cubic --spacing 3e-4 --length 0.03 \
        --steps "$lammps_steps" --dir "lammps_$setup" ;;
  esac
}

: > runs.txt
for round in $(seq "$rounds"); do
  for np in $ranks_list; do
    for setup in $setups; do
      summary=
      for variant in $variants; do
        dir=${setup}_${variant}_np${np}_r${round}
        sed "s|^set Output directory = .*|set Output directory = $dir|" \
          "$here/$setup.prm" > "$dir.prm"
        case $variant in
          gauss*) printf 'subsection EFG\n  set Integration = cell Gauss\nend\n' >> "$dir.prm" ;;
        esac
        case $variant in
          *-fracture) printf 'subsection Fracture\n  set Enable = true\nend\nsubsection Material\n  set Model = Zhou viscoplastic\nend\n' >> "$dir.prm" ;;
        esac
        command="mpirun -np $np $meshfrac $dir.prm"
        echo "== $command"
        $command > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
        tail -1 "$dir.log"
        summary=$work/$dir/summary.json
        echo "meshfrac-$variant $setup $np $summary $command" >> runs.txt
      done

      [ -f "lammps_$setup/tube.data" ] || write_lammps_peer "$setup" "$summary"
      log=lammps_np${np}_r${round}.lammps
      # The peak resident memory of every rank (kB), as meshfrac's summary.json
      # reports its own.
      command="mpirun -np $np sh -c 'exec /usr/bin/time -f %M -o $log.memory.\$OMPI_COMM_WORLD_RANK $lmp -in in.tube -log $log -screen none'"
      echo "== (cd lammps_$setup && $command)"
      (cd "lammps_$setup" && eval "$command") || exit 1
      grep "Loop time" "lammps_$setup/$log"
      echo "lammps $setup $np $work/lammps_$setup/$log (cd lammps_$setup && $command)" >> runs.txt
    done
  done
done

versions="meshfrac $meshfrac_version,"
versions="$versions LAMMPS $(grep -h -m1 '^LAMMPS (' lammps_*/lammps_np*_r1.lammps | head -1 | sed 's/.*LAMMPS (\(.*\))/\1/')"
"$python" "$here/report.py" runs.txt --output "$results" --load "$load" \
  --load-end "$(cut -d' ' -f1-3 /proc/loadavg)" --versions "$versions" --work "$work"
echo "wrote $results"
