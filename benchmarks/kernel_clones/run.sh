#!/bin/bash
# The x86-64-v4 clones of the explicit step's kernels against the portable
# kernels (include/meshfrac/core/kernel_clones.h): builds meshfrac a second
# time with -DMESHFRAC_KERNEL_CLONES=OFF, runs the tube_125k benchmark set-up
# (benchmarks/explicit_throughput/tube_125k.prm) with fracture on and the
# Zhou model on 1 rank with both, alternating, and
# - checks that statistics.csv and gauges.csv are bitwise the same (exit 1
#   if not): the clones round as the portable code;
# - prints the particle-steps/s of both and their ratio per round.
#
#     bash benchmarks/kernel_clones/run.sh [build_dir]
#
# build_dir (default: build/ next to benchmarks/) holds the default build;
# the portable build goes to build_dir/benchmarks/kernel_clones/build (about
# 6 minutes on 2 cores; ccache keeps it for the next time), the runs next
# to it. ROUNDS (default 2) alternating rounds, about 45 s each.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
source_dir=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$source_dir/build}" && pwd)
rounds=${ROUNDS:-2}
python=/usr/bin/python3
[ -x "$python" ] || python=python3
work=$build/benchmarks/kernel_clones
portable=$work/build
mkdir -p "$work"

cmake -S "$source_dir" -B "$portable" -DCMAKE_BUILD_TYPE=Release \
  -DMESHFRAC_KERNEL_CLONES=OFF > "$work/configure.log"
cmake --build "$portable" -j2 --target meshfrac > "$work/build.log"

cd "$work"
sed "s|^set Output directory = .*|set Output directory = OUT|" \
  "$source_dir/benchmarks/explicit_throughput/tube_125k.prm" > base.prm
printf 'subsection Fracture\n  set Enable = true\nend\nsubsection Material\n  set Model = Zhou viscoplastic\nend\n' >> base.prm

rate() {
  "$python" -c "import json; print(json.load(open('$1/summary.json'))['particle_steps_per_second'])"
}

status=0
for round in $(seq "$rounds"); do
  for variant in clones portable; do
    executable=$build/meshfrac
    [ "$variant" = portable ] && executable=$portable/meshfrac
    sed "s|OUT|${variant}_r$round|" base.prm > "${variant}_r$round.prm"
    "$executable" "${variant}_r$round.prm" > "${variant}_r$round.log" 2>&1 ||
      { cat "${variant}_r$round.log"; exit 1; }
  done
  for file in statistics.csv gauges.csv; do
    if ! cmp -s "clones_r$round/$file" "portable_r$round/$file"; then
      echo "kernel_clones: $file differs between the clones and the portable kernels (round $round)" >&2
      status=1
    fi
  done
  clones=$(rate "clones_r$round")
  portable_rate=$(rate "portable_r$round")
  "$python" -c "print('round $round: clones %.4g, portable %.4g particle-steps/s, ratio %.3f' % ($clones, $portable_rate, $clones / $portable_rate))"
done
[ $status -eq 0 ] && echo "kernel_clones: statistics.csv and gauges.csv bitwise the same in every round"
echo "load average at the end: $(cut -d' ' -f1-3 /proc/loadavg)"
exit $status
