// Visibility at a machined slot. A plate [0,4] x [0,2] x [0,0.2] (cells
// 0.1) with a through slot x in [1.9, 2], y in [1, 2] (one column of cells
// removed: width 0.1, half the support radius 0.2; the void of the
// visibility is the same box) is pulled by u_x = delta at x = 4 with u_x = 0 at
// x = 0 (Nitsche on the x component only: translations in y, z and the
// rotation about x are free and removed).
//
// With visibility the MLS functions do not reach across the slot:
// - the slot opens: the jump of u_x across it at the mouth (y = 2) is most
//   of the imposed delta (an edge crack of half the plate height; in the
//   limit of a fully cut plate it would be delta), and
// - its flanks are traction free: |sigma n| on the flanks at mid-depth is
//   small against the nominal stress E delta / L (the traction-free
//   condition is natural, hence only satisfied to discretisation error;
//   we require < 10%).
// Without visibility the MLS functions of the particles on one flank reach
// the quadrature points of the cells on the other flank (the slot is half a
// support radius wide): the fit glues the flanks and stiffens the plate
// across the slot. Observed: the mouth opening drops from 1.09 delta to
// 0.13 delta, the flank traction rises to 4.5 times the nominal stress. The
// test requires the opening without visibility to be at least 30% smaller
// than with it (and prints the flank traction of both).
//
// 1 and 2 ranks give the same numbers. (With the void half a cell beside
// the slot, as this test once had it, the particles of one flank lay inside
// the void and no point saw them: their rows were empty, which Trilinos'
// Aztec rejects on 2 ranks - "AZ_extract_comm_info: Received elements must
// be stored after all local elements"; the solver now gives such particles
// a diagonal and counts them, and the test checks that there are none.)

#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/tria.h>
#include <iomanip>
#include <meshfrac/efg_solid/efg_static_solver.h>

using namespace dealii;
using namespace meshfrac;

namespace
{
  constexpr double L = 4, H = 2, T = 0.2, x_left = 1.9, x_right = 2, y_tip = 1;
  constexpr double E = 1, nu = 0.3, delta = 1e-3;

  struct Measures
  {
    double       opening;
    double       flank_traction;
    unsigned int unseen_particles;
  };

  Measures
  pull(const parallel::distributed::Triangulation<3> &tria,
       const bool                                     visibility)
  {
    EFG::EFGParameters parameters;
    parameters.visibility = visibility;
    EFGSolid::EFGStaticSolver solver(tria, parameters, E, nu);
    solver.visibility().add_void(
      BoundingBox<3>(std::make_pair(Point<3>(x_left, y_tip, -1),
                                    Point<3>(x_right, H + 1, T + 1))),
      1e-6);
    solver.add_dirichlet(0, {{true, false, false}}, [](const Point<3> &) {
      return Tensor<1, 3>();
    });
    solver.add_dirichlet(1, {{true, false, false}}, [](const Point<3> &) {
      return Tensor<1, 3>({delta, 0., 0.});
    });
    const auto report = solver.solve();

    // Mouth: the flank points at y = H; flanks at mid-depth of the slot.
    const std::vector<Point<3>> points = {
      Point<3>(x_left, H, 0.5 * T),
      Point<3>(x_right, H, 0.5 * T),
      Point<3>(x_left, 0.5 * (y_tip + H), 0.5 * T),
      Point<3>(x_right, 0.5 * (y_tip + H), 0.5 * T)};
    std::vector<Tensor<1, 3>> u;
    std::vector<Tensor<2, 3>> grad_u;
    solver.evaluate(points, u, grad_u);
    const double       nominal = E * delta / L;
    const Tensor<1, 3> n({1., 0., 0.});
    return {(u[1][0] - u[0][0]) / delta,
            meshfrac_test::nan_max((solver.stress(grad_u[2]) * n).norm(),
                                   (solver.stress(grad_u[3]) * n).norm()) /
              nominal,
            report.n_unseen_particles};
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  // The plate with the slot cells removed; ids: 0 at x = 0, 1 at x = L.
  Triangulation<3> full, slotted;
  GridGenerator::subdivided_hyper_rectangle(full,
                                            {40, 20, 2},
                                            Point<3>(),
                                            Point<3>(L, H, T));
  std::set<Triangulation<3>::active_cell_iterator> slot;
  for (const auto &cell : full.active_cell_iterators())
    if (cell->center()[0] > x_left && cell->center()[0] < x_right &&
        cell->center()[1] > y_tip)
      slot.insert(cell);
  GridGenerator::create_triangulation_with_removed_cells(full, slot, slotted);
  parallel::distributed::Triangulation<3> tria(MPI_COMM_WORLD);
  tria.copy_triangulation(slotted);
  for (const auto &cell : tria.active_cell_iterators())
    for (const auto f : cell->face_indices())
      if (cell->face(f)->at_boundary())
        {
          const double x = cell->face(f)->center()[0];
          cell->face(f)->set_boundary_id(x < 1e-12 ? 0 : x > L - 1e-12 ? 1 : 2);
        }

  const Measures with    = pull(tria, true);
  const Measures without = pull(tria, false);
  log << std::setprecision(3) << "with visibility: mouth opening / delta "
      << with.opening << ", flank traction / nominal stress "
      << with.flank_traction << '\n'
      << "without visibility: mouth opening / delta " << without.opening
      << ", flank traction / nominal stress " << without.flank_traction << '\n'
      << std::setprecision(8);
  // The void is the slot the mesh cuts out: every particle is seen (a void
  // reaching into the material would hide the particles inside it).
  log.check(with.unseen_particles == 0 && without.unseen_particles == 0,
            "every particle seen by a quadrature point");
  log.check(with.opening > 0.5, "with visibility the slot opens");
  log.check(with.flank_traction < 0.1,
            "with visibility the flanks are traction free");
  log.check(
    without.opening < 0.7 * with.opening,
    "without visibility the MLS fit bridges the slot (opening reduced)");
  return log.status();
}
