#!/usr/bin/python3
"""One self-contained HTML page of a meshfrac run: OUTPUT_DIR/report.html.

Usage: /usr/bin/python3 scripts/report.py OUTPUT_DIR

Reads what the run left in OUTPUT_DIR (parameters.prm; summary.json,
statistics.csv, gauges.csv, crack_tips.csv and render/index.json where
present) and writes one page, the figures embedded (no other file needed):
  - the results at a glance, then every key of summary.json;
  - the parameters that differ from the defaults, and all of them;
  - the energy balance against time (statistics.csv);
  - the hoop-strain gauges (gauges.csv), with the closed-form references
    where they apply: under a constant pressure (Loading/Model = constant
    pressure) the static Lame hoop strain at mid-wall (plane strain with
    Axial constraint = fixed ends, zero axial stress with free ends) and,
    suddenly applied (Ramp time = 0), the breathing mode's
    eps_s (1 - cos omega t), omega = c / r_m with c^2 = E / (rho (1 - nu^2))
    (fixed ends) or E / rho (free ends);
  - the crack tips' positions and speeds (crack_tips.csv);
  - broken bonds and fragments against time;
  - the renders of scripts/render.py (OUTPUT_DIR/render/), if it has run.
A section whose file the run did not write says so.
"""
import base64
import html
import io
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from meshfrac_output import (fail, read_csv, read_prm,  # noqa: E402
                             require_output)

PROGRAM = "report.py"
# summary key -> (label, scale, unit) for the results at a glance
GLANCE = [
    ("steps", "time steps", 1, ""),
    ("end_time", "end time", 1e6, "us"),
    ("n_particles", "particles", 1, ""),
    ("n_mpi_ranks", "MPI ranks", 1, ""),
    ("wall_time_s", "wall time", 1, "s"),
    ("particle_steps_per_second", "particle-steps per second", 1, ""),
    ("peak_memory_bytes_sum", "peak memory (all ranks)", 1e-6, "MB"),
    ("first_failure_time", "first failure", 1e6, "us"),
    ("broken_bonds", "broken bonds", 1, ""),
    ("fragments", "fragments", 1, ""),
    ("max_crack_speed", "largest crack speed", 1, "m/s"),
    ("energy_error", "energy balance error (relative)", 1, ""),
    ("energy_account_error", "independent energy account error", 1, ""),
]


