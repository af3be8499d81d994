// Thick-walled tube under internal pressure, open ends (Lame,
// doc/verification.md section 2.1), with EFG on the gmsh tube
// without notch: radial displacement and hoop stress at mid-wall within 1%.
//
// Tube: r_o = 20.65 mm, wall 4 mm (b/a = 1.24, so the hoop stress varies by
// 21% through the wall and the test sees more than the thin-wall limit),
// length 6 mm, 4 layers through the wall, cell size 2 mm; particles on
// the mesh vertices, support factor 2, 2x2x2 Gauss points. Loads: p = 10 MPa
// on the inner surface, nothing else: all six rigid-body modes are free and
// removed. The open-ended Lame solution is exact 3D elasticity (sigma_x = 0,
// u_x linear), so no end effect exists.
//
// Tolerance 1% (the issue's). Error budget: the faceted circles (chord
// angle 5.6 deg) change the radii of the face midpoints by
// 1 - cos(dtheta/2) = 7e-4, the discretisation error of linear MLS with
// h = 1 .. 2 mm on a solution that varies on the scale of r ~ 20 mm is a few
// 1e-3; observed: printed.

#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <iomanip>
#include <meshfrac/core/mpi_tools.h>
#include <meshfrac/efg_solid/efg_static_solver.h>
#include <meshfrac/geometry/background_mesh.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/geometry/notched_tube_mesher.h>

using namespace dealii;
using namespace meshfrac;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  Geometry::GeometryParameters geometry;
  geometry.outer_diameter          = 0.0413;
  geometry.wall_thickness          = 0.004;
  geometry.tube_length             = 0.006;
  geometry.notch_length            = 0;
  geometry.cells_through_thickness = 4;
  geometry.cell_size               = 2e-3;
  geometry.far_field_cell_size     = 0;
  run_on_root(MPI_COMM_WORLD, [&]() {
    Geometry::write_notched_tube_mesh(geometry, "tube.msh");
  });
  parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
  Geometry::read_background_mesh("tube.msh", tria);

  const double E = 69e9, nu = 0.33, p = 10e6;
  const double a = geometry.inner_radius(), b = geometry.outer_radius();
  const double A = p * a * a / (b * b - a * a), B = A * b * b;

  EFG::EFGParameters        parameters;
  EFGSolid::EFGStaticSolver solver(tria, parameters, E, nu);
  solver.add_traction(Geometry::BoundaryIds::inner_surface,
                      [p](const Point<3> &, const Tensor<1, 3> &n) {
                        return -p * n;
                      });
  const auto report = solver.solve();
  log << report.n_particles << " particles, " << report.n_quadrature_points
      << " quadrature points, free rigid modes " << report.n_free_rigid_modes
      << ", CG converged: "
      << (report.relative_residual <= 1e-10 ? "yes" : "no") << '\n';
  log.check(report.n_free_rigid_modes == 6,
            "all six rigid-body modes free and removed");

  // Mid-wall points: 36 angles x 3 axial positions.
  const double          r_mid = 0.5 * (a + b);
  std::vector<Point<3>> points;
  for (unsigned int i = 0; i < 36; ++i)
    for (const double x : {0.25, 0.5, 0.75})
      points.emplace_back(x * geometry.tube_length,
                          r_mid * std::cos(i * numbers::PI / 18),
                          r_mid * std::sin(i * numbers::PI / 18));
  std::vector<Tensor<1, 3>> u;
  std::vector<Tensor<2, 3>> grad_u;
  solver.evaluate(points, u, grad_u);

  const double u_exact    = ((1 - nu) * A * r_mid + (1 + nu) * B / r_mid) / E;
  const double hoop_exact = A * (1 + b * b / (r_mid * r_mid));
  double       u_error = 0, hoop_error = 0, axial = 0;
  for (unsigned int k = 0; k < points.size(); ++k)
    {
      const double       r = std::hypot(points[k][1], points[k][2]);
      const Tensor<1, 3> e_r({0., points[k][1] / r, points[k][2] / r});
      const Tensor<1, 3> e_theta({0., -points[k][2] / r, points[k][1] / r});
      const auto         sigma = solver.stress(grad_u[k]);
      // NaN-propagating maxima: a NaN fails the checks.
      u_error =
        meshfrac_test::nan_max(u_error,
                               std::abs(u[k] * e_r - u_exact) / u_exact);
      hoop_error = meshfrac_test::nan_max(
        hoop_error,
        std::abs(e_theta * (sigma * e_theta) - hoop_exact) / hoop_exact);
      axial = meshfrac_test::nan_max(axial, std::abs(sigma[0][0]) / hoop_exact);
    }
  const auto n_points = points.size();
  log << "mid-wall points: " << n_points << ", exact u_r [um] " << u_exact * 1e6
      << ", hoop stress [MPa] " << hoop_exact * 1e-6 << '\n'
      << std::setprecision(2) << "largest relative errors: u_r " << u_error
      << ", hoop stress " << hoop_error << "; largest |sigma_x| / hoop stress "
      << axial << std::setprecision(8) << '\n';
  log.check(n_points == 108, "mid-wall points evaluated");
  log.check(u_error < 0.01, "radial displacement at mid-wall within 1%");
  log.check(hoop_error < 0.01, "hoop stress at mid-wall within 1%");
  return log.status();
}
