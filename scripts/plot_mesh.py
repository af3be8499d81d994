#!/usr/bin/python3
"""Draw the background mesh of a meshfrac run: OUTPUT_DIR/mesh.png.

Usage: /usr/bin/python3 scripts/plot_mesh.py OUTPUT_DIR

Reads OUTPUT_DIR/tube.msh (gmsh's Python API, Debian package python3-gmsh)
and OUTPUT_DIR/parameters.prm, and draws three panels:
  1. the outer surface around the notch, unrolled (x against r_o * angle),
     with the notch faces in red;
  2. the cross-section of the wall at the notch's near end: the tube end
     face x = 0 (grey) with the slot's end face (red) on top;
  3. the axial cell length along the tube (the grading).
"""
import math
import re
import sys

import gmsh
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import PolyCollection  # noqa: E402

INNER, OUTER, NOTCH, IGNITION = 1, 2, 3, 4


def read_geometry(prm_file):
    """The numeric Geometry entries of parameters.prm as a dict."""
    values, section = {}, []
    for line in open(prm_file):
        line = line.split("#")[0].strip()
        if line.startswith("subsection"):
            section.append(line.split(None, 1)[1])
        elif line == "end":
            section.pop()
        elif line.startswith("set") and section and section[0] == "Geometry":
            name, value = re.match(r"set\s+(.*?)\s*=\s*(.*)", line).groups()
            try:
                values[name] = float(value)
            except ValueError:  # a choice (Mesh/Slot sector, ...)
                pass
    return values


def faces_of_group(tag, coordinates):
    """The quadrilateral faces of physical surface group tag: (n, 4, 3) array."""
    faces = []
    for entity in gmsh.model.getEntitiesForPhysicalGroup(2, tag):
        types, _, nodes = gmsh.model.mesh.getElements(2, entity)
        for element_type, element_nodes in zip(types, nodes):
            if element_type == 3:  # 4-node quadrangle
                faces.append(coordinates[np.asarray(element_nodes, dtype=np.int64)].reshape(-1, 4, 3))
    return np.concatenate(faces) if faces else np.zeros((0, 4, 3))


def main(directory):
    geometry = read_geometry(directory + "/parameters.prm")
    ro = 0.5 * geometry["Outer diameter"]
    ri = ro - geometry["Wall thickness"]
    x_notch = geometry["Notch axial position"]
    half_length = 0.5 * geometry["Notch length"]

    gmsh.initialize()
    gmsh.option.setNumber("General.Terminal", 0)
    gmsh.open(directory + "/tube.msh")
    tags, xyz, _ = gmsh.model.mesh.getNodes()
    coordinates = np.zeros((int(tags.max()) + 1, 3))
    coordinates[tags.astype(np.int64)] = xyz.reshape(-1, 3)
    outer = faces_of_group(OUTER, coordinates)
    notch = faces_of_group(NOTCH, coordinates)
    inner = faces_of_group(INNER, coordinates)
    ends = faces_of_group(IGNITION, coordinates)
    gmsh.finalize()

    mm = 1e3
    figure, axes = plt.subplots(1, 3, figsize=(16, 5))

    # 1. Unrolled outer surface around the notch (and the notch faces seen from outside).
    window = max(3 * half_length, 0.01)
    def unrolled(faces):
        angle = np.arctan2(faces[..., 2], faces[..., 1])
        return np.stack([(faces[..., 0] - x_notch) * mm, ro * angle * mm], axis=-1)
    near = np.abs(outer[:, :, 0].mean(axis=1) - x_notch) < window
    near &= np.abs(np.arctan2(outer[:, :, 2], outer[:, :, 1])).max(axis=1) < 0.5
    axes[0].add_collection(PolyCollection(unrolled(outer[near]), facecolor="0.9", edgecolor="k", linewidth=0.3))
    if len(notch):
        axes[0].add_collection(PolyCollection(unrolled(notch), facecolor="tab:red", edgecolor="tab:red", linewidth=0.3))
    axes[0].set_xlim(-window * mm, window * mm)
    axes[0].set_ylim(-0.5 * ro * mm, 0.5 * ro * mm)
    axes[0].set_xlabel("x - notch centre [mm]")
    axes[0].set_ylabel("arc length on the outer surface [mm]")
    axes[0].set_title("outer surface around the notch (red: notch faces)")

    # 2. The wall's cross-section near angle 0: end face x = 0 and the slot end face.
    def section(faces):
        return np.stack([faces[..., 2] * mm, faces[..., 1] * mm], axis=-1)
    near_zero = np.abs(ends[:, :, 2]).max(axis=1) < 4 * geometry["Wall thickness"]
    axes[1].add_collection(PolyCollection(section(ends[near_zero]), facecolor="0.85", edgecolor="k", linewidth=0.5))
    if len(notch):
        start = np.abs(notch[:, :, 0] - (x_notch - half_length)).max(axis=1) < 1e-12
        axes[1].add_collection(PolyCollection(section(notch[start]), facecolor="tab:red", edgecolor="k", linewidth=0.5, alpha=0.8))
    width = 3 * geometry["Wall thickness"] * mm
    axes[1].set_xlim(-width, width)
    axes[1].set_ylim(ri * mm - 0.3 * width, ro * mm + 0.3 * width)
    axes[1].set_aspect("equal")
    axes[1].set_xlabel("z [mm]")
    axes[1].set_ylabel("y [mm]")
    axes[1].set_title("wall cross-section at angle 0 (red: slot)")

    # 3. Axial cell length along the tube, from the inner surface's nodes.
    x = np.unique(np.round(inner[:, :, 0].ravel(), 12))
    axes[2].plot(0.5 * (x[1:] + x[:-1]), np.diff(x) * mm, ".-", markersize=2)
    axes[2].axvspan(x_notch - half_length, x_notch + half_length, color="tab:red", alpha=0.3, label="notch")
    axes[2].set_xlabel("x [m]")
    axes[2].set_ylabel("axial cell length [mm]")
    axes[2].set_title("axial grading (%d cells along the tube)" % (len(x) - 1))
    axes[2].legend()

    figure.suptitle("meshfrac background mesh: %s" % directory)
    figure.tight_layout()
    figure.savefig(directory + "/mesh.png", dpi=120)
    print("plot_mesh.py: wrote %s/mesh.png" % directory)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_mesh.py OUTPUT_DIR")
    main(sys.argv[1])
