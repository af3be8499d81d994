#!/usr/bin/env python3
"""Collect the runs of the explicit throughput benchmark into a table.

Reads RUNS, a file written by run.sh with one line per run:
    meshfrac-VARIANT RANKS SUMMARY_JSON COMMAND...
    lammps           RANKS LOG_LAMMPS   COMMAND...
(VARIANT: gauss or nodal, the EFG integration) prints the table and the
ratios of each meshfrac variant / LAMMPS, and writes results.md
(--output) with the table, the machine and the commands.
"""

import argparse
import datetime
import json
import os
import re
import subprocess


def meshfrac_row(summary_file):
    with open(summary_file) as f:
        s = json.load(f)
    wall = s["wall_time_s"]
    steps = s["steps"]
    # The throughput of the time stepping: the loop time without the
    # solution output (LAMMPS writes none in its loop either).
    output = s.get("time_output_s", 0.0)
    step_time = wall - output
    row = {
        "particles": s["n_particles"],
        "points": s["n_quadrature_points"],
        "steps": steps,
        "wall": wall,
        "output": output,
        "pps": s["n_particles"] * steps / step_time if step_time > 0 else 0,
        "qps": s["n_quadrature_points"] * steps / step_time if step_time > 0 else 0,
        "setup": s.get("total_wall_time_s", float("nan")) - wall,
    }
    force = s.get("time_internal_force_s")
    material = s.get("time_material_update_s")
    row["force"] = force
    row["material"] = material
    row["other"] = (step_time - force - material
                    if force is not None and material is not None else None)
    return row


def lammps_row(log_file):
    with open(log_file) as f:
        text = f.read()
    loop = re.search(r"Loop time of (\S+) on (\d+) procs for (\d+) steps "
                     r"with (\d+) atoms", text)
    if loop is None:
        raise SystemExit(f"report.py: error: no 'Loop time' line in {log_file}")
    wall, steps, atoms = float(loop.group(1)), int(loop.group(3)), int(loop.group(4))
    pair = re.search(r"^Pair\s*\|\s*\S+\s*\|\s*(\S+)", text, re.M)
    bonds = re.search(r"bonds/atom = (\S+)", text)
    setup = re.search(r"Total wall time: (\d+):(\d+):(\d+)", text)
    total = (int(setup.group(1)) * 3600 + int(setup.group(2)) * 60
             + int(setup.group(3))) if setup else float("nan")
    row = {
        "particles": atoms,
        "points": None,
        "steps": steps,
        "wall": wall,
        "pps": atoms * steps / wall,
        "qps": None,
        "output": None,
        "setup": total - wall,
        "force": float(pair.group(1)) if pair else None,
        "material": None,
        "bonds": float(bonds.group(1)) if bonds else None,
    }
    row["other"] = wall - row["force"] if row["force"] is not None else None
    return row


def fmt(value, spec):
    return "n/a" if value is None else format(value, spec)


