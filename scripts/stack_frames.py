#!/usr/bin/python3
"""Stack PNG frames (e.g. render.py's FIELD_NNN.png) into one picture.

Usage: /usr/bin/python3 scripts/stack_frames.py OUTPUT.png FRAME.png [...]
                                                [--columns N]

The frames (all of the same size) go row by row, N per row (default 1: one
above the other), into OUTPUT.png, at their own resolution. Bad input stops
it with one line and exit status 1.
"""
import argparse
import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.image as image  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from meshfrac_output import fail  # noqa: E402

PROGRAM = "stack_frames.py"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("output")
    parser.add_argument("frames", nargs="+")
    parser.add_argument("--columns", type=int, default=1)
    args = parser.parse_args()
    if args.columns < 1:
        fail(PROGRAM, "--columns %d must be at least 1" % args.columns)
    frames = []
    for name in args.frames:
        if not os.path.isfile(name):
            fail(PROGRAM, "%s: no such frame" % name)
        frame = image.imread(name)
        if frame.ndim == 2:
            frame = np.stack([frame] * 3, axis=-1)
        if frame.shape[2] == 3:
            frame = np.concatenate([frame, np.ones(frame.shape[:2] + (1,))],
                                   axis=2)
        frames.append(frame)
    if any(f.shape != frames[0].shape for f in frames):
        fail(PROGRAM, "the frames differ in size: %s"
             % ", ".join("%dx%d" % (f.shape[1], f.shape[0]) for f in frames))
    blank = np.ones_like(frames[0])
    rows = []
    for start in range(0, len(frames), args.columns):
        row = frames[start:start + args.columns]
        row += [blank] * (args.columns - len(row))
        rows.append(np.concatenate(row, axis=1))
    image.imsave(args.output, np.concatenate(rows, axis=0))


if __name__ == "__main__":
    main()
