// The MLS conditioning guard: points that see too few (or only coplanar)
// particles get the documented fallback and appear in the diagnostic; no
// shape function is NaN.
//
// Cloud: the vertices of a 4^3 unit-cube mesh (h = 0.25) with support
// radius 0.6 h, fallback factor 1.5 (enlarged radius 0.9 h). Probes:
// - a cell centre: no particle within 0.6 h (nearest at 0.866 h), 8 within
//   0.9 h -> MLS on the enlarged supports ("enlarged");
// - a face centre: 4 coplanar particles at 0.707 h -> the moment matrix is
//   singular -> Shepard functions;
// - an edge midpoint: 2 particles -> Shepard functions;
// - a point at a vertex: 1 particle -> Shepard (N = 1);
// - a point 2 h outside the cube: no particle -> dropped.
// And a regular probe with radius 2.2 h for contrast (every probe regular
// except the one outside, which sees 1 particle within 2.2 h and 26 within
// 3.3 h: enlarged).
//
// Each probe's status (EFG::MLSStatus) and particle count are checked
// against what the geometry implies, derived here without the library's
// neighbour search: the vertices strictly within the radius r (and within
// the enlarged radius 1.5 r) by brute force, and whether they span 3D (the
// linear basis needs 4 particles not in one plane: the scatter matrix of
// their positions has full rank, its smallest eigenvalue above 1e-6 of the
// largest; these clouds have ratios 0 or >= 0.1). Regular if those within r
// span 3D, else enlarged if those within 1.5 r do, else Shepard if any is
// within 1.5 r, else dropped. Shepard functions still sum to one, so
// partition of unity is checked at every probe with a support (to
// round-off, 1e-12: the extrapolating probe outside the cube has rcond
// ~ 1e-4).

#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/symmetric_tensor.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <meshfrac/efg/efg_values.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>
#include <sstream>

using namespace dealii;
using namespace meshfrac;

namespace
{
  /// The vertices of the n^3 mesh of the unit cube strictly within @p radius
  /// of @p x.
  std::vector<Point<3>>
  vertices_within(const Point<3> &x, const double radius, const unsigned int n)
  {
    std::vector<Point<3>> inside;
    for (unsigned int i = 0; i <= n; ++i)
      for (unsigned int j = 0; j <= n; ++j)
        for (unsigned int k = 0; k <= n; ++k)
          {
            const Point<3> v(1. * i / n, 1. * j / n, 1. * k / n);
            if (v.distance(x) < radius)
              inside.push_back(v);
          }
    return inside;
  }

  /// Whether @p points span 3D (not all in one plane).
  bool
  span_3d(const std::vector<Point<3>> &points)
  {
    if (points.size() < 4)
      return false;
    Point<3> mean;
    for (const auto &p : points)
      mean += p / static_cast<double>(points.size());
    SymmetricTensor<2, 3> scatter;
    for (const auto &p : points)
      scatter += symmetrize(outer_product(p - mean, p - mean));
    const auto lambda = eigenvalues(scatter); // descending
    return lambda[2] > 1e-6 * lambda[0];
  }

  /// The status and the number of particles in the support that the
  /// geometry implies for a probe at @p x with support radius @p radius
  /// and the fallback factor @p enlargement, on the n^3 mesh.
  std::pair<EFG::MLSStatus, unsigned int>
  expected_support(const Point<3>    &x,
                   const double       radius,
                   const double       enlargement,
                   const unsigned int n)
  {
    const auto regular = vertices_within(x, radius, n);
    if (span_3d(regular))
      return {EFG::MLSStatus::regular, regular.size()};
    const auto enlarged = vertices_within(x, enlargement * radius, n);
    if (span_3d(enlarged))
      return {EFG::MLSStatus::enlarged, enlarged.size()};
    return {enlarged.empty() ? EFG::MLSStatus::removed :
                               EFG::MLSStatus::shepard,
            enlarged.size()};
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_cube(tria, 4, 0, 1);
  const double h = 0.25;

  const std::vector<std::pair<std::string, Point<3>>> probes = {
    {"cell centre", Point<3>(1.5 * h, 1.5 * h, 1.5 * h)},
    {"face centre", Point<3>(1.5 * h, 1.5 * h, 2 * h)},
    {"edge midpoint", Point<3>(1.5 * h, 2 * h, 2 * h)},
    {"vertex", Point<3>(2 * h, 2 * h, 2 * h)},
    {"outside", Point<3>(1 + 2 * h, 0.5, 0.5)}};
  const char *names[] = {"regular", "enlarged", "Shepard", "dropped"};

  for (const double factor : {0.6, 2.2})
    {
      EFG::EFGParameters parameters;
      parameters.support_factor = factor; // of the longest edge h
      EFG::ParticleSet<3> particles;
      particles.build(tria, parameters);
      EFG::NeighbourSearch<3> search(particles,
                                     parameters.fallback_support_factor);

      // A serial test: one rank holds every particle of the cloud.
      std::vector<Point<3>> points;
      for (const auto &probe : probes)
        points.push_back(probe.second);
      EFG::ShapeTable<3> table;
      table.reinit_points(points);
      table.compute(search, nullptr, parameters.conditioning_threshold);

      log << "support factor " << factor << ":\n";
      EFG::EFGValues<3> values(table);
      bool              finite = true;
      for (unsigned int p = 0; p < probes.size(); ++p)
        {
          values.reinit_group(p);
          const auto s   = values.support(0);
          double     sum = 0;
          for (unsigned int k = 0; k < s.n; ++k)
            {
              finite = finite && std::isfinite(s.values[k]) &&
                       std::isfinite(s.gradients[k].norm());
              sum += s.values[k];
            }
          const auto [status, n] =
            expected_support(probes[p].second,
                             factor * h,
                             parameters.fallback_support_factor,
                             4);
          log << "  " << probes[p].first << ": " << s.n << " particles, "
              << names[static_cast<int>(values.status(0))]
              << " (geometry: " << n << " particles, "
              << names[static_cast<int>(status)] << ")\n";
          log.check(values.status(0) == status && s.n == n,
                    probes[p].first + ": the status and support that the "
                                      "geometry implies");
          if (s.n > 0)
            log.check(std::abs(sum - 1) < 1e-12,
                      probes[p].first + ": sum N = 1");
        }
      log.check(finite, "no NaN or infinity in any shape function or gradient");

      std::ostringstream diagnostic;
      table.conditioning().print(diagnostic);
      log << diagnostic.str();
    }
  return log.status();
}
