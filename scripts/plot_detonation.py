#!/usr/bin/python3
"""Plots of a meshfrac-detonation run, and the grid-study table of several runs.

    plot_detonation.py DIR [--stations X1,X2,...] [--cj-speed U] [--cj-pressure P]
        DIR/pressure.png: p(t) at the stations (nearest table stations), the
        analogue of Fig. 2 of the paper; DIR/front.png: front position against
        time with the line U_CJ t. meshfrac-detonation calls this itself.

    plot_detonation.py --grid-study DIR1 DIR2 ...
        A Markdown table of cell size, front speed, plateau pressure and wall
        time from the summary.json of each run (doc/detonation.md).
"""
import argparse
import json
import os
import sys

import numpy as np


def read_history(filename):
    """Stations [m], times [s], pressures [Pa] (times x stations) of a pressure_history.txt."""
    stations, rows = None, []
    with open(filename) as f:
        for line in f:
            words = line.split()
            if not words or words[0].startswith("#"):
                continue
            if words[0] == "stations":
                stations = np.array([float(w) for w in words[2:]])
            elif words[0] in ("meshfrac-pressure-history", "gas", "times"):
                continue
            else:
                rows.append([float(w) for w in words])
    data = np.array(rows)
    return stations, data[:, 0], data[:, 1:]


def finish(fig, ax, ylabel, filename):
    """Label a plot against time in ms, save it to filename and close it."""
    import matplotlib.pyplot as plt
    ax.set_xlabel("time [ms]")
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(filename, dpi=120)
    plt.close(fig)


def plot_run(directory, stations_to_plot, cj_speed, cj_pressure):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    stations, times, pressures = read_history(os.path.join(directory, "pressure_history.txt"))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for x in stations_to_plot:
        j = int(np.argmin(np.abs(stations - x)))
        ax.plot(times * 1e3, pressures[:, j] / 1e6, label=f"x = {stations[j]:.3f} m")
    if cj_pressure:
        ax.axhline(cj_pressure / 1e6, color="gray", ls=":", lw=1, label="P_CJ")
    ax.set_title("Wall pressure at the stations (ignition at x = 0, t = 0)")
    finish(fig, ax, "wall pressure [MPa]", os.path.join(directory, "pressure.png"))

    front = np.loadtxt(os.path.join(directory, "front.csv"), delimiter=",", skiprows=1, ndmin=2)
    fig, ax = plt.subplots(figsize=(6, 4.5))
    ax.plot(front[:, 0] * 1e3, front[:, 1], label="computed front (p = (p1 + P_CJ)/2)")
    if cj_speed:
        ax.plot(front[:, 0] * 1e3, cj_speed * front[:, 0], "k--", lw=1, label=f"U_CJ t, U_CJ = {cj_speed:.1f} m/s")
    finish(fig, ax, "front position [m]", os.path.join(directory, "front.png"))


def grid_study(directories):
    print("| cells | dx [mm] | front speed [m/s] | error vs U_CJ | plateau [MPa] | error vs p3 | steps | wall time [s] |")
    print("|---|---|---|---|---|---|---|---|")
    for d in directories:
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        print(f"| {s['n_cells']} | {s['cell_size'] * 1e3:.3f} | {s['measured_front_speed']:.2f} "
              f"| {100 * (s['measured_front_speed'] / s['cj_velocity'] - 1):+.3f}% "
              f"| {s['plateau_pressure'] / 1e6:.4f} "
              f"| {100 * (s['plateau_pressure'] / s['taylor_plateau_pressure'] - 1):+.3f}% "
              f"| {s['steps']} | {s['wall_time_s']:.2f} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("directories", nargs="+")
    parser.add_argument("--stations", default="0.1,0.3,0.457,0.7,0.9")
    parser.add_argument("--cj-speed", type=float, default=None)
    parser.add_argument("--cj-pressure", type=float, default=None)
    parser.add_argument("--grid-study", action="store_true")
    args = parser.parse_args()
    if args.grid_study:
        grid_study(args.directories)
        return 0
    stations = [float(x) for x in args.stations.split(",") if x.strip()]
    for d in args.directories:
        plot_run(d, stations, args.cj_speed, args.cj_pressure)
    return 0


if __name__ == "__main__":
    sys.exit(main())
