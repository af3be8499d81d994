#!/usr/bin/python3
"""ctest of scripts/plot_mesh.py (tests/scripts/CMakeLists.txt).

Usage: check_plot_mesh.py SOURCE_DIR OUTPUT_DIR

On the small EFG run: plot_mesh.py reads its parameters.prm (numeric
Geometry entries and choices such as Mesh/Slot sector) and tube.msh and
writes a non-empty mesh.png with exit status 0.
"""
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_checks import check  # noqa: E402

source, directory = sys.argv[1:3]
png = os.path.join(directory, "mesh.png")
if os.path.exists(png):
    os.remove(png)
run = subprocess.run([sys.executable,
                      os.path.join(source, "scripts", "plot_mesh.py"),
                      directory], capture_output=True, text=True)
check(run.returncode == 0, "exit status %d %s" % (run.returncode,
                                                   run.stderr.strip()[-300:]))
check(os.path.isfile(png) and os.path.getsize(png) > 10000,
      "mesh.png written (%d bytes)"
      % (os.path.getsize(png) if os.path.isfile(png) else 0))
