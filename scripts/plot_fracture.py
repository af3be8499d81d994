#!/usr/bin/python3
"""Picture of a meshfrac EFG run: OUTPUT_DIR/fracture.png.

Reads the last step of OUTPUT_DIR/solution.pvd (deal.II's zlib-compressed
binary VTU pieces, read here without VTK) and draws
  left:  the unrolled tube, axial position against angle from the notch, each
         particle coloured by its damage (broken over initial bonds) - or, if
         nothing has broken, by its equivalent plastic strain;
  right: the deformed particles near the notch (true scale), coloured by the
         same field, seen along the tube axis.
Usage: /usr/bin/python3 scripts/plot_fracture.py OUTPUT_DIR [x_min x_max]
"""
import base64
import json
import os
import re
import struct
import sys
import xml.etree.ElementTree as ET
import zlib

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np


def decode(text, dtype):
    """One deal.II binary DataArray: base64 header of 4 uint32 (1 block, its
    size, last size, compressed size), then the base64 zlib block."""
    text = text.strip()
    header = base64.b64decode(text[:24])
    n_blocks, _, _, compressed = struct.unpack("<4I", header)
    assert n_blocks == 1, "one compressed block expected"
    data = zlib.decompress(base64.b64decode(text[24:]))
    return np.frombuffer(data, dtype=dtype)


def read_vtu(filename):
    """Points and point-data arrays of one VTU piece."""
    types = {"Float32": "<f4", "Float64": "<f8"}
    piece = ET.parse(filename).getroot().find("UnstructuredGrid/Piece")
    points_array = piece.find("Points/DataArray")
    points = decode(points_array.text, types[points_array.get("type")])
    fields = {}
    for array in piece.find("PointData"):
        values = decode(array.text, types[array.get("type")])
        n = int(array.get("NumberOfComponents", "1"))
        fields[array.get("Name")] = values.reshape(-1, n) if n > 1 else values
    return points.reshape(-1, 3), fields


def records(directory, name):
    """The DataSet records (time steps) of NAME.pvd."""
    pvd = ET.parse(os.path.join(directory, name + ".pvd")).getroot()
    return pvd.findall("Collection/DataSet")


def last_step(directory, name):
    """Time and the merged pieces of the last record of NAME.pvd."""
    return read_record(directory, records(directory, name)[-1])


def read_record(directory, record):
    """Time and the merged pieces of one record of a .pvd file."""
    pvtu = os.path.join(directory, record.get("file"))
    pieces = [p.get("Source")
              for p in ET.parse(pvtu).getroot().iter("Piece")]
    points, fields = [], {}
    for piece in pieces:
        p, f = read_vtu(os.path.join(directory, piece))
        points.append(p)
        for key, value in f.items():
            fields.setdefault(key, []).append(value)
    return (float(record.get("timestep")), np.concatenate(points),
            {k: np.concatenate(v) for k, v in fields.items()})


def main():
    directory = sys.argv[1]
    time, X, fields = last_step(directory, "solution")
    u, damage = fields["displacement"], fields["damage"]
    summary = json.load(open(os.path.join(directory, "summary.json")))
    angle = np.degrees(np.arctan2(X[:, 2], X[:, 1]))
    x_min, x_max = (float(sys.argv[2]), float(sys.argv[3])) \
        if len(sys.argv) > 3 else (X[:, 0].min(), X[:, 0].max())
    near = (X[:, 0] >= x_min) & (X[:, 0] <= x_max)

    figure, (unrolled, section) = plt.subplots(
        1, 2, figsize=(13, 5), gridspec_kw={"width_ratios": [2, 1]})
    if damage.max() > 0:
        field, label, top = damage, "damage (broken / initial bonds)", 0.5
    else:
        field = fields["equivalent_plastic_strain"]
        label, top = "equivalent plastic strain (no bond broken)", None
    order = np.argsort(field)
    shown = order[near[order]]
    image = unrolled.scatter(X[shown, 0] * 1e3, angle[shown], c=field[shown],
                             s=2, cmap="inferno_r", vmin=0, vmax=top)
    unrolled.set_xlabel("axial position x [mm]")
    unrolled.set_ylabel("angle from the notch [deg]")
    unrolled.set_title("damage at t = %.1f us: %d broken bonds, %d fragments"
                       % (time * 1e6, summary.get("broken_bonds", 0),
                          summary.get("fragments", 0)))
    figure.colorbar(image, ax=unrolled, label=label)

    x = X + u
    section.scatter(x[shown, 1] * 1e3, x[shown, 2] * 1e3, c=field[shown],
                    s=1, cmap="inferno_r", vmin=0, vmax=top)
    section.set_aspect("equal")
    section.set_xlabel("y [mm] (notch at +y)")
    section.set_ylabel("z [mm]")
    section.set_title("deformed particles, %.0f < x < %.0f mm"
                      % (x_min * 1e3, x_max * 1e3))
    figure.tight_layout()
    out = os.path.join(directory, "fracture.png")
    figure.savefig(out, dpi=120)
    print("plot_fracture: wrote", out)


if __name__ == "__main__":
    main()
