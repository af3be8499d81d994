#!/bin/bash
# Mesh objectivity of the crack-tip model (issue 17): the onset and kink runs
# of tests/fracture/fracture_tip_onset and fracture_tip_kink at the tests'
# particle spacing h = 0.5 mm and at h/2, on 2 MPI ranks:
#
#     bash benchmarks/crack_tip_objectivity/run.sh [build_dir]
#
# build_dir (default: build/ next to benchmarks/) must be configured with
# -DMESHFRAC_BENCHMARKS=ON (the script builds the program). Writes results.md
# next to this script (RESULTS=file writes elsewhere); REFINEMENTS (default
# "1 2") and RANKS (default 2) choose the runs. Takes about 15 minutes on 2
# cores.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=$(cd "${1:-$here/../../build}" && pwd)
results=${RESULTS:-$here/results.md}
refinements=${REFINEMENTS:-"1 2"}
ranks=${RANKS:-2}
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

cmake --build "$build" --target meshfrac-benchmark-crack-tip-objectivity -j2 > /dev/null
program=$build/meshfrac-benchmark-crack-tip-objectivity
work=$build/benchmarks/crack_tip_objectivity
mkdir -p "$work"
cd "$work"
load=$(cut -d' ' -f1-3 /proc/loadavg)
start=$(date +%s)
mpirun --oversubscribe -np "$ranks" "$program" $refinements | tee table.txt
minutes=$(( ($(date +%s) - start + 30) / 60 ))
{
  echo "# Crack-tip mesh objectivity"
  echo
  echo "Made by \`bash benchmarks/crack_tip_objectivity/run.sh\` on $(date -u +%Y-%m-%d),"
  echo "$ranks MPI ranks, load average before the run: $load, $minutes min."
  echo "The runs are those of tests/fracture/fracture_tip_onset and fracture_tip_kink"
  echo "(tests/fracture/fracture_test_tools.h), at particle spacing 0.5 mm / r."
  echo
  echo '```'
  cat table.txt
  echo '```'
} > "$results"
echo "run.sh: wrote $results"
