// Static linear elasticity with EFG on the unit cube against the smooth
// manufactured solution
//   u = (sin(x + 2y), cos(2x - z), sin(y) e^z),   E = 1, nu = 0.3,
// body force b = -div sigma(u) = -[(lambda + mu) grad div u + mu Lap u],
// u prescribed on the whole boundary by Nitsche (g = u, nonzero).
// Particles on the vertices of n^3 cells, n = 4, 6, 8, 12 (h = 1/n), support
// factor 2, 2x2x2 Gauss points per cell; errors with 4x4x4 points.
//
// Expected (doc/verification.md section 4.3, linear basis): L2 error ~ h^2,
// energy error ~ h. Accepted: observed rates between successive clouds within
// [1.7, 2.5] (L2) and [0.85, 1.4] (energy) for every step (observed: L2 2.29,
// 2.24, 2.15, energy 1.34, 1.31, 1.26, approaching 2 and 1) - the
// pre-asymptotic range of MLS with a support of 2 h on coarse clouds is wide,
// and a lost order (rate 1 for L2, 0 for energy) would fall far outside.

#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <iomanip>
#include <meshfrac/efg_solid/efg_static_solver.h>

using namespace dealii;
using namespace meshfrac;

namespace
{
  constexpr double E = 1, nu = 0.3;
  constexpr double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)),
                   mu     = E / (2 * (1 + nu));

  Tensor<1, 3>
  exact(const Point<3> &p)
  {
    const double x = p[0], y = p[1], z = p[2];
    return Tensor<1, 3>(
      {std::sin(x + 2 * y), std::cos(2 * x - z), std::sin(y) * std::exp(z)});
  }

  Tensor<2, 3>
  exact_gradient(const Point<3> &p)
  {
    const double x = p[0], y = p[1], z = p[2];
    Tensor<2, 3> g;
    g[0][0] = std::cos(x + 2 * y);
    g[0][1] = 2 * std::cos(x + 2 * y);
    g[1][0] = -2 * std::sin(2 * x - z);
    g[1][2] = std::sin(2 * x - z);
    g[2][1] = std::cos(y) * std::exp(z);
    g[2][2] = std::sin(y) * std::exp(z);
    return g;
  }

  Tensor<1, 3>
  body_force(const Point<3> &p)
  {
    const double       x = p[0], y = p[1], z = p[2];
    const Tensor<1, 3> grad_div(
      {-std::sin(x + 2 * y),
       -2 * std::sin(x + 2 * y) + std::cos(y) * std::exp(z),
       std::sin(y) * std::exp(z)});
    const Tensor<1, 3> laplacian(
      {-5 * std::sin(x + 2 * y), -5 * std::cos(2 * x - z), 0.});
    return -((lambda + mu) * grad_div + mu * laplacian);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  std::vector<double> h, l2, energy;
  for (const unsigned int n : {4u, 6u, 8u, 12u})
    {
      parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
      GridGenerator::subdivided_hyper_cube(tria, n, 0, 1);
      EFG::EFGParameters        parameters;
      EFGSolid::EFGStaticSolver solver(tria, parameters, E, nu);
      solver.add_dirichlet(0, {{true, true, true}}, exact);
      solver.set_body_force(body_force);
      const auto report = solver.solve();
      const auto errors = solver.compute_errors(exact, exact_gradient, 4);
      h.push_back(1. / n);
      l2.push_back(errors.l2);
      energy.push_back(errors.energy);
      log << "n = " << n << ": " << report.n_particles
          << " particles, free rigid modes " << report.n_free_rigid_modes
          << ", CG converged: "
          << (report.relative_residual <= 1e-10 ? "yes" : "no")
          << std::scientific << std::setprecision(4) << ", L2 error "
          << errors.l2 << ", energy error " << errors.energy
          << std::defaultfloat << std::setprecision(8) << '\n';
    }
  for (unsigned int i = 1; i < h.size(); ++i)
    {
      const double rate_l2 =
        std::log(l2[i - 1] / l2[i]) / std::log(h[i - 1] / h[i]);
      const double rate_energy =
        std::log(energy[i - 1] / energy[i]) / std::log(h[i - 1] / h[i]);
      log << "rates h = " << h[i - 1] << " -> " << h[i] << ": L2 "
          << std::setprecision(3) << rate_l2 << ", energy " << rate_energy
          << std::setprecision(8) << '\n';
      log.check(rate_l2 > 1.7 && rate_l2 < 2.5, "L2 rate ~ 2");
      log.check(rate_energy > 0.85 && rate_energy < 1.4, "energy rate ~ 1");
    }
  return log.status();
}
