// MLS shape functions on an irregular particle cloud: partition of unity,
// linear reproduction and the two gradient identities (doc/verification.md
// section 4.1) at every cell and boundary-face quadrature point, and the
// particle volumes partition the material volume.
//
// Cloud: the vertices of a 6 x 5 x 4 box mesh of [0,1.2] x [0,1] x [0,0.8]
// (h = 0.2), interior particles moved by up to 0.3 h in each direction,
// support radius 2.2 h (Support factor 2.2); a second, cell-centre cloud.
//
// Tolerance. The identities are exact in exact arithmetic for a linear
// basis; in floating point the error is ~ n_support * eps / rcond(A) on the
// scaled basis. With ~50 particles and rcond >= 1e-3 (reported) that is
// ~ 1e-11 in the worst case; observed 1e-15 .. 1e-14 (printed on stdout). We
// require 1e-12 (relative: the box has size ~1), as doc/verification.md
// section 4.1 asks.
// Gradients are O(1/r), r the support radius: the gradient identities are made
// relative by r (and the second by r / box length, its natural unit).

#include "efg_test_tools.h"
#include "tests.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <iomanip>
#include <iostream>
#include <meshfrac/efg/efg_values.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>

using namespace dealii;
using namespace meshfrac;

namespace
{
  void
  check_cloud(meshfrac_test::Log &log, const std::string &placement)
  {
    parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
    const Point<3>                          lower(0, 0, 0), upper(1.2, 1, 0.8);
    GridGenerator::subdivided_hyper_rectangle(tria, {6, 5, 4}, lower, upper);

    EFG::EFGParameters parameters;
    parameters.support_factor = 2.2;
    parameters.particle_placement =
      meshfrac::EFG::EFGParameters::particle_placement_names().parse(placement);
    EFG::ParticleSet<3> particles;
    particles.build(tria, parameters);
    log << placement << ": " << particles.n_global() << " particles, volume "
        << particles.total_volume() << " (box 0.96)\n";
    log.check(std::abs(particles.total_volume() - 0.96) < 1e-12,
              placement + ": particle volumes partition the material volume");
    // Move the particles that are not on the boundary (all cell centres).
    meshfrac_test::perturb_interior_particles(
      particles,
      tria,
      lower,
      upper,
      0.3,
      parameters.support_factor,
      parameters.fallback_support_factor);

    EFG::NeighbourSearch<3> search(particles,
                                   parameters.fallback_support_factor);
    EFG::ShapeTable<3>      cells, faces;
    cells.reinit_cells(tria, 3);
    cells.compute(search, nullptr, parameters.conditioning_threshold);
    faces.reinit_boundary_faces(tria, 3);
    faces.compute(search, nullptr, parameters.conditioning_threshold);

    for (const auto &[name, table] : {std::make_pair("cell", &cells),
                                      std::make_pair("boundary face", &faces)})
      {
        const auto report = table->conditioning().reduce(MPI_COMM_WORLD);
        const auto errors =
          meshfrac_test::identity_errors(*table, particles, 2.2 * 0.2, 1.2);
        log << "  " << name << " points: " << report.n_points << ", fallbacks: "
            << report.n_enlarged + report.n_shepard + report.n_removed
            << ", smallest rcond " << std::setprecision(2) << report.min_rcond
            << std::setprecision(8) << '\n';
        log.check(!report.any_flagged(),
                  placement + " " + name + ": no fallback needed");
        const char *what[4] = {"sum N = 1",
                               "sum N X = x",
                               "sum grad N = 0",
                               "sum X (x) grad N = I"};
        for (unsigned int i = 0; i < 4; ++i)
          if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
            std::cout << placement << " " << name << ": " << what[i] << ": "
                      << errors[i] << '\n';
        for (unsigned int i = 0; i < 4; ++i)
          log.check(errors[i] < 1e-12,
                    placement + " " + name + ": " + what[i] + " to 1e-12");
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;
  check_cloud(log, "mesh vertices");
  check_cloud(log, "cell centres");
  return log.status();
}
