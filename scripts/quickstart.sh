#!/bin/bash
# The README's first command: install the dependencies, build meshfrac
# (Release), run the default demo (prm/demo.prm), render it in 3D
# (scripts/render.py: output/demo/render/, PNGs and a GIF animation) and
# write its report (scripts/report.py: output/demo/report.html, one
# self-contained page; doc/user_guide.md).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_dependencies.sh
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release > build.log
cmake --build build -j"$(nproc)" >> build.log
ranks=$(( $(nproc) < 2 ? 1 : 2 ))
mpirun -np "$ranks" ./build/meshfrac prm/demo.prm
/usr/bin/python3 scripts/plot_mesh.py output/demo
/usr/bin/python3 scripts/plot_fracture.py output/demo 0.02 0.14
/usr/bin/python3 scripts/render.py output/demo
/usr/bin/python3 scripts/report.py output/demo
echo "quickstart: done; open $PWD/output/demo/report.html (the 3D renders and" \
  "the animation are in output/demo/render/; the guide is doc/user_guide.md)"
