#!/usr/bin/python3
"""The notched-tube runs against Chao and Shepherd's experiment: doc/validation.md's tables.

Usage: /usr/bin/python3 scripts/validation.py [--figures DIR] OUTPUT_DIR [...]

Reads each run's parameters.prm, summary.json, crack_tips.csv and gauges.csv
(prm/short_notch.prm, medium_notch.prm, long_notch.prm write output/<case>;
the Mindlin shell's prm/<case>_shell.prm output/<case>_shell, whose column
has "-" for the crack measures and its eroded elements) and prints, as
markdown:
  - the crack table: the reach beyond the notch's ends, each tip's largest
    turn and last advance (arrested if it stopped advancing more than
    ARREST_MARGIN before the end), the circumferential extent, the
    fragments, the largest crack speed, and the checks of the validation
    table (doc/validation.md): both cracks more than 5 mm beyond the notch,
    a turn (a tip whose angle about the axis moved by TURN_DEGREES or more
    from its start: a path heading around the tube; the largest turn of a
    tip's direction, crack_tip_turn_angles, also counts a wiggle), the
    extent, the pieces;
  - the gauge table: at each gauge, the arrival of the load (the first time
    the hoop strain reaches a tenth of the static strain eps_s = (P_CJ -
    p_out) R_m / (E h) of the CJ pressure) against x / U_CJ; the first peak
    (the largest strain within one breathing period of the arrival) against
    the breathing reference: the ring oscillator eps'' + omega^2 eps =
    omega^2 (p(x, t) - p_out) R_m / (E h) under the Taylor-Zeldovich wall
    pressure p(x, t) at the gauge (Loading/Model = Taylor wave; omega =
    sqrt(E / rho) / R_m: a load far
    above the flexural critical speed, U_CJ / V_c0 = 2.9, meets no bending
    stiffness and no axial constraint, doc/theory.md section 7); and the
    period of the oscillation behind the front (upward crossings of the
    strain about its one-period moving average, over at least three
    periods) against the ring's 2 pi / omega.
U_CJ, P_CJ and the Taylor wave are those of the two-gamma gas fitted to the
equilibrium CJ state of scripts/cj_equilibrium.py at the run's
Loading/Gas/Initial pressure (the model's fit, doc/detonation.md), computed
here independently of the C++ code.
With --figures DIR: DIR/validation_tips.png (tip positions and speeds
against time) and DIR/validation_gauges.png (the gauges with eps_s, 2 eps_s).
"""
import argparse
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from meshfrac_output import (fail, read_csv, read_prm,  # noqa: E402
                             require_output)
import cj_equilibrium  # noqa: E402

PROGRAM = "validation.py"
ARREST_MARGIN = 10e-6   # a tip that advanced within this of the end runs [s]
TURN_DEGREES = 30.0     # the angular travel counted as a turn [deg]
BEYOND_NOTCH = 5e-3     # the reach both cracks need beyond the notch [m]
EXTENT_RANGE = (0.5, 0.9)


def number(prm, key):
    return float(prm[key])