def machine():
    # nproc counts OMP_NUM_THREADS, which run.sh sets to 1: ask without it.
    env = {k: v for k, v in os.environ.items() if k != "OMP_NUM_THREADS"}
    nproc = subprocess.run(["nproc"], capture_output=True, text=True,
                           env=env).stdout.strip()
    model = "unknown"
    lscpu = subprocess.run(["lscpu"], capture_output=True, text=True).stdout
    for line in lscpu.splitlines():
        if line.startswith("Model name:"):
            model = line.split(":", 1)[1].strip()
    return nproc, model


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("runs")
    parser.add_argument("--output", required=True)
    parser.add_argument("--load", default="", help="load average at the start")
    parser.add_argument("--load-end", default="", help="load average at the end")
    parser.add_argument("--versions", default="", help="meshfrac commit, LAMMPS version")
    parser.add_argument("--work", default="", help="directory of the runs")
    args = parser.parse_args()

    rows, commands = [], []
    with open(args.runs) as f:
        for line in f:
            code, ranks, path, command = line.rstrip("\n").split(" ", 3)
            row = (meshfrac_row(path) if code.startswith("meshfrac")
                   else lammps_row(path))
            row["code"], row["ranks"] = code, int(ranks)
            rows.append(row)
            commands.append(command)

    header = ("| code | ranks | particles | quadrature points | steps | loop time [s] "
              "| solution output [s] "
              "| particle-steps/s | quadrature-point-steps/s | internal force [s] "
              "| material update [s] | other [s] | set-up [s] |")
    lines = [header, "|" + "---|" * 13]
    for r in rows:
        lines.append(
            f"| {r['code']} | {r['ranks']} | {r['particles']} | {fmt(r['points'], 'd')} "
            f"| {r['steps']} | {r['wall']:.3f} | {fmt(r['output'], '.3f')} "
            f"| {r['pps']:.4g} | {fmt(r['qps'], '.4g')} "
            f"| {fmt(r['force'], '.3f')} | {fmt(r['material'], '.3f')} "
            f"| {fmt(r['other'], '.3f')} | {r['setup']:.1f} |")
    ratios = []
    variants = sorted({r["code"] for r in rows if r["code"] != "lammps"})
    for ranks in sorted({r["ranks"] for r in rows}):
        l = [r["pps"] for r in rows if r["ranks"] == ranks and r["code"] == "lammps"]
        for variant in variants:
            m = [r for r in rows if r["ranks"] == ranks and r["code"] == variant]
            if not (m and l):
                continue
            # Best of the rounds: on a shared machine the fastest run is the
            # one least disturbed by other jobs.
            lammps = max(l)
            best = max(m, key=lambda r: r["pps"])
            ratio = best["pps"] / lammps
            verdict = "meets" if ratio >= 1 else "misses"
            ratios.append(f"- {ranks} rank(s): {variant} / LAMMPS particle-steps/s = "
                          f"{ratio:.3f} ({verdict} the target >= 1); "
                          f"quadrature-point-steps/s / LAMMPS particle-steps/s = "
                          f"{best['qps'] / lammps:.3f} (best of {len(m)} and {len(l)} runs)")
    table = "\n".join(lines)
    print(table)
    print("\n".join(ratios))

    nproc, model = machine()
    bonds = [r["bonds"] for r in rows if r.get("bonds")]
    def points_per_particle(variant):
        m = [r for r in rows if r["code"] == variant]
        return m[0]["points"] / m[0]["particles"] if m else float("nan")
    now = datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")
    with open(args.output, "w") as out:
        out.write(f"""# Explicit step throughput: meshfrac EFG against LAMMPS peri/lps

Measured {now} by `bash benchmarks/explicit_throughput/run.sh` (issue 4).
Machine: {nproc} cores (`nproc`), {model} (`lscpu`); load average at the
start: {args.load}, at the end: {args.load_end} (1, 5, 15 minutes). The
machine is shared: the numbers carry the noise of other jobs, and a load
above the core count slows the 2-rank runs most. Versions: {args.versions}.

## Problem

Both codes run the same unnotched tube section (OD 41.3 mm, wall 0.89 mm,
0.328 m long) with the same particles: meshfrac's particles are the vertices
of its gmsh mesh (1 mm cells along and around, 127 around, 2 cells through
the wall: 3 layers); LAMMPS gets the same cylindrical lattice (3 x 127 x
329) from `lammps_tube.py`, each particle with volume V_tube / N.

- meshfrac: `tube_125k.prm`, elastic Al (E = 69 GPa, nu = 0.33, rho = 2719),
  fixed ends, a sudden 1 MPa internal pressure, no fracture, support 2 x
  the longest cell edge = 2 mm, time step 0.5 x shortest edge / wave speed,
  in two variants:
  - meshfrac-gauss: the default cell Gauss integration (2x2x2 points per
    cell and 2x2 per face: {points_per_particle("meshfrac-gauss"):.2f}
    quadrature points per particle);
  - meshfrac-nodal: `EFG/Integration = particles` (stabilised nodal
    integration, {points_per_particle("meshfrac-nodal"):.2f} points per
    particle, the stabilisation over the 12 nearest particles of each
    support, the default; the pressure at the inner-surface particles).
  The loop time is the time-stepping loop only (set-up excluded): the
  steps, the statistics rows and the two solution outputs (step 0 and the
  last step). The particle-steps/s are those of the time stepping, the
  loop time minus the solution output (summary.json `time_output_s`), as
  LAMMPS's loop writes no solution.
- LAMMPS: `pair_style peri/lps` with the bulk and shear moduli of the same
  material, lattice spacing Delta = (V_tube / N)^(1/3) = 0.666 mm (the cubic
  lattice of the same particle density), horizon 3.015 Delta = 2.01 mm (so
  about the size of meshfrac's supports), {fmt(bonds[0] if bonds else None, '.1f')}
  bonds per particle, a critical stretch no bond reaches, `fix nve`, an
  initial radial velocity of 1 m/s; "Loop time" gives the particle-steps/s.
  The time split shows LAMMPS's "Pair" time (the whole peridynamic force,
  dilatation included) as internal force. LAMMPS's set-up time is from its
  "Total wall time" (whole seconds) minus the loop time.

Per quadrature point, meshfrac's step does about the work of one
peridynamic particle (a support of ~40 particles against a family of ~30
bonds), so the ratio of quadrature-point-steps/s to LAMMPS's
particle-steps/s is printed too: the particle-step ratio is that ratio
divided by the points per particle.

The time split of meshfrac (internal force, material update, other = loop
time minus both and the solution output) comes from the summary.json keys `time_internal_force_s`
and `time_material_update_s`; "n/a" where the meshfrac build does not write
them yet.

## Results

{table}

{chr(10).join(ratios)}

## Commands

In `{args.work}` (set up by `run.sh`):

""")
        for c in commands:
            out.write(f"    {c}\n")


if __name__ == "__main__":
    main()
