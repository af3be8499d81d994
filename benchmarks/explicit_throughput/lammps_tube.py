#!/usr/bin/env python3
"""Write the LAMMPS peer of the meshfrac throughput benchmark.

Two lattices of the unnotched tube:

- cylindrical (the set-up tube_125k): the layout of meshfrac's particles (the
  vertices of its hexahedral mesh), the given number of radial layers from
  the inner to the outer radius, n_theta particles around and n_x along the
  axis.  Every particle has the volume V_tube / N; the lattice spacing is
  the spacing of the cubic lattice of the same particle density,
  Delta = (V_tube / N)^(1/3);
- cubic (the set-up section_03mm, the standard peridynamic discretisation):
  the points of a simple cubic lattice of spacing Delta (--spacing) inside
  the tube's wall, each of volume Delta^3.

The horizon is 3.015 Delta in both.  The material is elastic (peri/lps, bulk and shear modulus of
Al 6061), with a critical stretch that no bond reaches in the run.  The
initial velocity is a uniform radial velocity, so the tube breathes.

Writes DIR/tube.data (atom_style peri) and DIR/in.tube, and prints the
particle count, the spacing and the horizon.
"""

import argparse
import math
import os


def cylindrical_lattice(r_i, wall, length, n_radial, n_theta, n_axial):
    """The (x, y, z) of meshfrac's particle layout, the axis along x."""
    positions = []
    for k in range(n_axial):
        x = length * k / (n_axial - 1)
        for j in range(n_theta):
            theta = 2 * math.pi * j / n_theta
            for i in range(n_radial):
                r = r_i + wall * i / (n_radial - 1)
                positions.append((x, r * math.cos(theta), r * math.sin(theta)))
    return positions


def cubic_lattice(r_i, r_o, length, spacing):
    """The points of the simple cubic lattice of @p spacing in the wall
    r_i <= r <= r_o, 0 <= x <= length (a lattice point at the origin of y, z
    and at x = 0)."""
    positions = []
    n_x = int(math.floor(length / spacing + 1e-9)) + 1
    n_yz = int(math.ceil(r_o / spacing))
    for k in range(n_x):
        for j in range(-n_yz, n_yz + 1):
            for i in range(-n_yz, n_yz + 1):
                y, z = j * spacing, i * spacing
                if r_i <= math.hypot(y, z) <= r_o:
                    positions.append((k * spacing, y, z))
    return positions


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--outer-diameter", type=float, default=0.0413)
    parser.add_argument("--wall", type=float, default=0.00089)
    parser.add_argument("--length", type=float, required=True)
    parser.add_argument("--lattice", choices=["cylindrical", "cubic"],
                        default="cylindrical")
    parser.add_argument("--n-radial", type=int,
                        help="cylindrical: particle layers through the wall")
    parser.add_argument("--n-theta", type=int,
                        help="cylindrical: particles around the circumference")
    parser.add_argument("--n-axial", type=int,
                        help="cylindrical: particle layers along the axis")
    parser.add_argument("--spacing", type=float,
                        help="cubic: the lattice spacing [m]")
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
    if args.lattice == "cylindrical":
        if None in (args.n_radial, args.n_theta, args.n_axial):
            parser.error("the cylindrical lattice needs --n-radial, --n-theta, --n-axial")
        positions = cylindrical_lattice(r_i, args.wall, args.length,
                                        args.n_radial, args.n_theta, args.n_axial)
        volume = math.pi * (r_o ** 2 - r_i ** 2) * args.length
        v_particle = volume / len(positions)
        spacing = v_particle ** (1.0 / 3.0)
    else:
        if args.spacing is None:
            parser.error("the cubic lattice needs --spacing")
        spacing = args.spacing
        positions = cubic_lattice(r_i, r_o, args.length, spacing)
        v_particle = spacing ** 3
    n = len(positions)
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
        out.write(f"meshfrac throughput peer: unnotched tube, {args.lattice} lattice\n\n")
        out.write(f"{n} atoms\n1 atom types\n\n")
        out.write(f"{-margin:.9e} {args.length + margin:.9e} xlo xhi\n")
        out.write(f"{-r_o - margin:.9e} {r_o + margin:.9e} ylo yhi\n")
        out.write(f"{-r_o - margin:.9e} {r_o + margin:.9e} zlo zhi\n\n")
        out.write("Atoms # peri\n\n")
        for index, (x, y, z) in enumerate(positions, start=1):
            out.write(f"{index} 1 {v_particle:.9e} {args.density} "
                      f"{x:.9e} {y:.9e} {z:.9e}\n")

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