class Run:
    """One run's inputs and outputs."""

    def __init__(self, directory):
        require_output(PROGRAM, directory)
        self.directory = directory
        self.name = os.path.basename(os.path.normpath(directory))
        self.prm = read_prm(os.path.join(directory, "parameters.prm"))
        summary = os.path.join(directory, "summary.json")
        if not os.path.isfile(summary):
            fail(PROGRAM, "%s has no summary.json (the run has not finished)"
                 % directory)
        with open(summary) as f:
            self.summary = json.load(f)
        self.tips = self._optional_csv("crack_tips.csv")
        self.gauges = self._optional_csv("gauges.csv")
        prm = self.prm
        self.notch = number(prm, "Geometry/Notch length")
        self.E = number(prm, "Material/Young's modulus")
        self.nu = number(prm, "Material/Poisson's ratio")
        self.rho = number(prm, "Material/Density")
        self.h = number(prm, "Geometry/Wall thickness")
        self.r_m = number(prm, "Geometry/Outer diameter") / 2 - self.h / 2
        self.p1 = number(prm, "Loading/Gas/Initial pressure")
        fit = cj_equilibrium.two_gamma_fit(cj_equilibrium.cj_state(self.p1))
        self.gamma = fit[0]
        U, P, _, _ = cj_equilibrium.two_gamma_cj(self.p1, *fit)
        self.U_cj, self.P_cj = float(U), float(P)
        # The CJ sound speed c2 and the plateau's c3 (two-gamma products).
        g = self.gamma
        rho1 = self.p1 * cj_equilibrium.W1 / (
            cj_equilibrium.RU * cj_equilibrium.T1)
        self.c2 = U * g / (g + 1) * (1 + self.p1 / rho1 / U ** 2)
        self.c3 = (g + 1) / 2 * self.c2 - (g - 1) / 2 * U
        self.p_out = number(prm, "Loading/Outside pressure")
        self.static = (self.P_cj - self.p_out) * self.r_m / (self.E * self.h)
        self.omega = math.sqrt(self.E / self.rho) / self.r_m
        self.period = 2 * math.pi / self.omega
        # Under the Taylor wave the gauges ring as the breathing ring until
        # the front reaches the far end (then its reflection, or the open
        # end's rarefaction, loads the wall).
        self.travel_end = (
            number(prm, "Geometry/Tube length") / self.U_cj
            if prm.get("Loading/Model") == "Taylor wave" else None)

    def wall_pressure(self, x, t):
        """The Taylor-Zeldovich wall pressure behind a CJ detonation
        ignited at x = 0, t = 0 at a closed end (p1 ahead of the front)."""
        if t <= 0 or x > self.U_cj * t:
            return self.p1
        g, c3 = self.gamma, self.c3
        c = c3 + (g - 1) / (g + 1) * (max(x / t, c3) - c3)
        return self.P_cj * (c / self.c2) ** (2 * g / (g - 1))

    def breathing_reference(self, x, end):
        """(times, hoop strain) of the ring oscillator under the wall
        pressure at x, from rest at t = 0 (velocity Verlet, 2000 steps per
        period: exact to 1e-6 of the amplitude)."""
        dt = self.period / 2000
        scale = self.r_m / (self.E * self.h)
        w2 = self.omega ** 2
        times, strains = [0.0], [0.0]
        e, v = 0.0, 0.0
        a = w2 * ((self.wall_pressure(x, 0) - self.p_out) * scale - e)
        t = 0.0
        while t < end:
            v += 0.5 * dt * a
            e += dt * v
            t += dt
            a = w2 * ((self.wall_pressure(x, t) - self.p_out) * scale - e)
            v += 0.5 * dt * a
            times.append(t)
            strains.append(e)
        return times, strains

    def _optional_csv(self, name):
        """{column: values} of a csv file of the run, None if absent."""
        path = os.path.join(self.directory, name)
        if not os.path.exists(path):
            return None
        names, rows = read_csv(path)
        return {n: [row[k] for row in rows] for k, n in enumerate(names)}

    def tip_histories(self):
        """{tip: (times, x, angle, speed)} from crack_tips.csv."""
        histories = {}
        if self.tips is None:
            return histories
        for t, tip, x, angle, speed in zip(self.tips["time"], self.tips["tip"],
                                           self.tips["x"], self.tips["angle"],
                                           self.tips["speed"]):
            h = histories.setdefault(int(tip), ([], [], [], []))
            for column, value in zip(h, (t, x, angle, speed)):
                column.append(value)
        return histories


def crack_rows(runs):
    header = ["", *(r.name for r in runs)]
    rows = []

    def row(label, values):
        rows.append([label, *values])

    s = [r.summary for r in runs]

    def measured(x, key, form, scale=1):
        """summary key @p key formatted, "-" where the run has none (the
        shell writes no crack measures)."""
        return "-" if key not in x else form % (x[key] * scale)

    row("method", [x.get("method", "EFG") for x in s])
    row("notch [mm]", ["%.1f" % (r.notch * 1e3) for r in runs])
    row("particles (shell: nodes), ranks",
        ["%d, %d" % (x["n_particles"], x["n_mpi_ranks"]) for x in s])
    row("wall time to %.0f us [s]" % (s[0]["end_time"] * 1e6),
        ["%.0f" % x["total_wall_time_s"] for x in s])
    row("tips (by id)", [", ".join(tip_labels(r)) for r in runs])
    row("tips start to run (first advance) [us]",
        [", ".join("%.1f" % (t * 1e6) for t in first_advances(r))
         for r in runs])
    row("crack upstream / downstream of the notch [mm]",
        [measured(x, "crack_upstream", "%.1f", 1e3) + " / " +
         measured(x, "crack_downstream", "%.1f", 1e3) for x in s])
    row("largest turn per tip [deg]",
        [", ".join("%.0f" % a for a in x.get("crack_tip_turn_angles", []))
         for x in s])
    row("largest angular travel per tip around the tube [deg]",
        [", ".join("%.1f" % a for a in angular_travels(r)) for r in runs])
    row("tips arrested / tips", ["%d / %d" % (arrested(x), len(
        x.get("crack_tip_arrest_times", []))) for x in s])
    row("largest crack speed [m/s]",
        [measured(x, "max_crack_speed", "%.0f") for x in s])
    row("circumferential extent [%]",
        [measured(x, "crack_circumferential_extent", "%.1f", 100)
         for x in s])
    row("eroded elements (shell)",
        [measured(x, "eroded_elements", "%d") for x in s])
    row("fragments", ["%d" % x["fragments"] for x in s])
    row("both cracks > 5 mm beyond the notch",
        [yes(min(x.get("crack_upstream", 0), x.get("crack_downstream", 0))
             > BEYOND_NOTCH) for x in s])
    row("a turn (a tip travels >= %.0f deg around the tube)" % TURN_DEGREES,
        [yes(max(angular_travels(r) or [0]) >= TURN_DEGREES) for r in runs])
    row("branching (more tips than the notch's 2)",
        [yes(len(r.tip_histories()) > 2) for r in runs])
    row("extent %.0f-%.0f%%" % tuple(100 * e for e in EXTENT_RANGE),
        [yes(EXTENT_RANGE[0] <= x.get("crack_circumferential_extent", 0)
             <= EXTENT_RANGE[1]) for x in s])
    return header, rows


