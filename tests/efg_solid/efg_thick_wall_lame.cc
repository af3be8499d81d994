// The thick-walled tube of issue 18 under internal pressure (open ends,
// Lame; doc/verification.md section 2.1) with ellipsoidal supports
// (EFG/Support shape = ellipsoid, doc/theory.md section 2.3): OD 41.3 mm, a
// 6 mm wall with 2 cells through it (3 mm), 0.83 .. 1.17 mm around and 1 mm
// along (aspect ratio 2.6 .. 3.6), 6 mm long; p = 10 MPa, E = 69 GPa, nu =
// 0.33, all six rigid-body modes free and removed.
//
// Solved twice: by the direct solver and by CG + ML (EFG/Direct solver
// limit = 0), the static solver's iterative path. Required:
// - mean particles per cell quadrature point below 40 (4/3 pi 2^3 = 33.5
//   for a support of semi-axes 2 spacings, fewer at the surfaces;
//   efg_ellipsoid_supports); spheres give over 100;
// - CG converges to the EFG/Solver tolerance 1e-10 in fewer than 200
//   iterations (observed: printed), and its mid-wall displacements agree
//   with the direct solver's to 1e-6 relative;
// - u_r and the hoop stress at mid-wall within 3% of Lame. Error budget:
//   b/a = 1.41, so the hoop stress falls by half from the inner to the
//   outer surface and u_r = A' r + B' / r curves through the wall, resolved
//   by 2 cells of 3 mm: linear MLS with supports of 6 mm through the wall
//   leave an error of order (h / r)^2 ~ 3% of the curvature term at worst
//   (observed: u_r 0.22%, the hoop stress, which needs the radial
//   gradient, 1.9%); the faceted circles (chord angle 3.2 deg) move the
//   face midpoints by 4e-4 of the radius.

#include "lame_tube_tools.h"
#include "tests.h"
#include "tube_mesh_tools.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <iomanip>
#include <meshfrac/efg_solid/efg_static_solver.h>
#include <meshfrac/geometry/boundary_ids.h>

using namespace dealii;
using namespace meshfrac;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  const auto geometry = meshfrac_test::thick_wall_geometry(0.006);
  parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
  meshfrac_test::mesh_tube(geometry, tria);

  const double                           E = 69e9, nu = 0.33, p = 10e6;
  std::vector<meshfrac_test::LameErrors> runs;
  for (const unsigned int limit : {30000U, 0U})
    {
      EFG::EFGParameters parameters;
      parameters.support_shape = EFG::EFGParameters::SupportShape::ellipsoid;
      parameters.direct_solver_limit = limit;
      EFGSolid::EFGStaticSolver solver(tria, parameters, E, nu);
      solver.add_traction(Geometry::BoundaryIds::inner_surface,
                          [p](const Point<3> &, const Tensor<1, 3> &n) {
                            return -p * n;
                          });
      const auto report = solver.solve();
      log << report.solver << ": " << report.n_particles << " particles, "
          << report.n_quadrature_points << " quadrature points, "
          << std::setprecision(3) << report.average_support
          << " particles per point" << std::setprecision(8)
          << "; fewer than 200 iterations: "
          << (report.iterations < 200 ? "yes" : "no") << '\n';
      if (limit == 0 && Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
        std::cout << "CG + ML iterations: " << report.iterations << '\n';
      log.check(report.n_free_rigid_modes == 6,
                "all six rigid-body modes free and removed");
      log.check(report.relative_residual <= parameters.solver_tolerance,
                "relative residual within EFG/Solver tolerance");
      log.check(report.average_support < 40,
                "fewer than 40 particles per quadrature point");
      log.check(report.iterations < 200, "fewer than 200 iterations");
      runs.push_back(
        meshfrac_test::lame_mid_wall_errors(solver, geometry, E, nu, p));
      meshfrac_test::log_lame_errors(log, runs.back());
      log.check(runs.back().u < 0.03,
                "radial displacement at mid-wall within 3%");
      log.check(runs.back().hoop < 0.03, "hoop stress at mid-wall within 3%");
    }
  log.check(std::abs(runs[0].u - runs[1].u) < 1e-6,
            "CG + ML and direct displacement errors agree to 1e-6");
  return log.status();
}
