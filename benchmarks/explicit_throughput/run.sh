#!/bin/bash
# Explicit EFG step throughput of meshfrac against LAMMPS peri/lps on the same
# 125,349-particle tube (issue 4), 1 and 2 MPI ranks:
#
#     bash benchmarks/explicit_throughput/run.sh [build_dir]
#
# build_dir (default: build/ next to benchmarks/) holds the meshfrac
# executable; the runs go to build_dir/benchmarks/explicit_throughput/. The
# codes alternate: meshfrac (cell Gauss, then nodal integration) 1 rank,
# LAMMPS 1 rank, the same on 2 ranks (ROUNDS=n repeats the sequence). Prints the table and the
# ratios meshfrac / LAMMPS and writes results.md next to this script
# (RESULTS=file writes elsewhere). Environment: LMP (the LAMMPS executable,
# default lmp), LAMMPS_STEPS (default 200), RANKS (default "1 2").
# Takes about 7 minutes on 2 cores.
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
results=${RESULTS:-$here/results.md}

for tool in "$meshfrac" "$lmp" mpirun; do
  if ! command -v "$tool" > /dev/null; then
    echo "run.sh: error: $tool not found (build meshfrac; apt-get install lammps openmpi-bin)" >&2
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

# The tube of tube_125k.prm; the LAMMPS lattice has meshfrac's layout:
# 3 particle layers through the wall (2 cells), n_theta around as the mesher
# counts them (2 x ceil(half arc at mean radius / cell size) + 1 slot-sector
# cell), and n_axial = N / (3 n_theta) with N from meshfrac's summary.json.
length=0.328
n_radial=3
n_theta=$("$python" -c "
import math
r_o = 0.5 * 0.0413; r_m = r_o - 0.5 * 0.00089; h = 1e-3
w = min(h, 0.5 * r_o)
print(2 * math.ceil(r_m * (math.pi - math.asin(0.5 * w / r_m)) / h) + 1)")

: > runs.txt
for round in $(seq "$rounds"); do
  for np in $ranks_list; do
    for variant in gauss nodal; do
      dir=meshfrac_${variant}_np${np}_r${round}
      sed "s|^set Output directory = .*|set Output directory = $dir|" \
        "$here/tube_125k.prm" > "$dir.prm"
      if [ $variant = nodal ]; then
        printf 'subsection EFG\n  set Integration = particles\nend\n' >> "$dir.prm"
      fi
      command="mpirun -np $np $meshfrac $dir.prm"
      echo "== $command"
      $command > "$dir.log" 2>&1 || { cat "$dir.log"; exit 1; }
      tail -1 "$dir.log"
      echo "meshfrac-$variant $np $work/$dir/summary.json $command" >> runs.txt
    done

    if [ ! -f lammps/tube.data ]; then
      n_particles=$("$python" -c "import json; print(json.load(open('$dir/summary.json'))['n_particles'])")
      n_axial=$(( n_particles / (n_radial * n_theta) ))
      if [ $(( n_radial * n_theta * n_axial )) -ne "$n_particles" ]; then
        echo "run.sh: error: meshfrac has $n_particles particles, not 3 x $n_theta x n_axial:" \
             "the LAMMPS lattice would differ" >&2
        exit 1
      fi
      "$python" "$here/lammps_tube.py" --length $length --n-radial $n_radial \
        --n-theta "$n_theta" --n-axial $n_axial --steps "$lammps_steps" --dir lammps
    fi
    log=lammps_np${np}_r${round}.lammps
    command="mpirun -np $np $lmp -in in.tube -log $log -screen none"
    echo "== (cd lammps && $command)"
    (cd lammps && $command) || exit 1
    grep "Loop time" "lammps/$log"
    echo "lammps $np $work/lammps/$log (cd lammps && $command)" >> runs.txt
  done
done

versions="meshfrac $meshfrac_version,"
versions="$versions LAMMPS $(grep -h -m1 '^LAMMPS (' lammps/lammps_np*_r1.lammps | head -1 | sed 's/.*LAMMPS (\(.*\))/\1/')"
"$python" "$here/report.py" runs.txt --output "$results" --load "$load" \
  --load-end "$(cut -d' ' -f1-3 /proc/loadavg)" --versions "$versions" --work "$work"
echo "wrote $results"
