#!/usr/bin/python3
"""Stress-strain curves of the meshfrac material model at several strain rates.

Runs meshfrac-material on a base parameter file (default
prm/material_al6061.prm) once per strain rate, isothermal and adiabatic,
and plots the true (Cauchy) stress against the true strain into a PNG.

    /usr/bin/python3 scripts/plot_material.py \
        --executable build/meshfrac-material --output doc/material_al6061.png
"""

import argparse
import csv
import os
import re
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def set_entry(text, entry, value):
    """Replace the value of `set ENTRY = ...` in a parameter file text."""
    pattern = re.compile(r"^(\s*set\s+" + re.escape(entry) + r"\s*=).*$", re.M)
    if not pattern.search(text):
        sys.exit("plot_material.py: error: the base file has no entry '%s'" % entry)
    return pattern.sub(lambda m: m.group(1) + " " + value, text)


def run(executable, base_text, directory, rate, adiabatic):
    """Run one path and return the columns (strain, stress in MPa, T)."""
    name = "rate_%g_%s" % (rate, "adiabatic" if adiabatic else "isothermal")
    text = set_entry(base_text, "Strain rate", "%g" % rate)
    text = set_entry(text, "Adiabatic", "true" if adiabatic else "false")
    text = set_entry(text, "Output file", name + ".csv")
    prm = os.path.join(directory, name + ".prm")
    with open(prm, "w") as f:
        f.write(text)
    result = subprocess.run([executable, prm], cwd=directory,
                            capture_output=True, text=True)
    if result.returncode != 0:
        sys.exit(result.stderr.strip() or "meshfrac-material failed")
    with open(os.path.join(directory, name + ".csv")) as f:
        rows = list(csv.DictReader(f))
    return ([float(r["strain"]) for r in rows],
            [float(r["stress"]) / 1e6 for r in rows],
            [float(r["temperature"]) for r in rows])


def main():
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--executable",
                        default=os.path.join(root, "build", "meshfrac-material"))
    parser.add_argument("--parameters",
                        default=os.path.join(root, "prm", "material_al6061.prm"))
    parser.add_argument("--output",
                        default=os.path.join(root, "doc", "material_al6061.png"))
    parser.add_argument("--rates", type=float, nargs="+",
                        default=[1e-3, 1.0, 1e2, 1e4])
    args = parser.parse_args()
    executable = os.path.abspath(args.executable)
    with open(args.parameters) as f:
        base_text = f.read()

    figure, (stress_axes, temperature_axes) = plt.subplots(
        1, 2, figsize=(11, 4.5), gridspec_kw={"width_ratios": [3, 2]})
    with tempfile.TemporaryDirectory() as directory:
        for index, rate in enumerate(args.rates):
            colour = "C%d" % index
            strain, stress, _ = run(executable, base_text, directory, rate, False)
            stress_axes.plot(strain, stress, color=colour,
                             label="%g 1/s isothermal" % rate)
            strain, stress, temperature = run(executable, base_text, directory,
                                              rate, True)
            stress_axes.plot(strain, stress, color=colour, linestyle="--",
                             label="%g 1/s adiabatic" % rate)
            temperature_axes.plot(strain, temperature, color=colour,
                                  linestyle="--", label="%g 1/s" % rate)
    stress_axes.set_xlabel("true strain")
    stress_axes.set_ylabel("true stress [MPa]")
    stress_axes.set_title("Al 6061-T6, Zhou model, uniaxial stress")
    stress_axes.grid(alpha=0.3)
    stress_axes.legend(fontsize=7, ncol=2, loc="lower right")
    temperature_axes.set_xlabel("true strain")
    temperature_axes.set_ylabel("temperature [K] (adiabatic)")
    temperature_axes.grid(alpha=0.3)
    temperature_axes.legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(args.output, dpi=130)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
