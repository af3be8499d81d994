#!/usr/bin/python3
"""ctest of scripts/stack_frames.py (tests/scripts/CMakeLists.txt).

Usage: check_stack_frames.py SOURCE_DIR WORK_DIR

Three 4 x 3 frames of distinct colours, stacked in 2 columns: the picture is
8 x 6 with each frame's pixels where they belong and white in the empty
place; frames of different sizes and a missing frame are refused with one
line and exit status 1.
"""
import os
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.image as image  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_checks import check  # noqa: E402

source, work = sys.argv[1:3]
script = os.path.join(source, "scripts", "stack_frames.py")
os.makedirs(work, exist_ok=True)
colours = [(1, 0, 0), (0, 1, 0), (0, 0, 1)]
names = []
for k, colour in enumerate(colours):
    frame = np.zeros((3, 4, 4))
    frame[:, :, :3] = colour
    frame[:, :, 3] = 1
    names.append(os.path.join(work, "frame_%d.png" % k))
    image.imsave(names[-1], frame)
out = os.path.join(work, "stacked.png")
run = subprocess.run([sys.executable, script, out, *names, "--columns", "2"],
                     capture_output=True, text=True)
check(run.returncode == 0, "stacked (exit status %d %s)"
      % (run.returncode, run.stderr.strip()))
stacked = image.imread(out)
check(stacked.shape[:2] == (6, 8), "2 x 2 frames of 4 x 3: %s" % (
    stacked.shape,))
places = [(0, 0), (0, 4), (3, 0)]
for (row, column), colour in zip(places, colours):
    block = stacked[row:row + 3, column:column + 4, :3]
    check(np.allclose(block, colour), "frame of colour %s in place" % (
        colour,))
check(np.allclose(stacked[3:, 4:, :3], 1), "the empty place white")

small = os.path.join(work, "small.png")
image.imsave(small, np.ones((2, 2, 4)))
for arguments, what in (([names[0], small], "frames of different sizes"),
                        ([names[0], os.path.join(work, "none.png")],
                         "a missing frame")):
    bad = subprocess.run([sys.executable, script, out, *arguments],
                         capture_output=True, text=True)
    check(bad.returncode == 1 and len(bad.stderr.strip().splitlines()) == 1,
          "%s refused: %s" % (what, bad.stderr.strip()))
