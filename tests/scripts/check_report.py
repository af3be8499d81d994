#!/usr/bin/python3
"""ctest of scripts/report.py (tests/scripts/CMakeLists.txt).

Usage: check_report.py SOURCE_DIR OUTPUT_DIR

Checks that report.py refuses a missing directory with one line and exit
status 1, then writes OUTPUT_DIR/report.html and checks that the page names
every key of OUTPUT_DIR/summary.json, has the sections of the energy
balance, the gauges (with the static and breathing references of the
constant pressure), the crack tips and the fragments, embeds its figures
(data: URIs, no other file referenced) and, where render.py has run, the
animation and every rendered frame.
"""
import json
import os
import re
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from script_checks import check, check_refuses_missing_directory  # noqa: E402

source, directory = sys.argv[1:3]
script = os.path.join(source, "scripts", "report.py")

check_refuses_missing_directory(script, directory)

subprocess.run([sys.executable, script, directory], check=True)
page = open(os.path.join(directory, "report.html")).read()
summary = json.load(open(os.path.join(directory, "summary.json")))
missing = [k for k in summary if "<td>%s</td>" % k not in page]
check(not missing, "all %d summary keys named (missing: %s)"
      % (len(summary), ", ".join(missing) or "none"))
for heading in ("Energy balance", "Gauges", "Crack tips",
                "Broken bonds and fragments", "Parameters"):
    check("<h2>%s" % heading in page, "section " + heading)
check("static Lame hoop strain" in page and "breathing mode" in page,
      "the gauges' static and breathing references")
sources = re.findall(r'src="([^"]*)"', page)
check(sources and all(s.startswith("data:") for s in sources),
      "%d embedded images, no external file" % len(sources))
index_file = os.path.join(directory, "render", "index.json")
if os.path.isfile(index_file):
    index = json.load(open(index_file))
    check("data:image/gif;base64," in page, "the animation embedded")
    check(page.count("data:image/png;base64,") >= len(index["frames"]) + 3,
          "every rendered frame and the figures embedded")
