#!/bin/bash
# EFG against Mindlin shell on prm/unnotched_elastic.prm (doc/shell.md,
# "EFG against shell"): runs the prm with both methods, each at its own
# Geometry/Mesh/Cell size, and compares the gauges with compare_runs.py.
#
#   scripts/efg_vs_shell.sh EFG_CELL_SIZE SHELL_CELL_SIZE OUTPUT_DIR [RANKS]
#
# writes OUTPUT_DIR/efg, OUTPUT_DIR/shell, OUTPUT_DIR/compare.png and
# OUTPUT_DIR/compare.md. Run from the repository root with build/meshfrac.
set -euo pipefail
if [ $# -lt 3 ]; then
  echo "usage: $0 EFG_CELL_SIZE SHELL_CELL_SIZE OUTPUT_DIR [RANKS]" >&2
  exit 1
fi
efg_size=$1
shell_size=$2
out=$3
ranks=${4:-1}
mkdir -p "$out"
# The prm with one method, cell size and output directory.
variant() {
  sed -e "s|Method = EFG|Method = $1|" \
      -e "s|Output directory = unnotched_elastic|Output directory = $out/$2|" \
      -e "s|Cell size = 2e-3|Cell size = $3|" \
      prm/unnotched_elastic.prm > "$out/$2.prm"
  grep -q "Cell size = $3" "$out/$2.prm" || {
    echo "$0: prm/unnotched_elastic.prm has no 'Cell size = 2e-3' line" >&2
    exit 1
  }
  mpirun -np "$ranks" build/meshfrac "$out/$2.prm"
}
variant EFG efg "$efg_size"
variant "Mindlin shell" shell "$shell_size"
/usr/bin/python3 scripts/compare_runs.py "$out/efg" "$out/shell" \
  --labels "EFG $efg_size" "shell $shell_size" \
  --png "$out/compare.png" --table "$out/compare.md" --crossings