def tip_labels(run):
    """Per tip, "up" or "down": where it ends, from the notch's centre."""
    centre = number(run.prm, "Geometry/Notch axial position")
    return ["down" if x[-1] > centre else "up"
            for _, (_, x, _, _) in sorted(run.tip_histories().items())]


def unwrapped(angles):
    """The angles [deg] made continuous across +-180 deg (crack_tips.csv
    writes them in (-180, 180]; a tip does not move half a turn between two
    rows)."""
    result = [angles[0]] if angles else []
    for a in angles[1:]:
        step = (a - result[-1] + 180.0) % 360.0 - 180.0
        result.append(result[-1] + step)
    return result


def angular_travels(run):
    """Per tip, the largest change of its angle about the axis from where it
    started (crack_tips.csv, unwrapped across +-180 deg) [deg]: a path that
    turns and runs around the tube, not a wiggle of its direction; more than
    180 once it has gone past the side opposite its start."""
    travels = []
    for _, (_, _, angle, _) in sorted(run.tip_histories().items()):
        path = unwrapped(angle)
        travels.append(max(abs(a - path[0]) for a in path))
    return travels


def first_advances(run):
    """Per tip, the first statistics row at which its x has changed."""
    times = []
    for tip, (t, x, _, _) in sorted(run.tip_histories().items()):
        moved = [t[k] for k in range(1, len(x)) if x[k] != x[0]]
        if moved:
            times.append(moved[0])
    return times


def arrested(summary):
    end = summary["end_time"]
    return sum(1 for t in summary.get("crack_tip_arrest_times", [])
               if t < end - ARREST_MARGIN)


def yes(flag):
    return "yes" if flag else "no"


def gauge_rows(runs):
    header = ["run", "gauge", "x [m]", "arrival [us]", "x / U_CJ [us]",
              "first peak [1e-3]", "breathing reference [1e-3]", "ratio",
              "period [us]"]
    rows = []
    for r in runs:
        if r.gauges is None:
            continue
        positions = gauge_positions(r.prm)
        for name in r.gauges:
            if name == "time" or name not in positions:
                continue
            x, angle = positions[name]
            m = gauge_measures(r, r.gauges["time"], r.gauges[name])
            reference = None
            if r.prm.get("Loading/Model") == "Taylor wave":
                t, e = r.breathing_reference(x, r.gauges["time"][-1])
                reference = gauge_measures(r, t, e)["peak"]
            rows.append([r.name, "%s (%g deg)" % (name, angle), "%.3f" % x,
                         fmt(m["arrival"], 1e6), "%.1f" % (x / r.U_cj * 1e6),
                         fmt(m["peak"], 1e3, "%.3f"),
                         fmt(reference, 1e3, "%.3f"),
                         "-" if m["peak"] is None or reference is None
                         else "%.2f" % (m["peak"] / reference),
                         fmt(m["period"], 1e6)])
    return header, rows


def fmt(value, scale, form="%.1f"):
    return "-" if value is None else form % (value * scale)


def gauge_positions(prm):
    """{name: (x, angle)} of Output/Gauge points."""
    positions = {}
    for item in prm.get("Output/Gauge points", "").split(","):
        if item.strip():
            name, x, angle = item.strip().split(":")
            positions[name] = (float(x), float(angle))
    return positions


