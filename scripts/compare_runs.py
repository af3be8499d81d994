#!/usr/bin/python3
"""Compare the hoop-strain gauges of two meshfrac runs (e.g. EFG and Mindlin
shell on the same .prm).

Usage: compare_runs.py DIR_A DIR_B [--labels A B] [--png FILE] [--table FILE]
                      [--crossings]

Reads DIR/gauges.csv of both runs, plots the hoop strain of every gauge they
share against time (PNG), and writes a Markdown table: per gauge the peak
hoop strain and the dominant frequency of each run and their relative
differences (B relative to A), and the first peak (the first local
maximum above half of the largest value: the response to the passing front,
before waves reflected at the ends arrive). The dominant frequency is the one of the
crossings of the signal's mean after its first peak (the mean over that
window; half a period between successive crossings), which stays accurate
with a few periods, where an FFT's resolution 1 / duration would not.
"""

import argparse
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_gauges(directory):
    """The time column and a dict name -> hoop strain of DIR/gauges.csv."""
    path = os.path.join(directory, "gauges.csv")
    with open(path) as f:
        names = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return data[:, 0], {n: data[:, i] for i, n in enumerate(names) if i > 0}


def first_peak(signal):
    """The first local maximum above half of the largest value."""
    start = int(np.argmax(signal > 0.5 * signal.max()))
    tail = signal[start:]
    falling = np.nonzero(tail[1:] < tail[:-1])[0]
    return tail[falling[0]] if len(falling) else tail[-1]


def mean_crossings(t, signal):
    """The times at which the signal crosses its mean after its first rise
    above half of the largest value (the mean over that window), linearly
    interpolated."""
    start = int(np.argmax(signal > 0.5 * signal.max()))
    t, signal = t[start:], signal[start:]
    level = signal.mean()
    above = signal >= level
    index = np.nonzero(above[1:] != above[:-1])[0]
    return t[index] + (level - signal[index]) / (
        signal[index + 1] - signal[index]) * (t[index + 1] - t[index])


def dominant_frequency(t, signal):
    """The frequency of the mean crossings after the first peak (nan if
    fewer than two crossings)."""
    crossings = mean_crossings(t, signal)
    if len(crossings) < 2:
        return float("nan")
    half_period = (crossings[-1] - crossings[0]) / (len(crossings) - 1)
    return 1 / (2 * half_period)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("run_a")
    parser.add_argument("run_b")
    parser.add_argument("--labels", nargs=2, default=None)
    parser.add_argument("--png", default="compare_runs.png")
    parser.add_argument("--table", default="compare_runs.md")
    parser.add_argument("--crossings", action="store_true",
                        help="also print the mean-crossing times [us] of "
                        "every gauge and run (the frequency's data)")
    args = parser.parse_args()
    labels = args.labels or [os.path.basename(os.path.normpath(d))
                             for d in (args.run_a, args.run_b)]

    runs = [read_gauges(d) for d in (args.run_a, args.run_b)]
    names = [n for n in runs[0][1] if n in runs[1][1]]
    if not names:
        raise SystemExit("compare_runs.py: the runs share no gauge")

    figure, axes = plt.subplots(len(names), 1, sharex=True,
                                figsize=(7, 2.2 * len(names)), squeeze=False)
    rows = ["| gauge | first peak " + labels[0] + " | first peak " + labels[1]
            + " | difference | peak " + labels[0] + " | peak " + labels[1]
            + " | difference | frequency " + labels[0] + " [kHz] | frequency "
            + labels[1] + " [kHz] | difference |",
            "|---|---|---|---|---|---|---|---|---|---|"]
    for axis, name in zip(axes[:, 0], names):
        firsts, peaks, frequencies = [], [], []
        for (t, gauges), label in zip(runs, labels):
            axis.plot(1e6 * t, 1e3 * gauges[name], label=label)
            firsts.append(first_peak(gauges[name]))
            peaks.append(gauges[name].max())
            frequencies.append(dominant_frequency(t, gauges[name]))
        axis.set_ylabel(name + " hoop strain [1e-3]")
        axis.legend(loc="lower right")
        rows.append(("| %s" + " | %.4e | %.4e | %+.2f%%" * 2
                     + " | %.2f | %.2f | %+.2f%% |") % (
            name, firsts[0], firsts[1], 100 * (firsts[1] / firsts[0] - 1),
            peaks[0], peaks[1], 100 * (peaks[1] / peaks[0] - 1),
            1e-3 * frequencies[0], 1e-3 * frequencies[1],
            100 * (frequencies[1] / frequencies[0] - 1)))
    axes[-1, 0].set_xlabel("time [us]")
    figure.tight_layout()
    figure.savefig(args.png, dpi=120)
    with open(args.table, "w") as f:
        f.write("\n".join(rows) + "\n")
    print("\n".join(rows))
    if args.crossings:
        for name in names:
            for (t, gauges), label in zip(runs, labels):
                print("%s %s mean crossings [us]: %s" % (
                    name, label, " ".join(
                        "%.2f" % (1e6 * c)
                        for c in mean_crossings(t, gauges[name]))))


if __name__ == "__main__":
    main()
