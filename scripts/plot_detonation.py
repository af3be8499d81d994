#!/usr/bin/python3
"""Plots of a meshfrac-detonation run, and the grid-study table of several runs.

    plot_detonation.py DIR [--stations X1,X2,...] [--cj-speed U] [--cj-pressure P]
        DIR/pressure.png: p(t) at the stations (nearest table stations), the
        analogue of Fig. 2 of the paper; DIR/front.png: front position against
        time with the line U_CJ t. meshfrac-detonation calls this itself.

    plot_detonation.py --grid-study DIR1 DIR2 ...
        A Markdown table of cell size, front speed, plateau pressure, peak
        pressure at x = 0.457 m, L1 distance from Taylor-Zeldovich at 0.3 ms and
        wall time of each run (doc/detonation.md).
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


def read_gas(filename):
    """The 'gas NAME VALUE' lines of a pressure_history.txt as a dict."""
    with open(filename) as f:
        return {w[1]: float(w[2]) for w in (line.split() for line in f) if len(w) == 3 and w[0] == "gas"}


def taylor_zeldovich(x, t, s, gamma):
    """Taylor-Zeldovich wall pressure (doc/theory.md section 5.3) from the CJ values of a summary.json."""
    c3, u, p3 = s["taylor_plateau_sound_speed"], s["cj_velocity"], s["taylor_plateau_pressure"]
    ratio = 1 - (gamma - 1) / (gamma + 1) * (1 - np.maximum(x / (c3 * t), 1))
    return np.where(x > u * t, np.nan, p3 * ratio**(2 * gamma / (gamma - 1)))


def grid_study(directories, station=0.457, time=3e-4):
    """Markdown table: front speed, plateau, peak pressure at a station and L1 distance from
    Taylor-Zeldovich over the fan at one time, for each run directory."""
    print(f"| cells | dx [mm] | front speed [m/s] | vs U_CJ | plateau [MPa] | vs p3 "
          f"| peak at x = {station} m / P_CJ | L1(p - p_TZ) / P_CJ at t = {time * 1e3:g} ms "
          f"| steps | wall time [s] |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for d in directories:
        with open(os.path.join(d, "summary.json")) as f:
            s = json.load(f)
        history = os.path.join(d, "pressure_history.txt")
        stations, times, pressures = read_history(history)
        gamma = read_gas(history)["product_gamma"]
        j = int(np.argmin(np.abs(stations - station)))
        before_reflection = times < stations[-1] / s["cj_velocity"]
        peak = pressures[before_reflection, j].max() / s["cj_pressure"]
        n = int(np.argmin(np.abs(times - time)))
        fan = (stations >= s["taylor_plateau_sound_speed"] * times[n]) & (stations <= s["cj_velocity"] * times[n])
        exact = taylor_zeldovich(stations[fan], times[n], s, gamma)
        l1 = np.mean(np.abs(pressures[n, fan] - exact)) / s["cj_pressure"]
        print(f"| {s['n_cells']} | {s['cell_size'] * 1e3:.3f} | {s['measured_front_speed']:.2f} "
              f"| {100 * (s['measured_front_speed'] / s['cj_velocity'] - 1):+.3f}% "
              f"| {s['plateau_pressure'] / 1e6:.4f} "
              f"| {100 * (s['plateau_pressure'] / s['taylor_plateau_pressure'] - 1):+.4f}% "
              f"| {peak:.3f} | {100 * l1:.2f}% | {s['steps']} | {s['wall_time_s']:.2f} |")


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
