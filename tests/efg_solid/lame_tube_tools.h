#ifndef meshfrac_tests_lame_tube_tools_h
#define meshfrac_tests_lame_tube_tools_h

// The static EFG solution of an open-ended tube under internal pressure
// against Lame's (doc/verification.md section 2.1) at mid-wall points.

#include "tests.h"

#include <cmath>
#include <deal.II/base/numbers.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <iomanip>
#include <meshfrac/efg_solid/efg_static_solver.h>
#include <meshfrac/geometry/geometry_parameters.h>
#include <vector>

namespace meshfrac_test
{
  /// The largest relative errors at the mid-wall points.
  struct LameErrors
  {
    /// Number of points evaluated.
    unsigned int n_points = 0;
    /// Lame's radial displacement [m] and hoop stress [Pa] at mid-wall.
    double u_exact = 0, hoop_exact = 0;
    /// Largest |u_r - Lame| / Lame and |sigma_tt - Lame| / Lame.
    double u = 0, hoop = 0;
    /// Largest |sigma_xx| / Lame's hoop stress (zero for open ends).
    double axial = 0;
  };

  /**
   * Evaluate @p solver (solved for the internal pressure @p p on the tube of
   * @p geometry, Young's modulus @p E, Poisson's ratio @p nu) at mid-wall:
   * 36 angles x 3 axial positions (a quarter, half and three quarters of the
   * length). NaN-propagating maxima: a NaN fails the checks. Collective.
   */
  inline LameErrors
  lame_mid_wall_errors(const meshfrac::EFGSolid::EFGStaticSolver    &solver,
                       const meshfrac::Geometry::GeometryParameters &geometry,
                       const double                                  E,
                       const double                                  nu,
                       const double                                  p)
  {
    using namespace dealii;
    const double a = geometry.inner_radius(), b = geometry.outer_radius();
    const double A = p * a * a / (b * b - a * a), B = A * b * b;
    const double r_mid = 0.5 * (a + b);
    std::vector<Point<3>> points;
    for (unsigned int i = 0; i < 36; ++i)
      for (const double x : {0.25, 0.5, 0.75})
        points.emplace_back(x * geometry.tube_length,
                            r_mid * std::cos(i * numbers::PI / 18),
                            r_mid * std::sin(i * numbers::PI / 18));
    std::vector<Tensor<1, 3>> u;
    std::vector<Tensor<2, 3>> grad_u;
    solver.evaluate(points, u, grad_u);

    LameErrors errors;
    errors.n_points   = points.size();
    errors.u_exact    = ((1 - nu) * A * r_mid + (1 + nu) * B / r_mid) / E;
    errors.hoop_exact = A * (1 + b * b / (r_mid * r_mid));
    for (unsigned int k = 0; k < points.size(); ++k)
      {
        const double       r = std::hypot(points[k][1], points[k][2]);
        const Tensor<1, 3> e_r({0., points[k][1] / r, points[k][2] / r});
        const Tensor<1, 3> e_theta({0., -points[k][2] / r, points[k][1] / r});
        const auto         sigma = solver.stress(grad_u[k]);
        errors.u =
          nan_max(errors.u,
                  std::abs(u[k] * e_r - errors.u_exact) / errors.u_exact);
        errors.hoop =
          nan_max(errors.hoop,
                  std::abs(e_theta * (sigma * e_theta) - errors.hoop_exact) /
                    errors.hoop_exact);
        errors.axial =
          nan_max(errors.axial, std::abs(sigma[0][0]) / errors.hoop_exact);
      }
    return errors;
  }

  /// Write @p errors to @p log (two lines).
  inline void
  log_lame_errors(Log &log, const LameErrors &errors)
  {
    log << "mid-wall points: " << errors.n_points << ", exact u_r [um] "
        << errors.u_exact * 1e6 << ", hoop stress [MPa] "
        << errors.hoop_exact * 1e-6 << '\n'
        << std::setprecision(2) << "largest relative errors: u_r " << errors.u
        << ", hoop stress " << errors.hoop
        << "; largest |sigma_x| / hoop stress " << errors.axial
        << std::setprecision(8) << '\n';
  }
} // namespace meshfrac_test

#endif
