#!/usr/bin/python3
"""ctest of scripts/render.py (tests/scripts/CMakeLists.txt).

Usage: check_render.py SOURCE_DIR OUTPUT_DIR WIDTH HEIGHT FRAMES

Exits 77 (ctest: skipped), saying so, where ParaView's Python module is not
installed. Otherwise checks that render.py refuses a missing directory with
one line and exit status 1, then renders OUTPUT_DIR at WIDTHxHEIGHT and
checks render/index.json: FRAMES frames, each PNG of exactly WIDTHxHEIGHT
pixels and not of one colour (the structure is drawn: more than 1% of the
pixels differ from the white background), the GIF with FRAMES frames of
the same size, and, where the run wrote crack facets, that every frame drew
as many facet cells as the run wrote at its time.
"""
import importlib.util
import json
import os
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_checks import check, check_refuses_missing_directory  # noqa: E402

from PIL import Image

source, directory, width, height, n_frames = sys.argv[1:6]
size, n_frames = (int(width), int(height)), int(n_frames)
if importlib.util.find_spec("paraview") is None:
    print("check_render: skipped: ParaView's Python module is not installed "
          "(apt-get install paraview python3-paraview xvfb)")
    sys.exit(77)
script = os.path.join(source, "scripts", "render.py")

check_refuses_missing_directory(script, directory)

subprocess.run([sys.executable, script, directory, "--size",
                "%dx%d" % size], check=True)
index = json.load(open(os.path.join(directory, "render", "index.json")))
check(len(index["frames"]) == n_frames,
      "%d frames (expected %d)" % (len(index["frames"]), n_frames))
for frame in index["frames"]:
    image = Image.open(os.path.join(directory, "render", frame["file"]))
    check(image.size == size, "%s is %dx%d" % (frame["file"], *image.size))
    pixels = list(image.convert("L").getdata())
    drawn = sum(1 for p in pixels if p < 250) / len(pixels)
    check(drawn > 0.01, "%s: %.1f%% of the pixels drawn"
          % (frame["file"], 100 * drawn))
animation = Image.open(os.path.join(directory, "render", index["animation"]))
check(animation.size == size and animation.n_frames == n_frames,
      "%s: %d frames of %dx%d" % (index["animation"], animation.n_frames,
                                  *animation.size))

crack_record = os.path.join(directory, "crack.pvd")
if os.path.isfile(crack_record):
    # The facet cells ParaView drew in each frame against those the run
    # wrote into the record's pieces at that time (a piece VTK cannot read,
    # as deal.II writes one for a patch without a reference cell, draws none).
    import re
    records = [(float(t), f) for t, f in re.findall(
        r'timestep="([^"]+)"[^>]*file="([^"]+)"', open(crack_record).read())]
    for frame in index["frames"]:
        _, record = min(records, key=lambda r: abs(r[0] - frame["time"]))
        pieces = re.findall(r'Source="([^"]+)"', open(
            os.path.join(directory, record)).read())
        written = sum(int(re.search(r'NumberOfCells="(\d+)"', open(
            os.path.join(directory, p)).read()).group(1)) for p in pieces)
        check(written > 0 and frame.get("crack_cells") == written,
              "%s: %s crack facet cells drawn of %d written"
              % (frame["file"], frame.get("crack_cells"), written))
