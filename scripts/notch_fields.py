#!/usr/bin/python3
"""The fields near the notch of a meshfrac EFG run, at every solution output.

For every record of OUTPUT_DIR/solution.pvd prints the largest max principal
stress and equivalent plastic strain (the smoothed particle fields of the
solution output) of the intact particles (damage < 0.5) within HALF_ANGLE
degrees of the notch's plane (angle 0) in three axial zones: upstream (within
REACH beyond the notch's first end), in the notch, and downstream (within
REACH beyond its second end); with --hottest N also the N particles of the
last record with the largest plastic strain. doc/fracture.md ("Why the crack
does not run beyond the notch") uses it on the demo's runs.
Usage: /usr/bin/python3 scripts/notch_fields.py OUTPUT_DIR NOTCH_START
       NOTCH_END [--reach 6e-3] [--half-angle 8] [--hottest N]
"""
import argparse

import numpy as np

from plot_fracture import read_record, records


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("directory")
    parser.add_argument("notch_start", type=float, help="[m]")
    parser.add_argument("notch_end", type=float, help="[m]")
    parser.add_argument("--reach", type=float, default=6e-3, help="[m]")
    parser.add_argument("--half-angle", type=float, default=8, help="[deg]")
    parser.add_argument("--hottest", type=int, default=0)
    args = parser.parse_args()

    for record in records(args.directory, "solution"):
        time, X, fields = read_record(args.directory, record)
        x = X[:, 0]
        angle = np.degrees(np.arctan2(X[:, 2], X[:, 1]))
        intact = (np.abs(angle) < args.half_angle) & (fields["damage"] < 0.5)
        zones = {
            "upstream": (x < args.notch_start) &
                        (x > args.notch_start - args.reach),
            "notch": (x >= args.notch_start) & (x <= args.notch_end),
            "downstream": (x > args.notch_end) &
                          (x < args.notch_end + args.reach)}
        row = ["t = %6.1f us" % (time * 1e6)]
        for name, zone in zones.items():
            selected = intact & zone
            if selected.any():
                row.append("%s: sigma_1 %4.0f MPa, epsbar %.4f" % (
                    name,
                    fields["max_principal_stress"][selected].max() / 1e6,
                    fields["equivalent_plastic_strain"][selected].max()))
        print(" | ".join(row))

    strain = fields["equivalent_plastic_strain"]
    for i in np.argsort(-strain)[:args.hottest]:
        print("x %.4f m, r %.5f m, angle %5.2f deg: epsbar %.3f, T %.0f K, "
              "sigma_eff %.0f MPa, damage %.2f" % (
                  X[i, 0], np.hypot(X[i, 1], X[i, 2]),
                  np.degrees(np.arctan2(X[i, 2], X[i, 1])), strain[i],
                  fields["temperature"][i],
                  fields["effective_stress"][i] / 1e6, fields["damage"][i]))


if __name__ == "__main__":
    main()
