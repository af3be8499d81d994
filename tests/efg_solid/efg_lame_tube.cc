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

  Geometry::GeometryParameters geometry;
  geometry.outer_diameter          = 0.0413;
  geometry.wall_thickness          = 0.004;
  geometry.tube_length             = 0.006;
  geometry.notch_length            = 0;
  geometry.cells_through_thickness = 4;
  geometry.cell_size               = 2e-3;
  geometry.far_field_cell_size     = 0;
  parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
  meshfrac_test::mesh_tube(geometry, tria);

  const double E = 69e9, nu = 0.33, p = 10e6;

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

  const auto errors =
    meshfrac_test::lame_mid_wall_errors(solver, geometry, E, nu, p);
  meshfrac_test::log_lame_errors(log, errors);
  log.check(errors.n_points == 108, "mid-wall points evaluated");
  log.check(errors.u < 0.01, "radial displacement at mid-wall within 1%");
  log.check(errors.hoop < 0.01, "hoop stress at mid-wall within 1%");
  return log.status();
}
