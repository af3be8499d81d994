#!/usr/bin/env python3
"""Write the LAMMPS peer of the meshfrac throughput benchmark.

The particles sit on a cylindrical lattice of the unnotched tube that has the
layout of meshfrac's particles (the vertices of its hexahedral mesh): the
given number of radial layers from the inner to the outer radius, n_theta
particles around and n_x along the axis.  Every particle has the volume
V_tube / N; the lattice spacing is the spacing of the cubic lattice of the
same particle density, Delta = (V_tube / N)^(1/3), and the horizon is
3.015 Delta.  The material is elastic (peri/lps, bulk and shear modulus of
Al 6061), with a critical stretch that no bond reaches in the run.  The
initial velocity is a uniform radial velocity, so the tube breathes.

Writes DIR/tube.data (atom_style peri) and DIR/in.tube, and prints the
particle count, the spacing and the horizon.
"""

import argparse
import math
import os


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--outer-diameter", type=float, default=0.0413)
    parser.add_argument("--wall", type=float, default=0.00089)
    parser.add_argument("--length", type=float, required=True)
    parser.add_argument("--n-radial", type=int, required=True,
                        help="particle layers through the wall")
    parser.add_argument("--n-theta", type=int, required=True,
                        help="particles around the circumference")
    parser.add_argument("--n-axial", type=int, required=True,
                        help="particle layers along the axis")
    parser.add_argument("--steps", type=int, required=True)
    parser.add_argument("--horizon-factor", type=float, default=3.015)
    parser.add_argument("--youngs-modulus", type=float, default=69e9)
    parser.add_argument("--poissons-ratio", type=float, default=0.33)
    parser.add_argument("--density", type=float, default=2719.0)
    parser.add_argument("--radial-velocity", type=float, default=1.0)
    parser.add_argument("--dir", required=True)
    args = parser.parse_args()

    r_o = 0.5 * args.outer_diameter
    r_i = r_o - args.wall
    n = args.n_radial * args.n_theta * args.n_axial
    volume = math.pi * (r_o ** 2 - r_i ** 2) * args.length
    v_particle = volume / n
    spacing = v_particle ** (1.0 / 3.0)
    horizon = args.horizon_factor * spacing

    E, nu = args.youngs_modulus, args.poissons_ratio
    bulk = E / (3 * (1 - 2 * nu))
    shear = E / (2 * (1 + nu))
    # Stable time step of the peridynamic model is of the order of
    # Delta / c with c the longitudinal wave speed; a quarter of that.
    c = math.sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * args.density))
    dt = 0.25 * spacing / c

    os.makedirs(args.dir, exist_ok=True)
    margin = horizon
    with open(os.path.join(args.dir, "tube.data"), "w") as out:
        out.write("meshfrac throughput peer: unnotched tube, cylindrical lattice\n\n")
        out.write(f"{n} atoms\n1 atom types\n\n")
        out.write(f"{-margin:.9e} {args.length + margin:.9e} xlo xhi\n")
        out.write(f"{-r_o - margin:.9e} {r_o + margin:.9e} ylo yhi\n")
        out.write(f"{-r_o - margin:.9e} {r_o + margin:.9e} zlo zhi\n\n")
        out.write("Atoms # peri\n\n")
        index = 1
        for k in range(args.n_axial):
            x = args.length * k / (args.n_axial - 1)
            for j in range(args.n_theta):
                theta = 2 * math.pi * j / args.n_theta
                for i in range(args.n_radial):
                    r = r_i + args.wall * i / (args.n_radial - 1)
                    out.write(f"{index} 1 {v_particle:.9e} {args.density} "
                              f"{x:.9e} {r * math.cos(theta):.9e} "
                              f"{r * math.sin(theta):.9e}\n")
                    index += 1

    with open(os.path.join(args.dir, "in.tube"), "w") as out:
        out.write(f"""# Peer of the meshfrac explicit throughput benchmark (written by
# lammps_tube.py): {n} particles, spacing {spacing:.6e} m, horizon {horizon:.6e} m.
units           si
boundary        f f f
atom_style      peri
atom_modify     map array
neighbor        {0.25 * spacing:.6e} bin
read_data       tube.data
pair_style      peri/lps
pair_coeff      * * {bulk:.6e} {shear:.6e} {horizon:.6e} 0.05 0.25
variable        vy atom {args.radial_velocity}*y/sqrt(y*y+z*z)
variable        vz atom {args.radial_velocity}*z/sqrt(y*y+z*z)
velocity        all set 0.0 v_vy v_vz sum no units box
fix             1 all nve
timestep        {dt:.6e}
thermo          {max(1, args.steps // 4)}
run             {args.steps}
""")
    print(f"particles {n} spacing {spacing:.6e} horizon {horizon:.6e} dt {dt:.3e}")


if __name__ == "__main__":
    main()
