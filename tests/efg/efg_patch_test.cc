// Patch test on an irregular particle cloud (doc/verification.md section 4.2):
// the linear field u = G x + c with a constant, non-symmetric G is prescribed
// on the whole boundary of [0,1]^3 (Nitsche), no body force. Linear MLS
// reproduce u exactly, so the discrete solution would be exact with exact
// integration; Gauss integration of the rational MLS functions leaves an
// error that must decrease with the quadrature order. Cloud: vertices of a
// 5^3 mesh, interior particles moved by up to 0.3 h, support factor 2.
// Error: energy norm of eps_h - G_sym relative to that of G_sym, measured
// with 6x6x6 Gauss points; orders 2 .. 5 (order 1 gives a rank-deficient
// stiffness). Required: strictly decreasing, and below 1e-2 at order 5.

#include "efg_test_tools.h"
#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <iomanip>
#include <meshfrac/efg_solid/efg_static_solver.h>

using namespace dealii;
using namespace meshfrac;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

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
