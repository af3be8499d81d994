// The MITC4 shell on the tube's mid-surface mesh (Geometry::
// write_mid_surface_mesh, no notch; OD 41.3 mm, wall 0.89 mm, 40 mm long,
// 2 mm cells; exact radial directors) under a static pressure p = 1 MPa on
// the mid-surface: the true hoop strain ln|F e_theta| at mid-length at four
// angles against the membrane solution (doc/verification.md section 2.2):
//
//  - free ends (axial displacement held at the ignition end only):
//    eps = p R / (E h), R the mid-surface radius;
//  - fixed ends (axial displacement zero at both ends): the axial strain is
//    suppressed, sigma_x = nu sigma_theta, eps = (1 - nu^2) p R / (E h).
//
// Neither support restrains the radial expansion, so there is no end
// bending boundary layer: the membrane state is the exact shell solution
// everywhere. Tolerance 1% (the issue's); error budget: the facets of the
// polygonal mid-surface (chord angle about 5.5 deg) carry the pressure on
// a chord cos(2.8 deg) = 0.9988 of the arc and read the strain at the
// facet, a few 1e-4 together; ln(1 + e) instead of e: e / 2 = 2e-4.

#include "shell_test_tools.h"

#include <deal.II/distributed/shared_tria.h>
#include <meshfrac/geometry/geometry_parameters.h>
#include <meshfrac/material/material_parameters.h>
#include <meshfrac/shell/tube_shell.h>

namespace
{
  using namespace dealii;
  using namespace meshfrac;

  /// The largest relative deviation of the four gauges from @p expected.
  double
  hoop_strain_error(meshfrac_test::Log &log,
                    const bool          fixed_ends,
                    const double        expected)
  {
    const double                 p = 1e6;
    Geometry::GeometryParameters geometry;
    geometry.tube_length          = 0.04;
    geometry.notch_length         = 0;
    geometry.notch_axial_position = 0.02;
    geometry.cell_size            = 2e-3;
    geometry.far_field_cell_size  = 0;
    Material::MaterialParameters material;

    parallel::shared::Triangulation<2, 3> triangulation(MPI_COMM_WORLD);
    Shell::create_tube_mid_surface(geometry, "mid_surface.msh", triangulation);
    Shell::ShellStaticSolver solver(triangulation,
                                    Shell::tube_section(geometry, material),
                                    Shell::tube_director);
    solver.add_surface_load(
      [p](const Point<3> &, const Tensor<1, 3> &normal) { return p * normal; });
    Shell::add_tube_supports(solver, triangulation, geometry, fixed_ends);
    const Shell::ShellStaticReport report = solver.solve();

    const double R = 0.5 * (geometry.inner_radius() + geometry.outer_radius());
    double       error = 0;
    log << (fixed_ends ? "fixed ends" : "free ends") << ": " << report.n_cells
        << " elements, " << report.n_dofs
        << " unknowns; expected hoop strain [microstrain] "
        << std::setprecision(6)
        << 1e6 * expected * p * R /
             (material.youngs_modulus * geometry.wall_thickness)
        << "\n";
    for (const double degrees : {0., 90., 180., 270.})
      {
        const double   angle = degrees * M_PI / 180;
        const Point<3> point(0.02, R * std::cos(angle), R * std::sin(angle));
        const Tensor<1, 3> hoop({0., -std::sin(angle), std::cos(angle)});
        const auto [cell, rs] = solver.locate(point);
        const Tensor<2, 3> F  = unit_symmetric_tensor<3>() +
                               solver.displacement_gradient(cell, rs, 0);
        const double strain   = std::log((F * hoop).norm());
        const double relative = strain * material.youngs_modulus *
                                  geometry.wall_thickness / (expected * p * R) -
                                1;
        log << "  angle " << degrees << ": hoop strain [microstrain] "
            << 1e6 * strain << ", relative error " << std::fixed
            << std::setprecision(5) << relative << std::defaultfloat
            << std::setprecision(6) << '\n';
        error = std::max(error, std::abs(relative));
      }
    log.check(report.relative_residual < 1e-10, "direct solve residual");
    return error;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log                       log;
  const double                             nu = 0.33;
  log.check(hoop_strain_error(log, false, 1) < 0.01,
            "free ends: hoop strain within 1% of p R / (E h)");
  log.check(hoop_strain_error(log, true, 1 - nu * nu) < 0.01,
            "fixed ends: hoop strain within 1% of (1 - nu^2) p R / (E h)");
  return log.status();
}