def gauge_measures(run, time, strain):
    """Arrival, first peak (the largest strain within one breathing period
    of the arrival) and the mean period of the oscillation about its
    one-period moving average behind the front (upward crossings), until
    the front reaches the far end under the Taylor wave."""
    result = {"arrival": None, "peak": None, "period": None}
    start = next((k for k, e in enumerate(strain)
                  if e >= 0.1 * run.static), None)
    if start is None:
        return result
    result["arrival"] = time[start]
    dt = time[1] - time[0]
    window = max(1, int(round(run.period / dt)))
    result["peak"] = max(strain[start:start + window + 1])
    half = window // 2
    crossings = []
    previous = None
    stop = len(strain)
    if getattr(run, "travel_end", None) is not None:
        stop = next((k for k, t in enumerate(time) if t > run.travel_end),
                    stop)
    for k in range(start + half, stop - half):
        mean = sum(strain[k - half:k + half + 1]) / (2 * half + 1)
        value = strain[k] - mean
        if (previous is not None and previous < 0 <= value and
                (not crossings or time[k] - crossings[-1] > run.period / 2)):
            crossings.append(time[k - 1] + dt * previous / (previous - value))
        previous = value
    if len(crossings) >= 4:
        result["period"] = (crossings[-1] - crossings[0]) / (
            len(crossings) - 1)
    return result


def markdown(header, rows):
    lines = ["| " + " | ".join(header) + " |",
             "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)


def figures(runs, directory):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    os.makedirs(directory, exist_ok=True)
    fig, axes = plt.subplots(2, len(runs), figsize=(4.2 * len(runs), 6.4),
                             squeeze=False, sharex=True)
    for column, r in enumerate(runs):
        start = number(r.prm, "Geometry/Notch axial position") - r.notch / 2
        labels = tip_labels(r)
        for tip, (t, x, angle, speed) in sorted(r.tip_histories().items()):
            t_us = [v * 1e6 for v in t]
            line, = axes[0][column].plot(
                t_us, [(v - start) * 1e3 for v in x],
                label="tip %d (%s)" % (tip, labels[tip]))
            # The rows at which the tip advanced.
            moved = [(a, v) for a, v in zip(t_us, speed) if v > 0]
            axes[1][column].plot([a for a, _ in moved], [v for _, v in moved],
                                 ".", ms=3, color=line.get_color())
        axes[0][column].set_title(r.name)
        axes[0][column].set_ylabel("x - notch start [mm]")
        axes[1][column].axhline(r.U_cj, color="0.6", ls=":", lw=0.8)
        axes[1][column].set_ylabel("tip speed [m/s] (dotted: U_CJ)")
        axes[1][column].set_xlabel("t [us]")
        axes[0][column].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "validation_tips.png"), dpi=110)
    plt.close(fig)

    fig, axes = plt.subplots(len(runs), 1, figsize=(7.5, 2.6 * len(runs)),
                             squeeze=False, sharex=True)
    for row, r in enumerate(runs):
        ax = axes[row][0]
        if r.gauges is None:
            continue
        t_us = [v * 1e6 for v in r.gauges["time"]]
        for name in r.gauges:
            if name != "time":
                ax.plot(t_us, [v * 1e3 for v in r.gauges[name]], lw=0.8,
                        label=name)
        positions = gauge_positions(r.prm)
        upstream = min(positions.items(), key=lambda item: item[1][0])
        if r.prm.get("Loading/Model") == "Taylor wave":
            t, e = r.breathing_reference(upstream[1][0], r.gauges["time"][-1])
            ax.plot([v * 1e6 for v in t], [v * 1e3 for v in e], "k--",
                    lw=0.8, label="reference at %s" % upstream[0])
        ax.set_ylabel("hoop strain [1e-3]")
        ax.set_title("%s: gauges and the breathing reference" % r.name,
                     fontsize=9)
        ax.legend(fontsize=7, ncol=5)
    axes[-1][0].set_xlabel("t [us]")
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "validation_gauges.png"), dpi=110)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("directories", nargs="+", metavar="OUTPUT_DIR")
    parser.add_argument("--figures", metavar="DIR")
    arguments = parser.parse_args()
    runs = [Run(d) for d in arguments.directories]
    for r in runs:
        # The shell erodes elements and writes no crack measures.
        if (r.summary.get("method") != "Mindlin shell"
                and "crack_upstream" not in r.summary):
            fail(PROGRAM, "%s: summary.json has no crack keys (Fracture/"
                 "Enable = false?)" % r.directory)
    print(markdown(*crack_rows(runs)))
    print()
    r = runs[0]
    print("U_CJ %.1f m/s, P_CJ %.4f MPa, eps_s %.4g, ring period %.2f us"
          % (r.U_cj, r.P_cj * 1e-6, r.static, r.period * 1e6))
    print()
    print(markdown(*gauge_rows(runs)))
    if arguments.figures:
        figures(runs, arguments.figures)


if __name__ == "__main__":
    main()
