#!/bin/bash
# Install what meshfrac needs on Debian 12 (bookworm): deal.II 9.4 (with
# Trilinos, p4est, PETSc, MPI, gmsh API), gmsh, Eigen, numdiff for the tests,
# ccache, doxygen (make doc), and Debian's python3 plotting packages. Runs
# apt-get as root, or through sudo.
set -euo pipefail
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  build-essential cmake ccache libdeal.ii-dev gmsh libgmsh-dev python3-gmsh \
  libeigen3-dev numdiff openmpi-bin doxygen \
  python3 python3-numpy python3-scipy python3-matplotlib > /dev/null
