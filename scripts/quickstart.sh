#!/bin/bash
# The README's first command: install the dependencies, build meshfrac
# (Release) and run the default demo (prm/demo.prm); the pictures and the
# summary land in output/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log
cmake --build build -j"$(nproc)" >> build.log
ranks=$(( $(nproc) < 2 ? 1 : 2 ))
mpirun -np "$ranks" ./build/meshfrac prm/demo.prm
/usr/bin/python3 scripts/plot_mesh.py output/demo
/usr/bin/python3 scripts/plot_fracture.py output/demo 0.04 0.11
echo "quickstart: done; see output/demo/summary.json, fracture.png and mesh.png"
