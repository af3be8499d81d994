#!/bin/bash
# Set-up cost of the EFG discretisation (particles, neighbour search, MLS
# shape functions) and shape-data memory per quadrature point on the gmsh
# tube, for three tube lengths (N ~ 15k, 46k, 138k particles):
#
#     bash benchmarks/efg_shape_functions/run.sh [build_dir]
#
# build_dir (default: build/ next to benchmarks/) must be configured with
# -DMESHFRAC_BENCHMARKS=ON; this script builds the benchmark target there.
# LENGTHS="..." changes the tube lengths [m], NP=2 runs on 2 MPI ranks.
# Prints the measurements and writes results.md next to this script
# (RESULTS=file writes elsewhere). Takes about a minute.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=$(cd "${1:-$here/../../build}" && pwd)
lengths=${LENGTHS:-"0.04 0.12 0.36"}
np=${NP:-1}
results=${RESULTS:-$here/results.md}
python=/usr/bin/python3
[ -x "$python" ] || python=python3
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1

cmake -DMESHFRAC_BENCHMARKS=ON "$build" > /dev/null
cmake --build "$build" --target meshfrac-benchmark-efg-shape-functions -j2
program=$build/meshfrac-benchmark-efg-shape-functions

work=$build/benchmarks/efg_shape_functions
mkdir -p "$work"
cd "$work"
load=$(cut -d' ' -f1-3 /proc/loadavg)
command="mpirun -np $np $program $lengths"
echo "== $command"
$command | tee benchmark.log

"$python" - "$results" "$command" "$load" <<'PYTHON'
import datetime, math, os, subprocess, sys
results, command, load = sys.argv[1:4]
rows = []
for line in open("benchmark.log"):
    if line.startswith("RESULT "):
        f = line.split()[1:]
        rows.append(dict(length=float(f[0]), n=int(f[1]), q=int(f[2]),
                         entries=float(f[3]), bytes=float(f[4]), mesh=float(f[5]),
                         particles=float(f[6]), tree=float(f[7]), quad=float(f[8]),
                         queries=float(f[9]), shape=float(f[10]), ranks=int(f[11])))
model = "unknown"
for l in subprocess.run(["lscpu"], capture_output=True, text=True).stdout.splitlines():
    if l.startswith("Model name:"):
        model = l.split(":", 1)[1].strip()
# nproc counts OMP_NUM_THREADS (set to 1 above): ask without it.
env = {k: v for k, v in os.environ.items() if k != "OMP_NUM_THREADS"}
nproc = subprocess.run(["nproc"], capture_output=True, text=True, env=env).stdout.strip()
now = datetime.datetime.now().astimezone().strftime("%Y-%m-%d %H:%M %Z")

def table(header, rows):
    """A Markdown table: the header cells, then one list of cells a row."""
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(row) + " |" for row in rows]
    return "\n".join(lines)

t1 = table(["tube length [m]", "particles", "quadrature points",
            "particles per support", "bytes per point", "mesh [s]",
            "particles [s]", "search tree [s]", "quadrature [s]",
            "search queries [s]", "shape table [s]"],
           [[f"{r['length']:g}", str(r['n']), str(r['q']), f"{r['entries']:.1f}",
             f"{r['bytes']:.0f}", f"{r['mesh']:.2f}"]
            + [f"{r[k]:.3f}" for k in ("particles", "tree", "quad", "queries", "shape")]
            for r in rows])
# Scaling: time per particle (per point), and log N relative to the
# smallest size (the growth that O(N log N) allows).
t2 = table(["particles", "log N / log N_0", "particles [us/particle]",
            "search tree [us/particle]", "search queries [us/point]",
            "shape table [us/point]", "MLS alone (shape table - queries) [us/point]"],
           [[str(r['n']), f"{math.log(r['n']) / math.log(rows[0]['n']):.3f}",
             f"{1e6 * r['particles'] / r['n']:.2f}", f"{1e6 * r['tree'] / r['n']:.2f}",
             f"{1e6 * r['queries'] / r['q']:.2f}", f"{1e6 * r['shape'] / r['q']:.2f}",
             f"{1e6 * (r['shape'] - r['queries']) / r['q']:.2f}"]
            for r in rows])
with open(results, "w") as out:
    out.write(f"""# EFG set-up: particles, neighbour search, MLS shape functions

Measured {now} by `bash benchmarks/efg_shape_functions/run.sh`
(MPI ranks: {rows[0]['ranks'] if rows else '?'}). Machine: {nproc} cores (`nproc`),
{model} (`lscpu`); load average at the start: {load}. The machine is shared:
the times carry the noise of other jobs.

The unnotched tube of the experiment (OD 41.3 mm, wall 0.89 mm), 1 mm cells
along and around, 2 through the wall, at three lengths; default EFG
parameters (particles on the mesh vertices, support radius 2 x the longest
cell edge, 2x2x2 Gauss points, linear MLS basis). Phases, wall clock:
mesh = gmsh meshing and reading into the distributed triangulation;
particles = `ParticleSet::build`; search tree = the `NeighbourSearch`
R-trees; quadrature = `ShapeTable::reinit_cells`; search queries =
`NeighbourSearch::find` at every quadrature point; shape table =
`ShapeTable::compute` (the same queries plus the MLS values and gradients
with the conditioning guard). Bytes per point: `ShapeTable::bytes_per_point`
(CSR shape data and point geometry).

{t1}

Scaling (the particle density is the same, only the length changes):

{t2}

O(N log N) means the time per particle (or per point, the number of points
per particle being fixed) may grow at most like log N / log N_0 from row to
row; a constant time per particle is O(N). The bytes per point are set by
the particles per support, not by N (they grow slightly with N only
because the tube ends, where supports are cut off, weigh less).

Command:

    {command}
""")
print(f"wrote {results}")
PYTHON
