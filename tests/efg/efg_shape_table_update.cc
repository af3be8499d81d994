// EFG::ShapeTable::update() after a crack facet is added to the visibility:
// the updated table must hold exactly the shape data of a full recompute
// with the same obstacles (same CSR structure; N and Grad N equal to
// round-off, 1e-12 relative to the largest value), and only the groups
// whose supports can reach the facet may be rebuilt.
//
// Block [0,2] x [0,2] x [0,0.2] with cells 0.1 (20 x 20 x 2), particles on
// the vertices (support radius 0.2, enlarged by the fallback factor 1.5 at
// most: 0.3), 2x2x2 Gauss points per cell. The facet is a triangle in the
// plane x = 1.03 (between particle planes) over y in [0.85, 1.15] through
// the thickness; it blocks particles behind it for the nearby points. The
// groups that may be rebuilt are those of the cells within 0.3 + a cell
// diagonal of the facet's bounding box: bounded and printed with the
// count, which must be positive (the facet matters) and at most that bound.
// Observed: 140 of 800 groups rebuilt (bound 192), and the rebuilt data equal
// the full recompute bit for bit (difference 0); the same on 2 ranks.

#include "tests.h"

#include <cmath>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>
#include <meshfrac/efg/visibility.h>

using namespace dealii;
using namespace meshfrac;

namespace
{
  double
  magnitude(const double x)
  {
    return std::abs(x);
  }

  double
  magnitude(const Tensor<1, 3> &x)
  {
    return x.norm();
  }

  /// Largest |a - b| over two arrays (infinite if the sizes differ, NaN if
  /// any difference is NaN).
  template <typename T>
  double
  largest_difference(const std::vector<T> &a, const std::vector<T> &b)
  {
    if (a.size() != b.size())
      return std::numeric_limits<double>::infinity();
    double difference = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
      difference = meshfrac_test::nan_max(difference, magnitude(a[i] - b[i]));
    return difference;
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;
  const MPI_Comm                   comm = MPI_COMM_WORLD;

  parallel::distributed::Triangulation<3> tria(comm);
  GridGenerator::subdivided_hyper_rectangle(tria,
                                            {20, 20, 2},
                                            Point<3>(),
                                            Point<3>(2, 2, 0.2));
  EFG::EFGParameters  parameters;
  EFG::ParticleSet<3> particles;
  particles.build(tria, parameters);
  const EFG::NeighbourSearch<3> search(particles,
                                       parameters.fallback_support_factor);
  const double                  threshold = parameters.conditioning_threshold;

  EFG::Visibility<3> visibility;
  EFG::ShapeTable<3> updated;
  updated.reinit_cells(tria, parameters.quadrature_order);
  updated.compute(search, &visibility, threshold);
  const std::size_t entries_before = updated.n_entries();

  const BoundingBox<3> facet =
    visibility.add_facet({{Point<3>(1.03, 0.85, -0.1),
                           Point<3>(1.03, 1.15, -0.1),
                           Point<3>(1.03, 1, 0.5)}});
  const unsigned int rebuilt =
    Utilities::MPI::sum(updated.update({facet}), comm);

  EFG::ShapeTable<3> full;
  full.reinit_cells(tria, parameters.quadrature_order);
  full.compute(search, &visibility, threshold);

  // The structure must be identical, the values equal to round-off.
  const bool same_structure =
    updated.group_point_start == full.group_point_start &&
    updated.group_particle_start == full.group_particle_start &&
    updated.group_particles == full.group_particles &&
    updated.entry_start == full.entry_start &&
    updated.entry_local == full.entry_local && updated.status == full.status;
  double scale = 0;
  for (const auto &g : full.gradients)
    scale = meshfrac_test::nan_max(scale, g.norm());
  const double value_difference = meshfrac_test::nan_max_over_ranks(
    largest_difference(updated.values, full.values), comm);
  const double gradient_difference = meshfrac_test::nan_max_over_ranks(
    largest_difference(updated.gradients, full.gradients) / scale, comm);

  // Cells within reach of the facet: 0.3 (largest enlarged support) plus a
  // cell diagonal from its bounding box.
  const double reach          = 0.3 + std::sqrt(3.) * 0.1;
  unsigned int n_cells        = 0;
  unsigned int cells_in_reach = 0;
  for (const auto &cell : tria.active_cell_iterators())
    if (cell->is_locally_owned())
      {
        ++n_cells;
        Point<3> nearest;
        for (unsigned int d = 0; d < 3; ++d)
          nearest[d] = std::clamp(cell->center()[d],
                                  facet.get_boundary_points().first[d],
                                  facet.get_boundary_points().second[d]);
        cells_in_reach += cell->center().distance(nearest) <= reach ? 1 : 0;
      }
  n_cells        = Utilities::MPI::sum(n_cells, comm);
  cells_in_reach = Utilities::MPI::sum(cells_in_reach, comm);
  // The entries over all ranks before and after (compared, not subtracted:
  // unsigned counts would wrap if the facet added entries).
  const bool facet_matters =
    Utilities::MPI::sum<unsigned long long>(full.n_entries(), comm) <
    Utilities::MPI::sum<unsigned long long>(entries_before, comm);

  log << "cells " << n_cells << ", groups rebuilt by update() " << rebuilt
      << ", cells within reach of the facet " << cells_in_reach << '\n'
      << std::scientific << std::setprecision(1)
      << "largest difference to a full recompute: N " << value_difference
      << ", Grad N (relative) " << gradient_difference << std::defaultfloat
      << std::setprecision(8) << '\n';
  log.check(Utilities::MPI::min(same_structure ? 1 : 0, comm) == 1,
            "same CSR structure and status as a full recompute");
  log.check(value_difference < 1e-12 && gradient_difference < 1e-12,
            "same N and Grad N as a full recompute (1e-12)");
  log.check(facet_matters, "the facet removes particles from supports");
  log.check(rebuilt > 0 && rebuilt <= cells_in_reach,
            "only groups within reach of the facet are rebuilt");
  return log.status();
}
