// Supports on the cells of a thick wall (issue 18; doc/theory.md section 2.3,
// doc/verification.md section 4.1): a tube of OD 41.3 mm with a 6 mm wall,
// 2 cells through it (3 mm), 0.83 .. 1.17 mm around and 1 mm along (aspect
// ratio 2.6 .. 3.6), 4 mm long; particles on the vertices,
// support factor 2, 2x2x2 Gauss points and the boundary-face points.
//
// Neighbours. A support of volume V_s holds about V_s / V_cell particles
// (one vertex per cell). EFG/Support shape = sphere: the radius is 2 x the
// longest edge (6 mm), V_s / V_cell = 4/3 pi 6^3 / 3 = 300 mm^3 / mm^3, cut
// by the 6 mm wall to about a half; ellipsoid: semi-axes 2 x the spacing
// in each direction, V_s / V_cell = 4/3 pi 2^3 = 33.5 for any cell shape.
// Required: the expected counts (ParticleSet, uncut) equal these to 10% (the
// cells are not boxes, and their edges vary); the mean number of particles per
// quadrature point below 40 with ellipsoids (33.5 in the interior, fewer at
// the surfaces that cut the supports; observed: printed) and above 100 with
// spheres (the issue: hundreds); the largest below 60 with ellipsoids.
//
// Linear reproduction (the patch test of the shape functions): sum N = 1,
// sum N X = x, sum grad N = 0, sum X (x) grad N = I at every point to 1e-12
// (relative: as in efg_mls_identities with r = the largest support radius
// and the length = the tube's outer radius, which also divides the error of
// sum N X), no fallback, and the smallest rcond of
// the scaled moment matrix above 1e-4 (the basis is scaled by the largest
// radius: through the wall the moments are (3 mm / 6 mm)^2 smaller than
// around and along, so rcond is smaller than on cubic cells by about 4;
// observed: printed).

#include "efg_test_tools.h"
#include "tests.h"
#include "tube_mesh_tools.h"

#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <iomanip>
#include <iostream>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>

using namespace dealii;
using namespace meshfrac;

namespace
{
  /// Mean and largest number of particles per point of @p table, all ranks.
  std::pair<double, unsigned int>
  particles_per_point(const EFG::ShapeTable<3> &table)
  {
    unsigned int largest = 0;
    for (unsigned int q = 0; q < table.n_points(); ++q)
      largest =
        std::max(largest, table.entry_start[q + 1] - table.entry_start[q]);
    const double n_entries =
      Utilities::MPI::sum(static_cast<double>(table.n_entries()),
                          MPI_COMM_WORLD);
    const double n_points =
      Utilities::MPI::sum(static_cast<double>(table.n_points()),
                          MPI_COMM_WORLD);
    return {n_entries / n_points, Utilities::MPI::max(largest, MPI_COMM_WORLD)};
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  const auto geometry = meshfrac_test::thick_wall_geometry(0.004);
  parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
  meshfrac_test::mesh_tube(geometry, tria);

  for (const auto shape : {EFG::EFGParameters::SupportShape::sphere,
                           EFG::EFGParameters::SupportShape::ellipsoid})
    {
      const bool ellipsoid =
        shape == EFG::EFGParameters::SupportShape::ellipsoid;
      const std::string name =
        EFG::EFGParameters::support_shape_names().name(shape);
      const meshfrac_test::ShapedSupports supports(tria, shape);
      const EFG::EFGParameters           &parameters = supports.parameters;
      const EFG::ParticleSet<3>          &particles  = supports.particles;
      const EFG::NeighbourSearch<3>      &search     = supports.search;
      EFG::ShapeTable<3>                  cells, faces;
      cells.reinit_cells(tria, parameters.quadrature_order);
      cells.compute(search, nullptr, parameters.conditioning_threshold);
      faces.reinit_boundary_faces(tria, parameters.quadrature_order);
      faces.compute(search, nullptr, parameters.conditioning_threshold);

      const double expected      = particles.expected_particles_per_support();
      const auto [mean, largest] = particles_per_point(cells);
      log << name << ": " << particles.n_global()
          << " particles, largest support radius [mm] "
          << 1e3 * particles.max_support_radius() << std::setprecision(3)
          << ", expected particles per support " << expected
          << ", particles per cell point: mean " << mean << ", largest "
          << largest << std::setprecision(8) << '\n';
      const double expected_exactly =
        ellipsoid ? 4. / 3 * numbers::PI * 8 : 4. / 3 * numbers::PI * 216 / 3;
      log.check(std::abs(expected / expected_exactly - 1) < 0.1,
                name + ": expected particles per support within 10% of " +
                  std::to_string(static_cast<int>(expected_exactly)));
      if (!ellipsoid)
        {
          log.check(mean > 100, "sphere: more than 100 particles per point");
          continue;
        }
      log.check(mean < 40, "ellipsoid: fewer than 40 particles per point");
      log.check(largest < 60, "ellipsoid: at most 60 particles per point");

      for (const auto &[what, table] :
           {std::make_pair("cell", &cells),
            std::make_pair("boundary face", &faces)})
        {
          const auto report = table->conditioning().reduce(MPI_COMM_WORLD);
          auto       errors =
            meshfrac_test::identity_errors(*table,
                                           particles,
                                           particles.max_support_radius(),
                                           geometry.outer_radius());
          errors[1] /= geometry.outer_radius();
          log << "  " << what << " points: " << report.n_points
              << ", fallbacks: "
              << report.n_enlarged + report.n_shepard + report.n_removed
              << ", smallest rcond " << std::setprecision(2) << report.min_rcond
              << std::setprecision(8) << '\n';
          log.check(!report.any_flagged(),
                    std::string(what) + ": no fallback needed");
          log.check(report.min_rcond > 1e-4,
                    std::string(what) + ": smallest rcond above 1e-4");
          const char *identity[4] = {"sum N = 1",
                                     "sum N X = x",
                                     "sum grad N = 0",
                                     "sum X (x) grad N = I"};
          for (unsigned int i = 0; i < 4; ++i)
            {
              if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
                std::cout << what << ": " << identity[i] << ": " << errors[i]
                          << '\n';
              log.check(errors[i] < 1e-12,
                        std::string(what) + ": " + identity[i] + " to 1e-12");
            }
        }
    }
  return log.status();
}
