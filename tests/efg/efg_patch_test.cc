// Patch test (doc/verification.md section 4.2), in two parts.
//
// 1. Where the quadrature is exact, to round-off. A uniform stress sigma
//    gives the internal force f_I = sigma . r_I at particle I with the
//    integration residual r_I = sum_q Grad N_I(x_q) w_q, and the linear
//    field passes the patch test iff r_I equals the boundary integral of
//    N_I n: for a particle whose support does not reach the boundary, iff
//    r_I = 0. Gauss quadrature integrates the rational Grad N_I exactly
//    nowhere in general, but on a regular lattice (the vertices of a 10^3
//    mesh of the unit cube, h = 0.1, support radius r = 2 h) it does so by
//    symmetry for every particle at least 2 r from the boundary (27
//    particles): all particles within 2 r of X_I, so N_I is symmetric under
//    the reflections through X_I, Grad N_I antisymmetric, and the Gauss
//    points of the aligned cells symmetric, so the sum vanishes up to
//    round-off. Bound: |r_I| / sum_q |Grad N_I| w_q < 1e-10, against
//    round-off ~ n_points eps / rcond <= 1e-12 (rcond >= 1e-3; observed
//    4e-16 and 9e-16 for orders 2 and 3, printed to stdout); a gradient
//    that is not the derivative of N_I, a wrong weight or a point placed
//    asymmetrically in a cell breaks it at 1e-3 or more. The same measure
//    on the lattice perturbed as in part 2 (interior particles moved by up
//    to 0.3 h; the particles then 2 r from the boundary) is printed and
//    must be well above round-off (> 1e-6; observed 2.1e-2): it is what
//    makes part 2 inexact, and it shows that the measure can fail.
//
// 2. Where it is not: the linear field u = G x + c with a constant,
//    non-symmetric G is prescribed on the whole boundary of [0,1]^3
//    (Nitsche), no body force, on an irregular cloud: the vertices of a 5^3
//    mesh, interior particles moved by up to 0.3 h, support factor 2. Linear
//    MLS reproduce u exactly, so the discrete solution would be exact with
//    exact integration; Gauss integration of the rational MLS functions on
//    the perturbed cloud leaves an error (part 1's residual) that must
//    decrease with the quadrature order. Error: energy norm of
//    eps_h - G_sym relative to that of G_sym, measured with 6x6x6 Gauss
//    points; orders 2 .. 5 (order 1 gives a rank-deficient stiffness).
//    Required: strictly decreasing, and below 1e-2 at order 5 (observed
//    4.3e-2, 6.4e-3, 1.2e-3, 2.0e-4). The 1e-2 is the accuracy the rest of
//    the code relies on for a constant strain (the 1% of the static Lame
//    tests); the decrease over four orders is what shows that the error is
//    the quadrature's and not an inconsistency, which part 1 excludes to
//    round-off.

#include "efg_test_tools.h"
#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <iomanip>
#include <iostream>
#include <meshfrac/efg/efg_values.h>
#include <meshfrac/efg/neighbour_search.h>
#include <meshfrac/efg/particle_set.h>
#include <meshfrac/efg/shape_table.h>
#include <meshfrac/efg_solid/efg_static_solver.h>
#include <vector>

using namespace dealii;
using namespace meshfrac;

