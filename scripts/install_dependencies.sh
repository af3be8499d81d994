#!/bin/bash
# Install what meshfrac needs on Debian 12 (bookworm): deal.II 9.4 (with
# Trilinos, p4est, PETSc, MPI, gmsh API), gmsh, Eigen, numdiff for the tests,
# ccache, doxygen (make doc), Debian's python3 plotting packages, and
# ParaView with its Python module and xvfb for scripts/render.py (GIF
# animations through Pillow; the optional --mp4 needs ffmpeg, not installed
# here). Runs apt-get as root, or through sudo. With --benchmarks also the
# peers of benchmarks/ (LAMMPS for explicit_throughput, GNU time).
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake ccache libdeal.ii-dev gmsh libgmsh-dev python3-gmsh \
  libeigen3-dev numdiff openmpi-bin doxygen \
  python3 python3-numpy python3-scipy python3-matplotlib python3-pil \
  paraview python3-paraview xvfb xauth > /dev/null
if [ "${1:-}" = "--benchmarks" ]; then
  $SUDO apt-get install -y -qq --no-install-recommends lammps time > /dev/null
fi
