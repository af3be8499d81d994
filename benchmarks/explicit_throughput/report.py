#!/usr/bin/env python3
"""Collect the runs of the explicit throughput benchmark into tables.

Reads RUNS, a file written by run.sh with one line per run:
    meshfrac-VARIANT SETUP RANKS SUMMARY_JSON COMMAND...
    lammps           SETUP RANKS LOG_LAMMPS   COMMAND...
(VARIANT: gauss or nodal, the EFG integration, with -fracture for fracture
on; SETUP: tube_125k or section_03mm), prints per set-up the table, the
ratios of each meshfrac variant / LAMMPS, the 2-rank / 1-rank throughput and
the memory per particle, and writes results.md (--output) with the tables,
the machine and the commands.
"""

import argparse
import datetime
import glob
import json
import os
import re
import subprocess


SETUPS = {
    "tube_125k": """A 0.328 m section of the experiment's unnotched tube (OD 41.3 mm, wall
0.89 mm) with the same particles in both codes: meshfrac's particles are the
vertices of its gmsh mesh (1 mm cells along and around, 127 around, 2 cells
through the wall: 3 layers; `tube_125k.prm`); LAMMPS gets the same
cylindrical lattice (3 x 127 x 329) from `lammps_tube.py`, each particle with
volume V_tube / N, lattice spacing Delta = (V_tube / N)^(1/3) = 0.666 mm (the
cubic lattice of the same particle density) and horizon 3.015 Delta =
2.01 mm (about the size of meshfrac's supports: ellipsoids of semi-axes
2 mm along and around, 0.89 mm through the wall).""",
    "section_03mm": """The standard peridynamic set-up at equal resolution: a 30 mm section of the
same tube; LAMMPS on a simple cubic lattice of 0.3 mm inside the wall
(`lammps_tube.py --lattice cubic`: 3 points through the 0.89 mm wall, volume
Delta^3 each) with horizon 3.015 Delta = 0.9045 mm; meshfrac with 0.3 mm
cells along and around and 2 through the wall (3 particle layers;
`section_03mm.prm`; supports: ellipsoids of semi-axes 0.6 mm along and
around, 0.89 mm through the wall).""",
}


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
        "setup_time": s.get("total_wall_time_s", float("nan")) - wall,
        "memory_max": s.get("peak_memory_bytes"),
        "memory_sum": s.get("peak_memory_bytes_sum"),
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
    # run.sh writes each rank's peak resident memory in kB (/usr/bin/time %M).
    memory = []
    for name in sorted(glob.glob(log_file + ".memory.*")):
        with open(name) as f:
            numbers = re.findall(r"^(\d+)\s*$", f.read(), re.M)
        if numbers:
            memory.append(1024.0 * float(numbers[-1]))
    row = {
        "particles": atoms,
        "points": None,
        "steps": steps,
        "wall": wall,
        "pps": atoms * steps / wall,
        "qps": None,
        "output": None,
        "setup_time": total - wall,
        "force": float(pair.group(1)) if pair else None,
        "material": None,
        "bonds": float(bonds.group(1)) if bonds else None,
        "memory_max": max(memory) if memory else None,
        "memory_sum": sum(memory) if memory else None,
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


def best(rows, **where):
    """The fastest of the rows that match @p where (best of the rounds: on a
    shared machine the fastest run is the one least disturbed by others)."""
    m = [r for r in rows if all(r[k] == v for k, v in where.items())]
    return (max(m, key=lambda r: r["pps"]), len(m)) if m else (None, 0)


def setup_section(rows):
    """The table of one set-up's @p rows and the notes: the ratios to LAMMPS,
    the 2-rank / 1-rank throughput, LAMMPS's bonds per particle."""
    header = ("| code | ranks | particles | quadrature points | steps | loop time [s] "
              "| solution output [s] "
              "| particle-steps/s | quadrature-point-steps/s | internal force [s] "
              "| material update [s] | other [s] | set-up [s] "
              "| peak memory, sum over ranks [MB] | bytes per particle |")
    lines = [header, "|" + "---|" * 15]
    for r in rows:
        per_particle = (r["memory_sum"] / r["particles"]
                        if r["memory_sum"] is not None else None)
        lines.append(
            f"| {r['code']} | {r['ranks']} | {r['particles']} | {fmt(r['points'], 'd')} "
            f"| {r['steps']} | {r['wall']:.3f} | {fmt(r['output'], '.3f')} "
            f"| {r['pps']:.4g} | {fmt(r['qps'], '.4g')} "
            f"| {fmt(r['force'], '.3f')} | {fmt(r['material'], '.3f')} "
            f"| {fmt(r['other'], '.3f')} | {r['setup_time']:.1f} "
            f"| {fmt(r['memory_sum'] / 2**20 if r['memory_sum'] else None, '.0f')} "
            f"| {fmt(per_particle, '.0f')} |")
    notes = []
    variants = sorted({r["code"] for r in rows if r["code"] != "lammps"})
    all_ranks = sorted({r["ranks"] for r in rows})
    for ranks in all_ranks:
        lammps, n_lammps = best(rows, ranks=ranks, code="lammps")
        for variant in variants:
            m, n_m = best(rows, ranks=ranks, code=variant)
            if not (m and lammps):
                continue
            ratio = m["pps"] / lammps["pps"]
            verdict = "meets" if ratio >= 1 else "misses"
            notes.append(f"- {ranks} rank(s): {variant} / LAMMPS particle-steps/s = "
                         f"{ratio:.3f} ({verdict} the target >= 1); "
                         f"quadrature-point-steps/s / LAMMPS particle-steps/s = "
                         f"{m['qps'] / lammps['pps']:.3f} (best of {n_m} and {n_lammps} runs)")
    if 1 in all_ranks and 2 in all_ranks:
        for code in variants + ["lammps"]:
            one, _ = best(rows, ranks=1, code=code)
            two, _ = best(rows, ranks=2, code=code)
            if one and two:
                notes.append(f"- {code}: 2 ranks / 1 rank particle-steps/s = "
                             f"{two['pps'] / one['pps']:.2f}")
    bonds = [r["bonds"] for r in rows if r.get("bonds")]
    if bonds:
        notes.append(f"- LAMMPS bonds per particle: {bonds[0]:.1f}")
    return "\n".join(lines), "\n".join(notes)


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
            code, setup, ranks, path, command = line.rstrip("\n").split(" ", 4)
            row = (meshfrac_row(path) if code.startswith("meshfrac")
                   else lammps_row(path))
            row["code"], row["setup"], row["ranks"] = code, setup, int(ranks)
            rows.append(row)
            commands.append(command)

    sections = []
    for setup in [s for s in SETUPS if any(r["setup"] == s for r in rows)]:
        table, notes = setup_section([r for r in rows if r["setup"] == setup])
        print(f"## {setup}\n{table}\n{notes}\n")
        sections.append(f"### {setup}\n\n{SETUPS[setup]}\n\n{table}\n\n{notes}\n")

    nproc, model = machine()
    now = datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")
    with open(args.output, "w") as out:
        out.write(f"""# Explicit step throughput and memory: meshfrac EFG against LAMMPS peri/lps

Measured {now} by `bash benchmarks/explicit_throughput/run.sh` (issues 4 and 18).
Machine: {nproc} cores (`nproc`), {model} (`lscpu`); load average at the
start: {args.load}, at the end: {args.load_end} (1, 5, 15 minutes). The
machine is shared: the numbers carry the noise of other jobs, and a load
above the core count slows the 2-rank runs most. Versions: {args.versions}.

## Problem

Both codes run an unnotched section of the experiment's tube under a sudden
load, in the two set-ups below.

- meshfrac: Al 6061-T6 (E = 69 GPa, nu = 0.33, rho = 2719), fixed ends, a
  sudden 1 MPa internal pressure, the default supports (`EFG/Support shape
  = ellipsoid`: semi-axes 2 x the cell spacing in each direction), time
  step 0.5 x shortest edge / wave speed, in four variants:
  - meshfrac-nodal: the default `EFG/Integration = particles` (stabilised
    nodal integration, one point per particle, the stabilisation over the
    12 nearest particles of each support), elastic, fracture off;
  - meshfrac-gauss: `EFG/Integration = cell Gauss` (2x2x2 points per cell
    and 2x2 per face), elastic, fracture off;
  - meshfrac-gauss-fracture, meshfrac-nodal-fracture: the same with
    `Fracture/Enable = true` and the Zhou viscoplastic model, every other
    entry at its default (the criterion is evaluated, the bonds and the
    visibility are kept; nothing breaks at 1 MPa).
  The loop time is the time-stepping loop only (set-up excluded): the
  steps, the statistics rows and the two solution outputs (step 0 and the
  last step). The particle-steps/s are those of the time stepping, the
  loop time minus the solution output (summary.json `time_output_s`), as
  LAMMPS's loop writes no solution. The time split (internal force,
  material update, other = loop time minus both and the solution output)
  comes from summary.json's `time_internal_force_s` and
  `time_material_update_s`; the memory from its `peak_memory_bytes_sum`
  (the peak resident memory of every rank, set-up included, summed).
- LAMMPS: `pair_style peri/lps` with the bulk and shear moduli of the same
  material, a critical stretch no bond reaches, `fix nve`, an initial radial
  velocity of 1 m/s; "Loop time" gives the particle-steps/s, the "Pair" time
  (the whole peridynamic force, dilatation included) is shown as internal
  force, the set-up time is its "Total wall time" (whole seconds) minus the
  loop time, and the memory the peak resident memory of each rank
  (`/usr/bin/time -f %M`), summed.

Per quadrature point, meshfrac's step does about the work of one
peridynamic particle, so the ratio of quadrature-point-steps/s to LAMMPS's
particle-steps/s is printed too: the particle-step ratio is that ratio
divided by the points per particle.

## Results

{chr(10).join(sections)}
## Commands

In `{args.work}` (set up by `run.sh`):

""")
        for c in commands:
            out.write(f"    {c}\n")


if __name__ == "__main__":
    main()