namespace
{
  /**
   * The largest |r_I| / sum_q |Grad N_I(x_q)| w_q, r_I = sum_q Grad N_I(x_q)
   * w_q over the cell Gauss points of order @p order, of the particles at
   * least twice their support radius from the boundary of the unit cube
   * meshed by n^3 cells (particles on the vertices, interior ones moved by
   * up to @p amplitude h), and their number. Collective.
   */
  std::pair<double, unsigned int>
  integration_residual(const unsigned int n,
                       const double       amplitude,
                       const unsigned int order)
  {
    const MPI_Comm                          comm = MPI_COMM_WORLD;
    parallel::distributed::Triangulation<3> tria(comm);
    GridGenerator::subdivided_hyper_cube(tria, n, 0, 1);
    EFG::EFGParameters  parameters;
    EFG::ParticleSet<3> particles;
    particles.build(tria, parameters);
    if (amplitude > 0)
      meshfrac_test::perturb_interior_particles(
        particles,
        tria,
        Point<3>(),
        Point<3>(1, 1, 1),
        amplitude,
        parameters.support_factor,
        parameters.fallback_support_factor);
    const EFG::NeighbourSearch<3> search(particles,
                                         parameters.fallback_support_factor);
    EFG::ShapeTable<3>            table;
    table.reinit_cells(tria, order);
    table.compute(search, nullptr, parameters.conditioning_threshold);

    // Per global particle: r_I (3 components) and sum |Grad N_I| w.
    std::vector<double> sums(4 * particles.n_global(), 0.);
    EFG::EFGValues<3>   values(table);
    for (unsigned int g = 0; g < table.n_groups(); ++g)
      {
        values.reinit_group(g);
        const auto indices = values.particle_indices();
        for (unsigned int q = 0; q < values.n_quadrature_points(); ++q)
          {
            const auto s = values.support(q);
            for (unsigned int k = 0; k < s.n; ++k)
              {
                const auto I = particles.global_index(indices[s.local[k]]);
                for (unsigned int d = 0; d < 3; ++d)
                  sums[4 * I + d] += s.gradients[k][d] * values.JxW(q);
                sums[4 * I + 3] += s.gradients[k].norm() * values.JxW(q);
              }
          }
      }
    Utilities::MPI::sum(sums, comm, sums);

    double       worst    = 0;
    unsigned int interior = 0;
    for (unsigned int i = 0; i < particles.n_locally_owned(); ++i)
      {
        const Point<3> &x      = particles.position(i);
        const double    reach  = 2 * particles.support_radius(i);
        bool            inside = true;
        for (unsigned int d = 0; d < 3; ++d)
          inside = inside && x[d] >= reach - 1e-12 && x[d] <= 1 - reach + 1e-12;
        if (!inside)
          continue;
        const auto         I = particles.global_index(i);
        const Tensor<1, 3> r({sums[4 * I], sums[4 * I + 1], sums[4 * I + 2]});
        worst = meshfrac_test::nan_max(worst, r.norm() / sums[4 * I + 3]);
        ++interior;
      }
    return {meshfrac_test::nan_max_over_ranks(worst, comm),
            Utilities::MPI::sum(interior, comm)};
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  // Part 1: the integration residual of the regular lattice, orders 2 and 3.
  for (const unsigned int order : {2u, 3u})
    {
      const auto [residual, interior] = integration_residual(10, 0, order);
      log << "regular lattice, quadrature order " << order << ": " << interior
          << " particles 2 r from the boundary, |r_I| / "
             "sum |Grad N_I| w below 1e-10: "
          << (residual < 1e-10 ? "yes" : "no") << '\n';
      std::cout << "regular lattice, order " << order
                << ": largest |r_I| / sum |Grad N_I| w " << residual << '\n';
      log.check(interior == 27 && residual < 1e-10,
                "the quadrature integrates Grad N_I exactly (round-off) on "
                "the regular lattice");
    }
  const auto [perturbed, n_perturbed] = integration_residual(10, 0.3, 2);
  log << "perturbed lattice, quadrature order 2: " << n_perturbed
      << " particles 2 r from the boundary, largest |r_I| / sum |Grad N_I| "
         "w "
      << std::scientific << std::setprecision(1) << perturbed
      << std::defaultfloat << std::setprecision(8) << '\n';
  log.check(n_perturbed > 0 && perturbed > 1e-6,
            "the perturbed cloud's quadrature is not exact (the residual "
            "measure sees it)");

  // Part 2: the static patch test on the perturbed cloud.
  parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_cube(tria, 5, 0, 1);
  Tensor<2, 3> G;
  G[0][0] = 1e-3;
  G[0][1] = 2e-3;
  G[1][2] = -1e-3;
  G[2][0] = 5e-4;
  G[2][2] = -2e-3;
  const Tensor<1, 3> c({1e-4, -2e-4, 3e-4});
  const auto         exact = [&](const Point<3> &x) { return G * x + c; };
  const auto         exact_gradient = [&](const Point<3> &) { return G; };

  std::vector<double> errors;
  for (const unsigned int order : {2u, 3u, 4u, 5u})
    {
      EFG::EFGParameters parameters;
      parameters.quadrature_order = order;
      EFGSolid::EFGStaticSolver solver(tria, parameters, 1., 0.3);
      meshfrac_test::perturb_interior_particles(
        solver.particles(),
        tria,
        Point<3>(),
        Point<3>(1, 1, 1),
        0.3,
        parameters.support_factor,
        parameters.fallback_support_factor);
      solver.add_dirichlet(0, {{true, true, true}}, exact);
      solver.solve();
      // sqrt(int sigma(G) : G dV) over the unit cube.
      const double norm = std::sqrt(solver.stress(G) * symmetrize(G));
      const double error =
        solver.compute_errors(exact, exact_gradient, 6).energy / norm;
      errors.push_back(error);
      log << "quadrature order " << order << ": relative energy error "
          << std::scientific << std::setprecision(2) << error
          << std::defaultfloat << std::setprecision(8) << '\n';
    }
  for (unsigned int i = 1; i < errors.size(); ++i)
    log.check(errors[i] < errors[i - 1],
              "error decreases with the quadrature order");
  log.check(errors.back() < 1e-2, "error below 1e-2 at order 5");
  return log.status();
}