def figure_tag(figure):
    """A matplotlib figure as an embedded PNG <img>."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=100)
    import matplotlib.pyplot as plt
    plt.close(figure)
    return image_tag(buffer.getvalue(), "image/png")


def image_tag(data, mime, alt=""):
    return '<img alt="%s" src="data:%s;base64,%s">' % (
        html.escape(alt), mime, base64.b64encode(data).decode())


def table(rows, header=None):
    out = ["<table>"]
    if header:
        out.append("<tr>%s</tr>" % "".join(
            "<th>%s</th>" % html.escape(h) for h in header))
    for row in rows:
        out.append("<tr>%s</tr>" % "".join(
            "<td>%s</td>" % html.escape(str(c)) for c in row))
    out.append("</table>")
    return "\n".join(out)


def columns(path):
    """A CSV file as a dict name -> list of floats (None if missing)."""
    if not os.path.isfile(path):
        return None
    names, rows = read_csv(path)
    return {n: [r[i] for r in rows] for i, n in enumerate(names)}


def prm_defaults(path):
    """(entry, value, default) of the entries of parameters.prm whose value
    differs from the default (deal.II writes "# default: ..." after them)."""
    changed, section = [], []
    with open(path) as f:
        for line in f:
            stripped = line.strip()
            if stripped.startswith("subsection "):
                section.append(stripped.split(None, 1)[1])
            elif stripped == "end":
                section.pop()
            else:
                match = re.match(r"set\s+(.*?)\s*=\s*(.*?)\s*#\s*default:\s*"
                                 r"(.*)$", stripped)
                if match:
                    name, value, default = match.groups()
                    changed.append(("/".join(section + [name]), value,
                                    default.strip()))
    return changed


def number(prm, key):
    return float(prm[key])


def gauge_references(prm):
    """(static hoop strain, omega or None, description) of the closed form,
    or None where it does not apply."""
    if prm.get("Loading/Model") != "constant pressure":
        return None
    p = number(prm, "Loading/Pressure")
    E = number(prm, "Material/Young's modulus")
    nu = number(prm, "Material/Poisson's ratio")
    rho = number(prm, "Material/Density")
    r_o = number(prm, "Geometry/Outer diameter") / 2
    r_i = r_o - number(prm, "Geometry/Wall thickness")
    r_m = (r_i + r_o) / 2
    a = p * r_i ** 2 / (r_o ** 2 - r_i ** 2)
    s_r, s_t = a * (1 - r_o ** 2 / r_m ** 2), a * (1 + r_o ** 2 / r_m ** 2)
    fixed = prm.get("Boundary conditions/Axial constraint") == "fixed ends"
    if fixed:
        strain = (1 + nu) / E * ((1 - nu) * s_t - nu * s_r)
        c2 = E / (rho * (1 - nu ** 2))
    else:
        strain = (s_t - nu * s_r) / E
        c2 = E / rho
    static = math.log(1 + strain)
    suddenly = number(prm, "Loading/Ramp time") == 0
    omega = math.sqrt(c2) / r_m if suddenly else None
    text = ("static Lame hoop strain at mid-wall, %s: %.4g; "
            % ("plane strain (fixed ends)" if fixed else "open ends",
               static))
    text += ("breathing mode eps_s (1 - cos omega t), omega = %.4g rad/s "
             "(period %.4g us)" % (omega, 2e6 * math.pi / omega)
             if omega else "no breathing reference (the pressure is ramped)")
    return static, omega, text


def main():
    if len(sys.argv) != 2 or sys.argv[1].startswith("-"):
        fail(PROGRAM, "usage: /usr/bin/python3 scripts/report.py OUTPUT_DIR")
    directory = require_output(PROGRAM, sys.argv[1])
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    prm_file = os.path.join(directory, "parameters.prm")
    prm = read_prm(prm_file)
    summary_file = os.path.join(directory, "summary.json")
    summary = json.load(open(summary_file)) \
        if os.path.isfile(summary_file) else None
    sections = []

    # Results at a glance and every summary key.
    if summary is None:
        sections.append(("Summary", "<p>No summary.json: the run stopped "
                         "early or is still running.</p>"))
    else:
        glance = [(label, "%.6g %s" % (summary[key] * scale, unit))
                  for key, label, scale, unit in GLANCE
                  if isinstance(summary.get(key), (int, float))]
        sections.append(("Results at a glance", table(glance)))
        sections.append(("summary.json", table(
            [(k, json.dumps(v)) for k, v in summary.items()],
            ["key", "value"])))

    changed = prm_defaults(prm_file)
    sections.append(("Parameters", table(changed, ["entry", "value",
                                                   "default"])
                     + "<details><summary>all %d entries</summary>%s"
                     "</details>" % (len(prm), table(sorted(prm.items()),
                                                      ["entry", "value"]))))

    statistics = columns(os.path.join(directory, "statistics.csv"))
    if statistics and len(statistics["time"]) > 1:
        t = [s * 1e6 for s in statistics["time"]]
        figure, (left, right) = plt.subplots(1, 2, figsize=(12, 4))
        for name in ("external_work", "kinetic_energy", "internal_energy",
                     "plastic_work", "stored_energy", "separation_energy",
                     "fracture_energy"):
            if name in statistics:
                left.plot(t, statistics[name], label=name)
        left.set_xlabel("time [us]")
        left.set_ylabel("energy [J]")
        left.legend(fontsize=8)
        for name in ("energy_error", "energy_account_error"):
            if name in statistics:
                right.plot(t, statistics[name], label=name)
        right.set_xlabel("time [us]")
        right.set_ylabel("relative error")
        right.legend(fontsize=8)
        figure.tight_layout()
        energy = figure_tag(figure)
        sections.append(("Energy balance", energy))
        counts = [n for n in ("broken_bonds", "fragments") if n in statistics]
        if counts:
            figure, axes = plt.subplots(1, len(counts), figsize=(12, 3.5),
                                        squeeze=False)
            for axis, name in zip(axes[0], counts):
                axis.step(t, statistics[name], where="post")
                axis.set_xlabel("time [us]")
                axis.set_ylabel(name.replace("_", " "))
            figure.tight_layout()
            sections.append(("Broken bonds and fragments",
                             figure_tag(figure)))
    else:
        sections.append(("Energy balance", "<p>No time history "
                         "(statistics.csv with more than one row).</p>"))

    gauges = columns(os.path.join(directory, "gauges.csv"))
    reference = gauge_references(prm)
    if gauges and len(gauges) > 1:
        names = [n for n in gauges if n != "time"]
        text = ("<p>Reference: %s.</p>" % html.escape(reference[2])
                if reference else "<p>No closed-form reference for this "
                "loading (%s; the references are for a constant "
                "pressure).</p>" % html.escape(prm.get("Loading/Model", "")))
        if len(gauges["time"]) > 1:
            t = gauges["time"]
            figure, axis = plt.subplots(figsize=(12, 4))
            for name in names:
                axis.plot([s * 1e6 for s in t], [e * 1e3 for e in gauges[name]],
                          label=name)
            if reference:
                static, omega, _ = reference
                axis.axhline(static * 1e3, color="k", ls=":",
                             label="static (Lame)")
                if omega:
                    axis.plot([s * 1e6 for s in t],
                              [static * 1e3 * (1 - math.cos(omega * s))
                               for s in t], "k--", label="breathing")
            axis.set_xlabel("time [us]")
            axis.set_ylabel("hoop strain [1e-3]")
            axis.legend(fontsize=8)
            figure.tight_layout()
            text += figure_tag(figure)
        else:
            rows = [(n, "%.6g" % gauges[n][-1],
                     "%.6g" % reference[0] if reference else "")
                    for n in names]
            text += table(rows, ["gauge", "hoop strain", "static reference"])
        sections.append(("Gauges (gauges.csv)", text))

    tips = columns(os.path.join(directory, "crack_tips.csv"))
    if tips and tips["time"]:
        figure, axes = plt.subplots(1, 3, figsize=(13, 3.5))
        for tip in sorted(set(tips["tip"])):
            rows = [i for i, k in enumerate(tips["tip"]) if k == tip]
            t = [tips["time"][i] * 1e6 for i in rows]
            for axis, name, scale in zip(axes, ("x", "angle", "speed"),
                                         (1e3, 1, 1)):
                axis.plot(t, [tips[name][i] * scale for i in rows],
                          label="tip %d" % tip)
        for axis, label in zip(axes, ("axial position [mm]",
                                      "angle from the notch [deg]",
                                      "speed [m/s]")):
            axis.set_xlabel("time [us]")
            axis.set_ylabel(label)
        axes[0].legend(fontsize=8)
        figure.tight_layout()
        sections.append(("Crack tips (crack_tips.csv)", figure_tag(figure)))
    else:
        sections.append(("Crack tips", "<p>No crack_tips.csv (no crack-tip "
                         "model in this run).</p>"))

    index_file = os.path.join(directory, "render", "index.json")
    if os.path.isfile(index_file):
        index = json.load(open(index_file))
        render = os.path.join(directory, "render")
        parts = ["<p>%s, colour range %.4g to %.4g.</p>"
                 % (html.escape(index["title"]), *index["range"])]
        with open(os.path.join(render, index["animation"]), "rb") as f:
            parts.append(image_tag(f.read(), "image/gif", "animation"))
        for frame in index["frames"]:
            with open(os.path.join(render, frame["file"]), "rb") as f:
                parts.append("<figure>%s<figcaption>t = %.1f us"
                             "</figcaption></figure>" % (
                                 image_tag(f.read(), "image/png"),
                                 frame["time"] * 1e6))
        sections.append(("Renders (scripts/render.py)", "\n".join(parts)))
    else:
        sections.append(("Renders", "<p>No render/index.json: run "
                         "scripts/render.py %s first.</p>"
                         % html.escape(directory)))

    title = "meshfrac run %s" % os.path.abspath(directory)
    page = ["<!DOCTYPE html><html><head><meta charset=\"utf-8\">",
            "<title>%s</title>" % html.escape(title),
            "<style>body{font-family:sans-serif;max-width:1300px;margin:auto}"
            "table{border-collapse:collapse}td,th{border:1px solid #ccc;"
            "padding:2px 6px;text-align:left}img{max-width:100%}"
            "figure{display:inline-block;width:31%;margin:4px}</style>",
            "</head><body><h1>%s</h1>" % html.escape(title),
            "<p>%s, %s.</p>" % (html.escape(prm.get("Solver/Method", "")),
                                html.escape(prm.get("Solver/Analysis", "")))]
    for heading, body in sections:
        page.append("<h2>%s</h2>\n%s" % (html.escape(heading), body))
    page.append("</body></html>")
    out = os.path.join(directory, "report.html")
    with open(out, "w") as f:
        f.write("\n".join(page))
    print("report.py: wrote", out)


if __name__ == "__main__":
    main()
