/**
 * @file
 * Benchmark of the set-up of the EFG discretisation on the gmsh tube: how the
 * cost of building the particles, the neighbour search and the MLS shape
 * functions grows with the number of particles, and the memory of the shape
 * data per quadrature point.
 *
 * For each tube length given on the command line (default 0.04 0.12 0.36 m:
 * three sizes, a factor 3 apart), the unnotched tube of the experiment (OD
 * 41.3 mm, wall 0.89 mm, 1 mm cells, 2 through the wall, uniform along the
 * axis) is meshed with gmsh and read into a distributed triangulation; then,
 * with the default EFG parameters (particles on the mesh vertices, support
 * factor 2, 2x2x2 Gauss points), these phases are timed (wall clock, all
 * ranks synchronised):
 *
 * - particles: ParticleSet::build (positions, volumes, radii, ghosts);
 * - search tree: the NeighbourSearch constructor (R-trees of the supports);
 * - quadrature: ShapeTable::reinit_cells (Gauss points and JxW);
 * - search queries: NeighbourSearch::find at every quadrature point (the
 *   queries alone, as ShapeTable::compute makes them);
 * - shape table: ShapeTable::compute (the queries again plus the MLS values
 *   and gradients, conditioning guard included).
 *
 * Printed per size: particles, quadrature points, mean particles per
 * support, the times, the time per particle or per quadrature point, and
 * ShapeTable::bytes_per_point (averaged over ranks, weighted by points).
 * The last line of each size is a machine-readable "RESULT" line for
 * run.sh. O(N log N) shows as a time per particle that grows no faster than
 * log N from one size to the next.
 *
 * Usage: meshfrac-benchmark-efg-shape-functions [length ...]
 *        mpirun -np 2 meshfrac-benchmark-efg-shape-functions [length ...]
 */

#include <cstdlib>
#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/distributed/tria.h>
#include <iomanip>
#include <iostream>
#include <meshfrac/core/mpi_tools.h>
#include <meshfrac/efg/efg_parameters.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>
#include <meshfrac/geometry/background_mesh.h>
#include <meshfrac/geometry/geometry_parameters.h>
#include <meshfrac/geometry/notched_tube_mesher.h>
#include <string>
#include <vector>

using namespace dealii;
using namespace meshfrac;

namespace
{
  /// The measured quantities of one tube size.
  struct Measurement
  {
    double                  length            = 0;
    types::global_dof_index n_particles       = 0;
    unsigned long long      n_points          = 0;
    double                  entries_per_point = 0;
    double                  found_per_point   = 0;
    double                  bytes_per_point   = 0;
    double t_mesh = 0, t_particles = 0, t_tree = 0, t_quadrature = 0,
           t_queries = 0, t_shape = 0;
  };



  /**
   * Mesh the unnotched tube of length @p length and time the set-up phases
   * of the EFG discretisation on it. Collective.
   */
  Measurement
  measure(const double length, const MPI_Comm comm)
  {
    Measurement m;
    m.length = length;

    Geometry::GeometryParameters geometry;
    geometry.tube_length          = length;
    geometry.notch_length         = 0;
    geometry.notch_axial_position = 0.5 * length;
    geometry.cell_size            = 1e-3;
    geometry.far_field_cell_size  = 0;

    Timer timer(comm, true);
    run_on_root(comm, [&]() {
      Geometry::write_notched_tube_mesh(geometry, "benchmark_tube.msh");
    });
    parallel::distributed::Triangulation<3> tria(comm);
    Geometry::read_background_mesh("benchmark_tube.msh", tria);
    m.t_mesh = timer.wall_time();

    const EFG::EFGParameters parameters;
    EFG::ParticleSet<3>      particles;
    timer.restart();
    particles.build(tria, parameters);
    m.t_particles = timer.wall_time();
    m.n_particles = particles.n_global();

    timer.restart();
    const EFG::NeighbourSearch<3> search(particles,
                                         parameters.fallback_support_factor);
    m.t_tree = timer.wall_time();

    EFG::ShapeTable<3> table;
    timer.restart();
    table.reinit_cells(tria, parameters.quadrature_order);
    m.t_quadrature = timer.wall_time();

    // The queries alone: the supports that cover each quadrature point.
    std::vector<unsigned int> neighbours;
    unsigned long long        n_found = 0;
    timer.restart();
    for (unsigned int q = 0; q < table.n_points(); ++q)
      {
        search.find(table.points[q], false, neighbours);
        n_found += neighbours.size();
      }
    m.t_queries = timer.wall_time();

    timer.restart();
    table.compute(search, nullptr, parameters.conditioning_threshold);
    m.t_shape = timer.wall_time();

    m.n_points =
      Utilities::MPI::sum<unsigned long long>(table.n_points(), comm);
    const double n_entries =
      Utilities::MPI::sum(static_cast<double>(table.n_entries()), comm);
    const double bytes =
      Utilities::MPI::sum(table.bytes_per_point() * table.n_points(), comm);
    m.entries_per_point = n_entries / m.n_points;
    m.bytes_per_point   = bytes / m.n_points;
    m.found_per_point =
      Utilities::MPI::sum(static_cast<double>(n_found), comm) / m.n_points;
    return m;
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  const bool root = Utilities::MPI::this_mpi_process(comm) == 0;

  std::vector<double> lengths;
  for (int i = 1; i < argc; ++i)
    lengths.push_back(std::atof(argv[i]));
  if (lengths.empty())
    lengths = {0.04, 0.12, 0.36};

  try
    {
      for (const double length : lengths)
        {
          const Measurement m = measure(length, comm);
          if (!root)
            continue;
          const double per_particle = 1e6 / m.n_particles;
          const double per_point    = 1e6 / m.n_points;
          std::cout << std::fixed << std::setprecision(3) << "tube length "
                    << length << " m: " << m.n_particles << " particles, "
                    << m.n_points << " quadrature points, "
                    << std::setprecision(1) << m.entries_per_point
                    << " particles per support, " << std::setprecision(0)
                    << m.bytes_per_point << " bytes/point\n"
                    << std::setprecision(3) << "  mesh (gmsh + read)     "
                    << m.t_mesh << " s\n"
                    << "  particles              " << m.t_particles << " s  "
                    << m.t_particles * per_particle << " us/particle\n"
                    << "  search tree            " << m.t_tree << " s  "
                    << m.t_tree * per_particle << " us/particle\n"
                    << "  quadrature points      " << m.t_quadrature << " s  "
                    << m.t_quadrature * per_point << " us/point\n"
                    << "  search queries         " << m.t_queries << " s  "
                    << m.t_queries * per_point << " us/point ("
                    << std::setprecision(1) << m.found_per_point
                    << " supports found per point)\n"
                    << std::setprecision(3) << "  shape table (+queries) "
                    << m.t_shape << " s  " << m.t_shape * per_point
                    << " us/point\n"
                    << std::defaultfloat << std::setprecision(6) << "RESULT "
                    << length << ' ' << m.n_particles << ' ' << m.n_points
                    << ' ' << m.entries_per_point << ' ' << m.bytes_per_point
                    << ' ' << m.t_mesh << ' ' << m.t_particles << ' '
                    << m.t_tree << ' ' << m.t_quadrature << ' ' << m.t_queries
                    << ' ' << m.t_shape << ' '
                    << Utilities::MPI::n_mpi_processes(comm) << std::endl;
        }
    }
  catch (const std::exception &e)
    {
      std::cerr << "meshfrac-benchmark-efg-shape-functions: error: " << e.what()
                << '\n';
      return 1;
    }
  return 0;
}
