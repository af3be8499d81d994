// The tube's mid-surface mesh for the shell reference, read into a
// parallel::distributed::Triangulation<2,3>: all cells are quadrilaterals;
// every cell is a planar rectangle (its vertices lie on two generators of the
// cylinder at two axial positions), so the mesh area is exactly the length
// times the perimeter of the inscribed polygon: relative to 2 pi R_m L it is
// short by 1 - sin(dtheta/2)/(dtheta/2) <= dtheta^2/24 (dtheta the largest
// chord angle). The notch strip's width is the chord between the flank
// planes z = +-w/2, which is w exactly: its area is w L_n to round-off. Each
// end circle is the polygon's perimeter. 1 and 2 ranks give the same output.

#include "tests.h"

#include <cmath>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/grid/grid_in.h>
#include <meshfrac/core/mpi_tools.h>
#include <meshfrac/geometry/boundary_ids.h>
#include <meshfrac/geometry/mid_surface_mesher.h>

using namespace dealii;
using namespace meshfrac;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  meshfrac_test::Log               log;

  Geometry::GeometryParameters g;
  g.tube_length          = 0.2;
  g.notch_length         = 0.0508;
  g.notch_axial_position = 0.08;
  g.cell_size            = 2e-3;
  g.far_field_cell_size  = 6e-3;
  g.refined_zone_length  = 0.01;
  run_on_root(MPI_COMM_WORLD,
              [&]() { Geometry::write_mid_surface_mesh(g, "mid.msh"); });

  parallel::distributed::Triangulation<2, 3> tria(MPI_COMM_WORLD);
  GridIn<2, 3>                               grid_in;
  grid_in.attach_triangulation(tria);
  grid_in.read_msh("mid.msh");

  const MappingQ<2, 3> mapping(1);
  const FE_Q<2, 3>     fe(1);
  const QGauss<2>      quadrature(2);
  FEValues<2, 3>       fe_values(mapping, fe, quadrature, update_JxW_values);
  double area = 0, strip_area = 0, end_lengths[2] = {0, 0}, largest_angle = 0;
  unsigned int n_cells = 0, n_quads = 0;
  for (const auto &cell : tria.active_cell_iterators())
    if (cell->is_locally_owned())
      {
        ++n_cells;
        n_quads += cell->reference_cell().is_hyper_cube() ? 1 : 0;
        fe_values.reinit(typename Triangulation<2, 3>::cell_iterator(cell));
        double cell_area = 0;
        for (const unsigned int q : fe_values.quadrature_point_indices())
          cell_area += fe_values.JxW(q);
        area += cell_area;
        if (cell->material_id() == Geometry::MidSurfaceIds::notch_strip)
          strip_area += cell_area;
        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const auto id = cell->face(f)->boundary_id();
              if (id == Geometry::BoundaryIds::ignition_end ||
                  id == Geometry::BoundaryIds::far_end)
                end_lengths[id == Geometry::BoundaryIds::far_end] +=
                  cell->face(f)->measure();
              const Point<3> p = cell->face(f)->vertex(0),
                             q = cell->face(f)->vertex(1);
              largest_angle =
                std::max(largest_angle,
                         std::acos(std::min(1.,
                                            (p[1] * q[1] + p[2] * q[2]) /
                                              (std::hypot(p[1], p[2]) *
                                               std::hypot(q[1], q[2])))));
            }
      }
  const MPI_Comm comm = MPI_COMM_WORLD;
  area                = Utilities::MPI::sum(area, comm);
  strip_area          = Utilities::MPI::sum(strip_area, comm);
  n_cells             = Utilities::MPI::sum(n_cells, comm);
  n_quads             = Utilities::MPI::sum(n_quads, comm);
  largest_angle       = Utilities::MPI::max(largest_angle, comm);
  for (double &length : end_lengths)
    length = Utilities::MPI::sum(length, comm);

  const double mid_radius  = 0.5 * (g.inner_radius() + g.outer_radius());
  const double bound       = 1.02 * largest_angle * largest_angle / 24;
  const double area_error  = area / (2 * M_PI * mid_radius * g.tube_length) - 1;
  const double strip_error = strip_area / (g.notch_width * g.notch_length) - 1;
  log << n_cells << " cells, largest chord angle " << largest_angle << '\n';
  log.check(n_cells > 0 && n_quads == n_cells, "all cells are quadrilaterals");
  // Relative errors in ppm (1e-6): numdiff's absolute tolerance 1e-6 then
  // pins them to 8 digits.
  log << "mid-surface area relative error [ppm] " << area_error * 1e6
      << " (allowed [" << -bound * 1e6 << ", 0])\n";
  log.check(area_error <= 0 && area_error >= -bound, "mid-surface area");
  log.check(std::abs(strip_error) < 1e-10,
            "notch strip area is w L_n to 1e-10");
  for (unsigned int e = 0; e < 2; ++e)
    {
      const double error = end_lengths[e] / (2 * M_PI * mid_radius) - 1;
      log << (e == 0 ? "ignition" : "far")
          << " end length relative error [ppm] " << error * 1e6 << '\n';
      log.check(error <= 0 && error >= -bound, "end circle length");
    }
  return log.status();
}
